//! Lesson `texture`: §1.7, a textured quad in perspective: texture coordinates per fragment,
//! the texel looked up, filtering and mip-mapping, procedural textures and bump mapping.

use super::params::{parse_choice, parse_num, parse_numbers, screen_params, set_screen};
use super::{
    fixed, full_view_factor, full_view_of, line, upscale_corners, FullView, Handle, Lesson,
    ListingLine, Mark, Param, ParamValue, Role,
};
use crate::algo::texture::{
    texture, Bump, Filter, Interp, MipChain, Options, Source, TexVertex, LEVEL_RGB, SIDE,
};
use crate::algo::Screen;
use crate::trace::{Fragment, Step, Trace, Value};

/// The listing, in the app's words.
pub const LISTING: [ListingLine; 5] = [
    fixed(
        1,
        0,
        "for each fragment: p′ = (x, y, 1/w, u/w, v/w)",
        "The fragments and their p′ come from Algorithm 1.2 over the quad's two triangles \
         (the dashed diagonal), p′ interpolated linearly on the screen.",
    ),
    fixed(
        2,
        1,
        "u ⇐ (u/w) ÷ (1/w);  v ⇐ (v/w) ÷ (1/w)",
        "Hyperbolic interpolation (§1.6.1): u/w, v/w and 1/w are linear on the screen, u and \
         v are not (ERRATA 8). interp = linear skips the division, as if w were 1.",
    ),
    fixed(
        3,
        1,
        "ρ ⇐ T·max(|∂(u, v)/∂x|, |∂(u, v)/∂y|);  λ ⇐ log₂ ρ",
        "The level of detail comes from the derivatives of the recovered u, v, times the \
         texture size T; the u/w entries of dp are not them (ERRATA 20). Here they are exact: \
         ∂u/∂x = (∂(u/w)/∂x − u·∂(1/w)/∂x) ÷ (1/w).",
    ),
    fixed(
        4,
        1,
        "colour ⇐ the texture at (u, v)",
        "Texture coordinates are in [0, 1) and repeat. nearest: texel (⌊u·T⌋, ⌊v·T⌋). \
         bilinear: the four texel centres around it, blended. mipmap: bilinear in levels ⌊λ⌋ \
         and ⌊λ⌋ + 1, blended by λ's fraction. Procedural textures compute the colour from \
         (u, v) instead.",
    ),
    line(5, 1, "light it (bump map) and plot the colour"),
];

const INTERPS: &[&str] = &["perspective", "linear"];
const FILTERS: &[&str] = &["mipmap", "bilinear", "nearest"];
const SOURCES: &[&str] = &["checker", "noise", "checker-function", "noise-function"];
const BUMPS: &[&str] = &["off", "phong", "gouraud"];
const ON_OFF: &[&str] = &["off", "on"];

/// The texture lesson: a quad in perspective and the texture beside it.
#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    /// The corners `x, y, w`, in order: near left, near right, far right, far left.
    pub corners: [[f64; 3]; 4],
    /// How many times the texture repeats across the quad.
    pub repeat: f64,
    /// The lesson's choices.
    pub options: Options,
    /// Screen columns.
    pub width: i64,
    /// Screen rows.
    pub height: i64,
}

impl Default for Texture {
    fn default() -> Self {
        Self {
            corners: [
                [0.5, 0.5, 1.0],
                [30.5, 0.5, 1.0],
                [20.0, 18.5, 5.0],
                [11.0, 18.5, 5.0],
            ],
            repeat: 2.0,
            options: Options {
                interp: Interp::Perspective,
                filter: Filter::Mipmap,
                source: Source::CheckerImage,
                overlay: false,
                bump: Bump::Off,
            },
            width: 50,
            height: 20,
        }
    }
}

fn name_of<T: PartialEq>(value: T, all: &[(T, &'static str)]) -> &'static str {
    all.iter().find(|(v, _)| *v == value).map_or("", |(_, n)| n)
}

const INTERP_NAMES: [(Interp, &str); 2] = [
    (Interp::Perspective, "perspective"),
    (Interp::Linear, "linear"),
];
const FILTER_NAMES: [(Filter, &str); 3] = [
    (Filter::Mipmap, "mipmap"),
    (Filter::Bilinear, "bilinear"),
    (Filter::Nearest, "nearest"),
];
const SOURCE_NAMES: [(Source, &str); 4] = [
    (Source::CheckerImage, "checker"),
    (Source::NoiseImage, "noise"),
    (Source::CheckerFunction, "checker-function"),
    (Source::NoiseFunction, "noise-function"),
];
const BUMP_NAMES: [(Bump, &str); 3] = [
    (Bump::Off, "off"),
    (Bump::Phong, "phong"),
    (Bump::Gouraud, "gouraud"),
];

fn pick<T: Copy>(text: &str, all: &[(T, &'static str)]) -> Option<T> {
    all.iter().find(|(_, n)| *n == text).map(|(v, _)| *v)
}

impl Texture {
    /// The quad's corners with their texture coordinates.
    pub fn quad(&self) -> [TexVertex; 4] {
        let uv = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        std::array::from_fn(|k| TexVertex {
            at: [self.corners[k][0], self.corners[k][1]],
            w: self.corners[k][2],
            uv: uv[k].map(|t| t * self.repeat),
        })
    }

    /// Where the texture panel's lower-left cell is: right of the quad's default area.
    fn panel(&self) -> [f64; 2] {
        [self.width as f64 - SIDE as f64 - 1.0, 2.0]
    }
}

impl Lesson for Texture {
    fn id(&self) -> &'static str {
        "texture"
    }
    fn section(&self) -> &'static str {
        "1.7"
    }
    fn title(&self) -> &'static str {
        "Texture mapping and mip-maps"
    }
    fn caption(&self) -> &'static str {
        "§1.7 — texture mapping in perspective"
    }
    fn listing(&self) -> &'static [ListingLine] {
        &LISTING
    }
    fn notes(&self) -> &'static [&'static str] {
        &[
            "A floor in perspective: its far edge has w = 5, so the texture shrinks there and \
             each pixel spans several texels (ρ > 1). The right-hand panel is the texture \
             itself, one cell per texel, at the current fragment's mip level, with the texel \
             looked up outlined.",
            "filter = nearest or bilinear samples level 0 only and shimmers in the distance; \
             mipmap averages the right amount away. overlay = on colours each fragment by \
             its level: orange 0, yellow-orange 1, yellow 2, green 3, blue 4.",
            "interp = linear interpolates u and v directly: the checks' straight lines bend \
             at the diagonal where the two triangles meet.",
            "The -function textures compute the colour from (u, v) with no texels at all: \
             nothing to average, so they alias in the distance. bump = phong tilts each \
             fragment's normal by a bump map's slope and lights it; bump = gouraud lights \
             only the four corners, where the flat normal sees no bumps: they vanish.",
        ]
    }
    fn params(&self) -> Vec<Param> {
        let choice = |name, value, options| Param {
            name,
            value: ParamValue::Choice { value, options },
        };
        let o = self.options;
        vec![
            Param {
                name: "corners",
                value: ParamValue::Numbers(self.corners.iter().flatten().copied().collect()),
            },
            Param {
                name: "repeat",
                value: ParamValue::Num(self.repeat),
            },
            choice("texture", name_of(o.source, &SOURCE_NAMES), SOURCES),
            choice("filter", name_of(o.filter, &FILTER_NAMES), FILTERS),
            choice("interp", name_of(o.interp, &INTERP_NAMES), INTERPS),
            choice("overlay", if o.overlay { "on" } else { "off" }, ON_OFF),
            choice("bump", name_of(o.bump, &BUMP_NAMES), BUMPS),
        ]
        .into_iter()
        .chain(screen_params(self.width, self.height))
        .collect()
    }
    fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
        if let Some(done) = set_screen(name, text, &mut self.width, &mut self.height) {
            return done;
        }
        let o = &mut self.options;
        match name {
            "corners" => {
                let v = parse_numbers(name, text, 12, -1e6..=1e6)?;
                if let Some(w) = v
                    .chunks(3)
                    .map(|c| c[2])
                    .find(|w| !(0.01..=1000.0).contains(w))
                {
                    return Err(format!(
                        "corners: w = {w} is outside 0.01..1000 (each corner is x,y,w; w > 0 \
                         is in front of the eye)"
                    ));
                }
                for (c, chunk) in self.corners.iter_mut().zip(v.chunks(3)) {
                    c.copy_from_slice(chunk);
                }
            }
            "repeat" => {
                let v = parse_num(name, text)?;
                if !(0.01..=64.0).contains(&v) {
                    return Err(format!("repeat: {v} is outside 0.01..64"));
                }
                self.repeat = v;
            }
            "texture" => {
                o.source = pick(parse_choice(name, text, SOURCES)?, &SOURCE_NAMES)
                    .unwrap_or(Source::CheckerImage);
            }
            "filter" => {
                o.filter = pick(parse_choice(name, text, FILTERS)?, &FILTER_NAMES)
                    .unwrap_or(Filter::Mipmap);
            }
            "interp" => {
                o.interp = pick(parse_choice(name, text, INTERPS)?, &INTERP_NAMES)
                    .unwrap_or(Interp::Perspective);
            }
            "overlay" => o.overlay = parse_choice(name, text, ON_OFF)? == "on",
            "bump" => {
                o.bump = pick(parse_choice(name, text, BUMPS)?, &BUMP_NAMES).unwrap_or(Bump::Off);
            }
            _ => {
                return Err(format!(
                    "unknown parameter '{name}' (this lesson takes corners repeat texture filter \
                     interp overlay bump width height)"
                ))
            }
        }
        Ok(())
    }
    fn reset(&mut self) {
        *self = Self::default();
    }
    fn screen(&self) -> Screen {
        Screen::new(self.width, self.height)
    }
    fn record(&self, mut trace: Trace) -> Trace {
        texture(self.quad(), self.options, self.screen(), &mut trace);
        trace
    }
    fn handles(&self) -> Vec<Handle> {
        const NAMES: [&str; 4] = ["near left", "near right", "far right", "far left"];
        self.corners
            .iter()
            .zip(NAMES)
            .map(|(c, name)| Handle {
                name,
                at: [c[0], c[1]],
                rgb: [0.8, 0.475, 0.655],
            })
            .collect()
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        if !(to[0].is_finite() && to[1].is_finite()) || index >= 4 {
            return;
        }
        self.corners[index][0] = to[0].clamp(-1e6, 1e6);
        self.corners[index][1] = to[1].clamp(-1e6, 1e6);
    }
    fn full_view(&self) -> Option<FullView> {
        let k = full_view_factor(self.screen());
        let mut big = self.clone();
        (big.width, big.height) = (self.width * k, self.height * k);
        upscale_corners(big.corners.iter_mut(), k);
        let mut out: Vec<Fragment> = Vec::new();
        texture(big.quad(), big.options, big.screen(), &mut out);
        Some(full_view_of(big.screen(), &out, [1.0, 1.0, 1.0], k))
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let mut marks = vec![Mark::Polyline {
            points: [0, 1, 2, 3, 0]
                .iter()
                .map(|&k| [self.corners[k][0], self.corners[k][1]])
                .collect(),
            role: Role::Ideal,
        }];
        marks.push(Mark::Segment {
            from: [self.corners[0][0], self.corners[0][1]],
            to: [self.corners[2][0], self.corners[2][1]],
            role: Role::Extension,
        });
        if let Some(Value::Pixel(x, y)) = step.var("pixel") {
            marks.push(Mark::PixelOutline { x: *x, y: *y });
        }
        // The texture panel: the image at the current level, one cell per texel of level 0
        // (a texel of level k covers 2ᵏ × 2ᵏ cells).
        let image = matches!(
            self.options.source,
            Source::CheckerImage | Source::NoiseImage
        );
        if !image {
            return marks;
        }
        let chain = MipChain::of(if self.options.source == Source::NoiseImage {
            crate::algo::texture::noise
        } else {
            crate::algo::texture::checker
        });
        let level = match step.var("level") {
            Some(Value::Int(k)) => (*k).clamp(0, 4) as usize,
            _ => 0,
        };
        let [px, py] = self.panel();
        let scale = 1usize << level;
        for j in 0..SIDE {
            for i in 0..SIDE {
                let rgb = chain.texel(level, (i / scale) as i64, (j / scale) as i64);
                marks.push(Mark::PixelFill {
                    x: px as i64 + i as i64,
                    y: py as i64 + j as i64,
                    rgb,
                });
            }
        }
        marks.push(Mark::Label {
            at: [px - 0.5, py + SIDE as f64 + 0.6],
            text: format!("texture, level {level} ({0}×{0})", SIDE >> level).into(),
        });
        if let Some(Value::Pixel(ti, tj)) = step.var("texel") {
            // The texel looked up: a block of 2ᵏ × 2ᵏ cells at level k.
            let s = scale as i64;
            let n = SIDE as i64 / s;
            let (x0, y0) = (
                px + (ti.rem_euclid(n) * s) as f64 - 0.5,
                py + (tj.rem_euclid(n) * s) as f64 - 0.5,
            );
            let (x1, y1) = (x0 + s as f64, y0 + s as f64);
            marks.push(Mark::Polyline {
                points: vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]],
                role: Role::Focus,
            });
        }
        if self.options.overlay {
            for (k, rgb) in LEVEL_RGB.iter().enumerate() {
                marks.push(Mark::PixelFill {
                    x: px as i64 + 3 * k as i64,
                    y: 0,
                    rgb: *rgb,
                });
                marks.push(Mark::Label {
                    at: [px + 3.0 * k as f64 + 0.6, 0.0],
                    text: format!("{k}").into(),
                });
            }
        }
        marks
    }
}
