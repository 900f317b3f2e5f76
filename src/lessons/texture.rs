//! Lesson `texture`: §1.7, a textured quad in perspective: texture coordinates per fragment,
//! the texel looked up, filtering and mip-mapping, procedural textures and bump mapping.

use super::params::{parse_choice, parse_num, parse_numbers, unknown_input};
use super::refine::Part;
use super::{
    fixed, full_view_factor, full_view_of, line, screen_field, step_pixel_mark, upscale_corners,
    About, FullView, Handle, Lesson, ListingLine, Mark, Param, Role, Version,
};
use crate::algo::texture::{
    texture, Bump, Filter, Interp, MipChain, Options, Source, TexVertex, LEVEL_BLEND, LEVEL_RGB,
    LEVEL_TEXELS, LEVEL_WEIGHTS, NEAREST_TEXEL, SIDE,
};
use crate::algo::Screen;
use crate::trace::{fmt_num, Step, Trace, Value};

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
        "Texture coordinates repeat: a texel index is taken mod the level's size T. \
         nearest: texel (⌊u·T⌋ mod T, ⌊v·T⌋ mod T) of level 0. bilinear: the four texel \
         centres of level 0 around (u·T − ½, v·T − ½), weighted (1 − fx)(1 − fy), fx(1 − fy), \
         (1 − fx)fy, fx·fy by the point's fractions fx, fy. mipmap: bilinear in levels ⌊λ⌋ \
         and ⌊λ⌋ + 1 (λ clamped to 0..4), weighted 1 − frac λ and frac λ. The variables list \
         the texels read, wrapped, and their weights. Procedural textures compute the colour \
         from (u, v) instead.",
    ),
    line(5, 1, "light it (bump map) and plot the colour").writes(),
];

const INTERPS: &[&str] = &["perspective", "linear"];
const FILTERS: &[&str] = &["mipmap", "bilinear", "nearest"];
const SOURCES: &[&str] = &["checker", "noise", "checker-function", "noise-function"];
const BUMPS: &[&str] = &["off", "phong", "gouraud"];
const ON_OFF: &[&str] = &["off", "on"];

/// One level a fragment's lookup read, as its trace shows it.
#[derive(Clone, Debug, PartialEq)]
pub struct LevelRead {
    /// The mip level.
    pub level: usize,
    /// The texels read there, wrapped into the level's size.
    pub texels: Vec<(i64, i64)>,
    /// Each texel's weight within the level (they sum to 1).
    pub texel_weights: Vec<f64>,
    /// The level's weight in the texture colour (the two of mip-mapping sum to 1).
    pub weight: f64,
}

/// The levels and texels step `step` of the texture lesson read, from its variables: none
/// before line 4 or for a procedural texture; one level for nearest and bilinear, one or two
/// for mipmap.
pub fn texels_read(step: &Step) -> Vec<LevelRead> {
    if let Some(Value::Pixel(i, j)) = step.var(NEAREST_TEXEL) {
        return vec![LevelRead {
            level: 0,
            texels: vec![(*i, *j)],
            texel_weights: vec![1.0],
            weight: 1.0,
        }];
    }
    let mut reads: Vec<LevelRead> = (0..LEVEL_TEXELS.len())
        .filter_map(|level| {
            match (
                step.var(LEVEL_TEXELS[level]),
                step.var(LEVEL_WEIGHTS[level]),
            ) {
                (Some(Value::Pixels(t)), Some(Value::Numbers(w))) => Some(LevelRead {
                    level,
                    texels: t.clone(),
                    texel_weights: w.clone(),
                    weight: 1.0,
                }),
                _ => None,
            }
        })
        .collect();
    // Mip-mapping: the levels' own weights, lower level first.
    if let Some(Value::Numbers(w)) = LEVEL_BLEND.iter().find_map(|name| step.var(name)) {
        for (read, w) in reads.iter_mut().zip(w) {
            read.weight = *w;
        }
    }
    reads
}

/// The texture lesson: a quad in perspective and the texture beside it.
#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    /// The corners `x, y, w`, in order: near left, near right, far right, far left.
    pub corners: [[f64; 3]; 4],
    /// How many times the texture repeats across the quad.
    pub repeat: f64,
    /// The lesson's choices.
    pub options: Options,
    /// The screen (its width and height are inputs).
    pub screen: Screen,
}

impl Default for Texture {
    fn default() -> Self {
        Self {
            // A row above the bottom edge, so that the near corners' names stay clear of
            // the axis numbers under the grid.
            corners: [
                [0.5, 1.5, 1.0],
                [30.5, 1.5, 1.0],
                [20.0, 19.5, 5.0],
                [11.0, 19.5, 5.0],
            ],
            repeat: 2.0,
            options: Options {
                interp: Interp::Perspective,
                filter: Filter::Mipmap,
                source: Source::CheckerImage,
                overlay: false,
                bump: Bump::Off,
            },
            screen: Screen::new(50, 22),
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

    /// Where the texture panel's lower-left cell is: right of the quad's default area, above
    /// the near right corner's name. Its title goes on the two rows above it.
    fn panel(&self) -> [f64; 2] {
        [self.screen.width as f64 - SIDE as f64 - 1.0, 3.0]
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "texture",
    section: "1.7",
    title: "Texture mapping and mip-maps",
    resizable: true,
    listed_by: &[],
    versions: &[Version {
        caption: "§1.7 — texture mapping in perspective",
        listing: &LISTING,
    }],
    notes: &[
        "A floor in perspective: its far edge has w = 5, so the texture shrinks there and \
         each pixel spans several texels (ρ > 1). The right-hand panel is the texture \
         itself, one cell per texel of level 0, at a level the current fragment reads, \
         with the texels read there outlined; mipmap reads two levels, and the panel \
         shows the one with the larger weight; the variables give both levels' weights.",
        "filter = nearest or bilinear samples level 0 only and shimmers in the distance; \
         mipmap averages the right amount away. overlay = on colours each fragment by \
         its level: orange 0, yellow-orange 1, yellow 2, green 3, blue 4.",
        "interp = linear interpolates u and v directly: the checks' straight lines bend \
         at the diagonal where the two triangles meet.",
        "The -function textures compute the colour from (u, v) with no texels at all: \
         nothing to average, so they alias in the distance. bump = phong tilts each \
         fragment's normal by a bump map's slope and lights it; bump = gouraud lights \
         only the four corners, where the flat normal sees no bumps: they vanish.",
    ],
};
impl Lesson for Texture {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        let o = self.options;
        vec![
            Param::numbers(
                "corners",
                self.corners.iter().flatten().copied().collect(),
                "12 numbers; x, y in -1e6..1e6, w in 0.01..1000",
                "the floor's corners, x,y,w ×4: near left, near right, far right, far left",
            ),
            Param::num(
                "repeat",
                self.repeat,
                "0.01..64",
                "how many times the texture repeats across the floor",
            ),
            Param::choice(
                "texture",
                name_of(o.source, &SOURCE_NAMES),
                SOURCES,
                "the checker or noise image, or its procedural -function form",
            ),
            Param::choice(
                "filter",
                name_of(o.filter, &FILTER_NAMES),
                FILTERS,
                "how texels are read: mip-mapped, bilinear or nearest",
            ),
            Param::choice(
                "interp",
                name_of(o.interp, &INTERP_NAMES),
                INTERPS,
                "u, v interpolated perspective-correct or (wrongly) linearly",
            ),
            Param::choice(
                "overlay",
                if o.overlay { "on" } else { "off" },
                ON_OFF,
                "colour each fragment by its mip level",
            ),
            Param::choice(
                "bump",
                name_of(o.bump, &BUMP_NAMES),
                BUMPS,
                "a bump map, lit per fragment (phong: it shows) or per vertex (gouraud: it cannot)",
            ),
        ]
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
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
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    screen_field!();
    /// The floor; right of it, the texture panel, which has texels, not pixels.
    fn grid_columns(&self) -> i64 {
        (self.panel()[0] as i64).clamp(1, self.screen.width)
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
                hollow: false,
                away_from: None,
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
    fn full_view_part(&self, part: &Part) -> Option<FullView> {
        let k = full_view_factor(self.screen());
        let mut big = self.clone();
        big.screen = Screen::new(self.screen.width * k, self.screen.height * k);
        upscale_corners(big.corners.iter_mut(), k);
        let mut out = part.pixels();
        texture(big.quad(), big.options, big.screen(), &mut out);
        Some(full_view_of(
            big.screen(),
            &out.fragments,
            [1.0, 1.0, 1.0],
            k,
        ))
    }
    /// Each pixel's texel depends on that pixel alone (its uv and their derivatives).
    fn full_view_refines(&self) -> bool {
        true
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let mut marks = vec![Mark::Polyline {
            points: [0, 1, 2, 3, 0]
                .iter()
                .map(|&k| [self.corners[k][0], self.corners[k][1]])
                .collect(),
            role: Role::Ideal,
        }];
        marks.push(Mark::segment(
            [self.corners[0][0], self.corners[0][1]],
            [self.corners[2][0], self.corners[2][1]],
            Role::Extension,
        ));
        marks.extend(step_pixel_mark(step));
        // The texture panel: the image at one level read, one cell per texel of level 0 (a
        // texel of level k covers 2ᵏ × 2ᵏ cells), with the texels read there outlined.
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
        let reads = texels_read(step);
        // Mip-mapping reads two levels: the panel shows the one with the larger weight (the
        // lower on a tie), and says what the other one weighs.
        let shown = reads
            .iter()
            .enumerate()
            .max_by(|(a, x), (b, y)| x.weight.total_cmp(&y.weight).then(b.cmp(a)))
            .map(|(k, _)| k);
        let level = shown.map_or(0, |k| reads[k].level);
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
        let size = |k: usize| format!("level {k} ({0}×{0})", SIDE >> k);
        // Short enough for the panel's width: the variables have the rest.
        let title = match (shown, reads.len()) {
            (None, _) => format!("texture {}", size(level)),
            (Some(_), 1) => format!(
                "texture {}, {} read outlined",
                size(level),
                if reads[0].texels.len() == 1 {
                    "the texel"
                } else {
                    "texels"
                }
            ),
            // The other level's weight is in the variables: a second label, above this one,
            // had no room there on a projector's large text and was moved onto the texture.
            (Some(k), _) => format!(
                "texture {}, weight {}",
                size(level),
                fmt_num(reads[k].weight)
            ),
        };
        marks.push(Mark::label(
            [px - 0.5, py + SIDE as f64 + 0.2],
            title.into(),
        ));
        if let Some(k) = shown {
            // The texels read: a block of 2ᵏ × 2ᵏ cells each at level k (already wrapped).
            let s = scale as i64;
            for &(ti, tj) in &reads[k].texels {
                let (x0, y0) = (px + (ti * s) as f64 - 0.5, py + (tj * s) as f64 - 0.5);
                let (x1, y1) = (x0 + s as f64, y0 + s as f64);
                marks.push(Mark::Polyline {
                    points: vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]],
                    role: Role::Focus,
                });
            }
        }
        if self.options.overlay {
            // The overlay's key, on the top row: clear of the near corners' names (below
            // the panel) and of the axis numbers.
            let row = self.screen.height - 1;
            for (k, rgb) in LEVEL_RGB.iter().enumerate() {
                marks.push(Mark::PixelFill {
                    x: px as i64 + 3 * k as i64,
                    y: row,
                    rgb: *rgb,
                });
                marks.push(Mark::label(
                    [px + 3.0 * k as f64 + 0.6, row as f64],
                    format!("{k}").into(),
                ));
            }
        }
        marks
    }
}
