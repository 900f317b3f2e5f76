//! Fog (§1.7): the depth-buffered picture, each pixel blended by its depth's fog factor.

use std::collections::BTreeMap;

use pixelstep::algo::fog::{blend, fog, FogLaw};
use pixelstep::algo::zbuffer::{zbuffer, DepthTriangle, Show};
use pixelstep::algo::Screen;
use pixelstep::lessons::fog::Fog;
use pixelstep::lessons::Lesson;
use pixelstep::trace::Fragment;
use proptest::prelude::*;

const SCREEN: Screen = Screen {
    width: 24,
    height: 24,
};

fn last_write(out: Vec<Fragment>) -> BTreeMap<(i64, i64), [f64; 3]> {
    out.into_iter()
        .map(|f| ((f.x, f.y), [f.rgba[0], f.rgba[1], f.rgba[2]]))
        .collect()
}

fn law() -> impl Strategy<Value = FogLaw> {
    prop_oneof![
        (0.0..1.0_f64, 0.0..1.0_f64).prop_map(|(a, b)| FogLaw::Linear {
            start: a.min(b),
            end: a.max(b)
        }),
        (0.0..8.0_f64).prop_map(|density| FogLaw::Exp { density }),
        (0.0..8.0_f64).prop_map(|density| FogLaw::Exp2 { density }),
    ]
}

fn corner() -> impl Strategy<Value = [f64; 3]> {
    [0.0..24.0_f64, 0.0..24.0_f64, 0.0..1.0_f64]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn fog_is_the_depth_buffer_then_a_blend(
        c in prop::array::uniform2(prop::array::uniform3(corner())),
        law in law(),
    ) {
        let tris: Vec<DepthTriangle> = (0..2)
            .map(|k| DepthTriangle {
                name: ["A", "B"][k],
                corners: c[k],
                rgb: [[0.9, 0.6, 0.0], [0.0, 0.4, 0.7]][k],
            })
            .collect();
        let grey = [0.8, 0.8, 0.8];
        let mut fogged: Vec<Fragment> = Vec::new();
        fog(&tris, law, grey, SCREEN, &mut fogged);
        let mut colour: Vec<Fragment> = Vec::new();
        zbuffer(&tris, "AB", Show::Colour, SCREEN, &mut colour);
        let mut depth: Vec<Fragment> = Vec::new();
        zbuffer(&tris, "AB", Show::Depth, SCREEN, &mut depth);
        let (fogged, colour, depth) = (last_write(fogged), last_write(colour), last_write(depth));
        prop_assert_eq!(fogged.len(), colour.len());
        for (px, c) in &colour {
            let want = blend(law.factor(depth[px][0]), *c, grey);
            let got = fogged[px];
            for k in 0..3 {
                prop_assert!((got[k] - want[k]).abs() < 1e-12, "{:?}: {:?} vs {:?}", px, got, want);
            }
        }
    }
}

#[test]
fn thicker_fog_is_closer_to_the_fog_colour_everywhere() {
    let mut thin = Fog::default();
    thin.set_param("law", "exp").expect("law");
    thin.set_param("density", "0.5").expect("density");
    let mut thick = thin.clone();
    thick.set_param("density", "4").expect("density");
    let fog_rgb = thin.colour;
    let dist = |c: [f64; 3]| (0..3).map(|k| (c[k] - fog_rgb[k]).abs()).sum::<f64>();
    let (a, b) = (
        last_write(thin.trace().pixels),
        last_write(thick.trace().pixels),
    );
    assert_eq!(a.len(), b.len());
    for (px, c) in &a {
        assert!(dist(b[px]) <= dist(*c) + 1e-12, "{px:?}");
    }
    // The ground's top row is all fog under linear fog ending at 1 and nearly so here.
    let mut lin = Fog::default();
    lin.set_param("start", "0").expect("start");
    lin.set_param("end", "0.9").expect("end");
    let top = last_write(lin.trace().pixels)[&(0, 15)];
    assert_eq!(top, fog_rgb, "depth ≥ end: only fog");
}
