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
    for row in 0..=18 {
        let lam = level_at_row(&steps, row);
        assert!(lam >= last - 1e-9, "row {row}: λ {lam} after {last}");
        last = lam;
    }
    // Half the size on the screen, twice the texels per pixel: λ up by exactly 1.
    let mut small = Texture::default();
    let c = small.corners;
    let halved: Vec<String> = c
        .iter()
        .flat_map(|k| [k[0] / 2.0, k[1] / 2.0, k[2]])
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
    assert!(t.pixels.len() <= 50 * 20 && t.steps.len() <= t.step_cap);
}
