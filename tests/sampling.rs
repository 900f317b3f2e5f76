//! Sampling (§2.8): ray budgets, convergence of super-sampling toward a fine reference, and
//! importance sampling spending rays only where neighbours differ.

use pixelstep::lessons::sampling::Sampling;
use pixelstep::lessons::Lesson;

const W: i64 = 24;
const H: i64 = 18;

fn with(pairs: &[(&str, &str)]) -> Sampling {
    let mut l = Sampling::default();
    for (k, v) in pairs {
        l.set_param(k, v).expect("valid");
    }
    l
}

fn rays(l: &Sampling) -> i64 {
    l.image(W, H).iter().map(|p| p.1).sum()
}

/// The mean error against a 16 × 16 grid of ray averages per pixel (a converged picture).
fn error(l: &Sampling, reference: &[([f64; 3], i64)]) -> f64 {
    let img = l.image(W, H);
    img.iter()
        .zip(reference)
        .map(|(a, b)| (0..3).map(|k| (a.0[k] - b.0[k]).abs()).sum::<f64>())
        .sum::<f64>()
        / img.len() as f64
}

#[test]
fn the_budgets_are_as_listed() {
    assert_eq!(rays(&with(&[("method", "one")])), W * H);
    assert_eq!(rays(&with(&[("method", "super"), ("n", "3")])), 9 * W * H);
    // Sub-sampling with k = 2 traces the even columns of the even rows.
    assert_eq!(
        rays(&with(&[("method", "sub"), ("k", "2")])),
        (W / 2) * (H / 2)
    );
    let adaptive = rays(&with(&[("method", "adaptive"), ("n", "3")]));
    assert!(W * H < adaptive && adaptive < 10 * W * H, "{adaptive}");
}

#[test]
fn super_sampling_with_one_ray_is_one_ray_per_pixel() {
    let one = with(&[("method", "one")]).image(W, H);
    let sup = with(&[("method", "super"), ("n", "1")]).image(W, H);
    assert!(one.iter().zip(&sup).all(|(a, b)| a.0 == b.0));
}

#[test]
fn more_rays_come_closer_to_the_converged_picture() {
    let reference = with(&[("method", "super"), ("n", "8"), ("seed", "99")]).image(W, H);
    let e1 = error(&with(&[("method", "one")]), &reference);
    let e3 = error(&with(&[("method", "super"), ("n", "3")]), &reference);
    let ea = error(&with(&[("method", "adaptive"), ("n", "3")]), &reference);
    assert!(e3 < e1, "super 3×3 {e3} vs one {e1}");
    assert!(ea < e1, "adaptive {ea} vs one {e1}");
}

#[test]
fn importance_sampling_only_spends_where_neighbours_differ() {
    let l = with(&[("method", "adaptive"), ("n", "2"), ("threshold", "0.3")]);
    let first = with(&[("method", "one")]).image(W, H);
    let img = l.image(W, H);
    for y in 0..H {
        for x in 0..W {
            let c = first[(y * W + x) as usize].0;
            let differs = [(1, 0), (-1, 0), (0, 1), (0, -1)].iter().any(|(dx, dy)| {
                let (a, b) = (x + dx, y + dy);
                (0..W).contains(&a)
                    && (0..H).contains(&b)
                    && (0..3)
                        .map(|k| (first[(b * W + a) as usize].0[k] - c[k]).abs())
                        .sum::<f64>()
                        > 0.3
            });
            let spent = img[(y * W + x) as usize].1;
            assert_eq!(spent, if differs { 5 } else { 1 }, "({x}, {y})");
        }
    }
}

#[test]
fn the_same_seed_gives_the_same_image() {
    let a = with(&[("method", "super"), ("seed", "7")]).trace();
    let b = with(&[("method", "super"), ("seed", "7")]).trace();
    let c = with(&[("method", "super"), ("seed", "8")]).trace();
    assert_eq!(a.pixels, b.pixels);
    assert_ne!(a.pixels, c.pixels);
}
