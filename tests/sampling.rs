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

/// The trace's steps at listing lines, in order, and the last step's variable `name`.
fn lines_and_last(l: &Sampling, name: &str) -> (Vec<u32>, i64) {
    let t = l.trace();
    let last = match t.steps.last().and_then(|s| s.var(name)) {
        Some(pixelstep::trace::Value::Int(n)) => *n,
        v => panic!("{name}: {v:?}"),
    };
    (t.steps.iter().map(|s| s.line).collect(), last)
}

#[test]
fn sub_sampling_spends_what_line_4_says_and_traces_before_it_blends() {
    for k in 1..=6_i64 {
        let l = with(&[("method", "sub"), ("k", &k.to_string())]);
        let (lines, spent) = lines_and_last(&l, "rays spent");
        // ⌈W/k⌉·⌈H/k⌉: the columns and rows 0, k, 2k, … below W and H.
        let want = ((W + k - 1) / k) * ((H + k - 1) / k);
        assert_eq!(spent, want, "k = {k}");
        assert_eq!(spent, rays(&l), "k = {k}");
        // Line 2 for every traced pixel before line 3 blends any (the blend reads them).
        let first_blend = lines.iter().position(|&n| n == 3).unwrap_or(lines.len());
        assert!(
            !lines[first_blend..].contains(&2),
            "k = {k}: line 2 after line 3"
        );
        assert_eq!(
            lines.iter().filter(|&&n| n == 2).count() as i64,
            want,
            "k = {k}"
        );
    }
}

#[test]
fn a_blended_pixel_is_what_line_3_says() {
    // Bilinear between the four traced pixels around it; past the last traced column (or
    // row), that column's (or row's) colours carry on.
    let k = 4;
    let img = with(&[("method", "sub"), ("k", "4")]).image(W, H);
    let at = |x: i64, y: i64| img[(y * W + x) as usize].0;
    let last = |n: i64| ((n - 1) / k) * k;
    for y in 0..H {
        for x in 0..W {
            if x % k == 0 && y % k == 0 {
                continue;
            }
            let (x0, y0) = ((x / k) * k, (y / k) * k);
            let (x1, y1) = ((x0 + k).min(last(W)), (y0 + k).min(last(H)));
            let fx = if x1 == x0 {
                0.0
            } else {
                (x - x0) as f64 / k as f64
            };
            let fy = if y1 == y0 {
                0.0
            } else {
                (y - y0) as f64 / k as f64
            };
            for ch in 0..3 {
                let b = at(x0, y0)[ch] * (1.0 - fx) + at(x1, y0)[ch] * fx;
                let t = at(x0, y1)[ch] * (1.0 - fx) + at(x1, y1)[ch] * fx;
                let want = b * (1.0 - fy) + t * fy;
                assert!((at(x, y)[ch] - want).abs() < 1e-12, "({x}, {y})");
            }
        }
    }
}

#[test]
fn importance_sampling_lights_every_line_in_the_listings_order() {
    // Line 2 gives every pixel its one ray first; then lines 3 (does it differ?) and 4 (more
    // rays where it does), pixel by pixel.
    let l = with(&[("method", "adaptive")]);
    let (lines, spent) = lines_and_last(&l, "rays spent");
    let detail = lines.iter().take_while(|&&n| n == 1).count();
    let body = &lines[detail..lines.len() - 1];
    let ones = body.iter().take_while(|&&n| n == 2).count();
    assert_eq!(ones as i64, W * H);
    assert!(body[ones..].iter().all(|&n| n == 3 || n == 4));
    assert_eq!(body.iter().filter(|&&n| n == 3).count() as i64, W * H);
    assert!(body.contains(&4));
    assert_eq!(spent, rays(&l));
}
