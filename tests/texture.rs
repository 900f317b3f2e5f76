//! Texture mapping (§1.7): perspective-correct u, v, the level of detail, and what each
//! option changes.

use pixelstep::algo::texture::lit;
use pixelstep::lessons::texture::Texture;
use pixelstep::lessons::Lesson;
use pixelstep::trace::{Step, Value};

fn num(s: &Step, name: &str) -> f64 {
    match s.var(name) {
        Some(Value::Num(v)) => *v,
        other => panic!("{name}: {other:?}"),
    }
}

fn pixel(s: &Step) -> (i64, i64) {
    match s.var("pixel") {
        Some(Value::Pixel(x, y)) => (*x, *y),
        other => panic!("pixel: {other:?}"),
    }
}

fn colour(s: &Step, name: &str) -> [f64; 3] {
    match s.var(name) {
        Some(Value::Vector { values, .. }) => [values[0], values[1], values[2]],
        other => panic!("{name}: {other:?}"),
    }
}

fn finals(l: &Texture) -> Vec<Step> {
    l.trace()
        .steps
        .into_iter()
        .filter(|s| s.line == 5)
        .collect()
}

/// The exact texture coordinates at device point `p` of triangle `t` (corners `x, y, w, u, v`):
/// screen barycentrics, weighted by 1/w and renormalised.
fn exact_uv(t: [[f64; 5]; 3], p: [f64; 2]) -> [f64; 2] {
    let area = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    };
    let v = t.map(|c| [c[0], c[1]]);
    let total = area(v[0], v[1], v[2]);
    let b = [
        area(p, v[1], v[2]) / total,
        area(v[0], p, v[2]) / total,
        area(v[0], v[1], p) / total,
    ];
    let weights: Vec<f64> = (0..3).map(|k| b[k] / t[k][2]).collect();
    let sum: f64 = weights.iter().sum();
    let u = (0..3).map(|k| weights[k] * t[k][3]).sum::<f64>() / sum;
    let w = (0..3).map(|k| weights[k] * t[k][4]).sum::<f64>() / sum;
    [u, w]
}

fn inside(t: [[f64; 5]; 3], p: [f64; 2]) -> bool {
    let e =
        |a: [f64; 5], b: [f64; 5]| (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    let s = [e(t[0], t[1]), e(t[1], t[2]), e(t[2], t[0])];
    s.iter().all(|v| *v > 1e-9) || s.iter().all(|v| *v < -1e-9)
}

#[test]
fn u_and_v_are_perspective_correct_at_every_fragment() {
    let l = Texture::default();
    let q = l.quad();
    let corner = |k: usize| [q[k].at[0], q[k].at[1], q[k].w, q[k].uv[0], q[k].uv[1]];
    let tris = [
        [corner(0), corner(1), corner(2)],
        [corner(0), corner(2), corner(3)],
    ];
    let mut checked = 0;
    for s in finals(&l) {
        let (x, y) = pixel(&s);
        let p = [x as f64, y as f64];
        let Some(t) = tris.iter().find(|t| inside(**t, p)) else {
            continue;
        };
        let [u, v] = exact_uv(*t, p);
        assert!(
            (num(&s, "u") - u).abs() < 1e-9,
            "({x}, {y}): u {} vs {u}",
            num(&s, "u")
        );
        assert!((num(&s, "v") - v).abs() < 1e-9, "({x}, {y})");
        // And the level of detail's derivative: ∂u/∂x against a central difference.
        let h = 1e-4;
        let du =
            (exact_uv(*t, [p[0] + h, p[1]])[0] - exact_uv(*t, [p[0] - h, p[1]])[0]) / (2.0 * h);
        let Some(Value::Vector { values, .. }) = s.var("∂u") else {
            panic!("∂u")
        };
        assert!(
            (values[0] - du).abs() < 1e-6,
            "({x}, {y}): ∂u/∂x {} vs {du}",
            values[0]
        );
        checked += 1;
    }
    assert!(checked > 300, "{checked}");
}

#[test]
fn linear_interpolation_is_affine_and_differs() {
    let mut l = Texture::default();
    l.set_param("interp", "linear").expect("interp");
    let persp = finals(&Texture::default());
    let lin = finals(&l);
    let differs = persp
        .iter()
        .zip(&lin)
        .filter(|(a, b)| (num(a, "u") - num(b, "u")).abs() > 0.05)
        .count();
    assert!(differs > 100, "{differs}");
}

#[test]
fn the_mip_level_grows_into_the_distance_and_with_shrinking() {
    let l = Texture::default();
    let steps = finals(&l);
    let level_at_row = |steps: &[Step], row: i64| {
        steps
            .iter()
            .filter(|s| pixel(s).1 == row)
            .map(|s| num(s, "λ = log₂ ρ"))
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let mut last = f64::NEG_INFINITY;
    // The quad's rows: its near edge is at y = 1.5, its far edge at 19.5.
    for row in 2..=19 {
        let lam = level_at_row(&steps, row);
        assert!(lam >= last - 1e-9, "row {row}: λ {lam} after {last}");
        last = lam;
    }
    // Half the size on the screen, twice the texels per pixel: λ up by exactly 1. (Halved
    // about (0, 1), the row under the quad, as the quad was a row lower before.)
    let mut small = Texture::default();
    let c = small.corners;
    let halved: Vec<String> = c
        .iter()
        .flat_map(|k| [k[0] / 2.0, (k[1] - 1.0) / 2.0 + 1.0, k[2]])
        .map(|v| v.to_string())
        .collect();
    small
        .set_param("corners", &halved.join(","))
        .expect("corners");
    let max = |s: &[Step]| {
        s.iter()
            .map(|s| num(s, "λ = log₂ ρ"))
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let min = |s: &[Step]| {
        s.iter()
            .map(|s| num(s, "λ = log₂ ρ"))
            .fold(f64::INFINITY, f64::min)
    };
    let (a, b) = (finals(&small), steps);
    // The fragments are not the same pixels, so compare the range's ends loosely.
    assert!(max(&a) > max(&b) + 0.8 && min(&a) > min(&b) + 0.8);
}

#[test]
fn the_checker_function_equals_the_checker_image_looked_up_nearest() {
    let mut image = Texture::default();
    image.set_param("filter", "nearest").expect("filter");
    let mut function = Texture::default();
    function
        .set_param("texture", "checker-function")
        .expect("texture");
    assert_eq!(image.trace().pixels, function.trace().pixels);
}

#[test]
fn bumps_show_under_phong_and_not_under_gouraud() {
    let plain = finals(&Texture::default());
    let mut g = Texture::default();
    g.set_param("bump", "gouraud").expect("bump");
    let mut p = Texture::default();
    p.set_param("bump", "phong").expect("bump");
    let (_, flat) = lit([1.0; 3], glam::DVec3::Z);
    // Gouraud: the unlit texture times one constant.
    for (a, b) in plain.iter().zip(finals(&g)) {
        let (ca, cb) = (colour(a, "colour"), colour(&b, "colour"));
        for k in 0..3 {
            assert!((ca[k] * (0.25 + 0.75 * flat) - cb[k]).abs() < 1e-12);
        }
    }
    // Phong: the lighting varies across the quad with the bumps.
    let dots: Vec<f64> = finals(&p).iter().map(|s| num(s, "n·l")).collect();
    let (lo, hi) = dots
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &d| {
            (a.min(d), b.max(d))
        });
    assert!(hi - lo > 0.2, "n·l from {lo} to {hi}");
}

#[test]
fn bad_corners_are_refused_and_degenerate_quads_do_not_panic() {
    let mut l = Texture::default();
    assert!(
        l.set_param("corners", "0,0,0,1,1,1,2,2,2,3,3,3").is_err(),
        "w = 0"
    );
    assert!(l.set_param("corners", "1,2,3").is_err());
    assert!(l.set_param("corners", "5,5,1,5,5,1,5,5,1,5,5,1").is_ok());
    let t = l.trace();
    assert!(t.pixels.is_empty());
    l.set_param(
        "corners",
        "-1e6,-1e6,1,1e6,-1e6,1,1e6,1e6,1000,-1e6,1e6,0.01",
    )
    .expect("huge");
    let t = l.trace();
    assert!(t.pixels.len() <= 50 * 22 && t.steps.len() <= t.step_cap);
}

/// The three filters on the default inputs.
fn filtered() -> Vec<(&'static str, Texture)> {
    ["nearest", "bilinear", "mipmap"]
        .into_iter()
        .map(|f| {
            let mut l = Texture::default();
            l.set_param("filter", f).expect("filter");
            (f, l)
        })
        .collect()
}

#[test]
fn the_texels_shown_are_wrapped_weighted_and_make_the_texture_colour() {
    use pixelstep::algo::texture::{checker, MipChain};
    use pixelstep::lessons::texture::texels_read;
    let chain = MipChain::of(checker);
    for (filter, l) in filtered() {
        let steps: Vec<Step> = l
            .trace()
            .steps
            .into_iter()
            .filter(|s| s.line >= 4)
            .collect();
        assert!(steps.len() > 600, "{filter}: {} steps", steps.len());
        let mut two_levels = 0;
        for s in &steps {
            let reads = texels_read(s);
            let at = pixel(s);
            // The levels read: level 0 for nearest and bilinear; ⌊λ⌋ and ⌊λ⌋ + 1 (λ clamped
            // to 0..4) for mipmap, weighted 1 − frac λ and frac λ.
            let levels: Vec<usize> = reads.iter().map(|r| r.level).collect();
            let lambda = num(s, "λ = log₂ ρ").clamp(0.0, 4.0);
            match filter {
                "mipmap" if lambda < 4.0 => {
                    let lo = lambda.floor() as usize;
                    assert_eq!(levels, [lo, lo + 1], "{filter} {at:?}");
                    let f = lambda - lo as f64;
                    assert!((reads[0].weight - (1.0 - f)).abs() < 1e-12, "{at:?}");
                    assert!((reads[1].weight - f).abs() < 1e-12, "{at:?}");
                    two_levels += 1;
                }
                "mipmap" => assert_eq!(levels, [4]),
                _ => assert_eq!(levels, [0], "{filter} {at:?}"),
            }
            let texels = if filter == "nearest" { 1 } else { 4 };
            let level_sum: f64 = reads.iter().map(|r| r.weight).sum();
            assert!((level_sum - 1.0).abs() < 1e-9, "{filter} {at:?}");
            let mut blend = [0.0; 3];
            let mut total = 0.0;
            for r in &reads {
                let side = 16_i64 >> r.level;
                assert_eq!(r.texels.len(), texels);
                assert_eq!(r.texel_weights.len(), texels);
                let sum: f64 = r.texel_weights.iter().sum();
                assert!((sum - 1.0).abs() < 1e-9, "{filter} {at:?}: {sum}");
                for (&(i, j), &w) in r.texels.iter().zip(&r.texel_weights) {
                    assert!(
                        (0..side).contains(&i) && (0..side).contains(&j),
                        "{filter} {at:?}: texel ({i}, {j}) of level {} ({side}×{side})",
                        r.level
                    );
                    assert!((-1e-12..=1.0 + 1e-12).contains(&w));
                    // The level's own texel, looked up here by its index.
                    let c = &chain.levels[r.level].1[(j * side + i) as usize];
                    for k in 0..3 {
                        blend[k] += r.weight * w * c[k];
                    }
                    total += r.weight * w;
                }
            }
            assert!((total - 1.0).abs() < 1e-9, "{filter} {at:?}");
            let shown = colour(s, "texture colour");
            for k in 0..3 {
                assert!(
                    (blend[k] - shown[k]).abs() < 1e-9,
                    "{filter} {at:?}: the texels read give {blend:?}, shown {shown:?}"
                );
            }
        }
        if filter == "mipmap" {
            assert!(two_levels > 600, "{two_levels}");
        }
    }
}

#[test]
fn the_issues_fragment_wraps_its_texels_and_reads_two_levels() {
    // The fragment whose lower-left texel of level 2 was shown as (6, 6) beside a 4 × 4
    // panel: u, v ≈ 1.7, 1.7 with repeat = 2, so ⌊u·4 − ½⌋ = 6, which is texel 6 mod 4 = 2.
    use pixelstep::lessons::texture::texels_read;
    let l = Texture::default();
    let steps: Vec<Step> = l
        .trace()
        .steps
        .into_iter()
        .filter(|s| s.line == 4)
        .collect();
    let mut seen = 0;
    for s in &steps {
        let (u, v) = (num(s, "u"), num(s, "v"));
        let lambda = num(s, "λ = log₂ ρ");
        if !(2.0..3.0).contains(&lambda) {
            continue;
        }
        let reads = texels_read(s);
        assert_eq!(reads[0].level, 2);
        let (i, j) = (
            (u * 4.0 - 0.5).floor() as i64,
            (v * 4.0 - 0.5).floor() as i64,
        );
        assert_eq!(reads[0].texels[0], (i.rem_euclid(4), j.rem_euclid(4)));
        if i >= 4 || j >= 4 {
            seen += 1;
        }
        assert_eq!(reads[1].level, 3);
    }
    assert!(seen > 0, "no fragment with u·4 − ½ past 4");
}

#[test]
fn the_panel_outlines_the_texels_read_at_the_level_it_shows() {
    use pixelstep::lessons::texture::texels_read;
    use pixelstep::lessons::{Mark, Role};
    for (filter, l) in filtered() {
        for s in l.trace().steps.iter().filter(|s| s.line == 4).step_by(7) {
            let reads = texels_read(s);
            // The level shown: the one with the larger weight.
            let shown = if reads.len() == 2 && reads[1].weight > reads[0].weight {
                &reads[1]
            } else {
                &reads[0]
            };
            let marks = l.marks(s);
            let labels: Vec<String> = marks
                .iter()
                .filter_map(|m| match m {
                    Mark::Label { text, .. } => Some(text.to_string()),
                    _ => None,
                })
                .collect();
            let size = 16 >> shown.level;
            let title = format!("texture level {} ({size}×{size})", shown.level);
            assert!(
                labels.iter().any(|t| t.starts_with(&title)),
                "{filter}: {labels:?}"
            );
            // (The other level's weight is in the variables, not on the canvas: a second label
            // had no room above the panel on a projector.)
            // One outline per texel read, 2ᵏ cells a side, where the texel is in the panel
            // (its lower-left cell at (33, 3)).
            let mut outlines: Vec<(i64, i64)> = marks
                .iter()
                .filter_map(|m| match m {
                    Mark::Polyline {
                        points,
                        role: Role::Focus,
                    } => {
                        let cell = f64::from(1 << shown.level);
                        assert_eq!(points.len(), 5);
                        assert!((points[2][0] - points[0][0] - cell).abs() < 1e-12);
                        assert!((points[2][1] - points[0][1] - cell).abs() < 1e-12);
                        let i = (points[0][0] + 0.5 - 33.0) / cell;
                        let j = (points[0][1] + 0.5 - 3.0) / cell;
                        Some((i as i64, j as i64))
                    }
                    _ => None,
                })
                .collect();
            let mut want = shown.texels.clone();
            outlines.sort_unstable();
            want.sort_unstable();
            assert_eq!(outlines, want, "{filter} {:?}", pixel(s));
        }
    }
}

#[test]
fn the_default_quad_is_the_old_one_a_row_up_colour_for_colour() {
    // The near corners' names are drawn under them: a row above the grid's bottom edge they
    // stay clear of the axis numbers. The picture is the same, moved up one row.
    let new = Texture::default();
    for h in new.handles() {
        assert!(h.at[1] >= 1.5, "{}: {:?}", h.name, h.at);
    }
    let mut old = Texture::default();
    old.set_param("corners", "0.5,0.5,1,30.5,0.5,1,20,18.5,5,11,18.5,5")
        .expect("corners");
    old.set_param("height", "20").expect("height");
    let (a, b) = (old.trace().pixels, new.trace().pixels);
    assert_eq!(a.len(), b.len());
    for (p, q) in a.iter().zip(&b) {
        assert_eq!((p.x, p.y + 1), (q.x, q.y));
        assert_eq!(p.rgba, q.rgba, "({}, {})", q.x, q.y);
    }
}
