//! The registry: every lesson, in the booklet's order, and the booklet's sections for the
//! lesson picker's headings. The one list of lessons: the app's picker, the command line
//! (`pixelstep list`), the tests and the browser tests (which ask `pixelstep list`) all read it.
//!
//! Adding a lesson (Wu's line took eleven files before the browser tests read this list):
//! 1. `src/algo/<name>.rs`: the algorithm, generic over [`crate::trace::Recorder`], and its
//!    `pub mod` and its row in the table of `src/algo/mod.rs`'s docs.
//! 2. `src/lessons/<name>.rs`: the listing (`line`; `fixed` where it differs from the booklet,
//!    saying what and why, with its ERRATA; `.writes()` on every line that writes pixels;
//!    `.says(&[…])` where a line's sentence must name its result), the [`super::About`] (id,
//!    section, title, versions, notes) and the [`super::Lesson`] impl (inputs, `record`,
//!    `marks`, handles and `drag`). Record each step before the pixels it writes.
//! 3. Here: its place in [`all`] (booklet order), and a new section's heading in [`SECTIONS`];
//!    and its `pub mod` in `src/lessons/mod.rs`.
//! 4. Optional: the lessons it is compared beside (`src/compare.rs`), and Your code (a contract,
//!    a solution and scripts: `src/student/`, `tests/student/scripts/<id>/`).
//! 5. Tests: `tests/<name>.rs` against an independent reference, and the algorithm in
//!    `tests/fuzz.rs`; the shared ones (what the student reads, labels, stepping, ties, the
//!    screens, the UI, the browser tours) take it from this list by themselves.
//! 6. The README: its row in the lessons table, and the parameter tables regenerated
//!    (`cargo run --no-default-features -- list --params --markdown`; `tests/params.rs` says so).

use super::Lesson;

/// Every lesson, sorted by booklet section, each with its default inputs.
pub fn all() -> Vec<Box<dyn Lesson>> {
    vec![
        Box::new(super::ndc::Ndc::default()),
        Box::new(super::dda_line::DdaLine::default()),
        Box::new(super::grid_walk::GridWalk::default()),
        Box::new(super::aa_line::AaLine::default()),
        Box::new(super::triangle_fill::TriangleFill::default()),
        Box::new(super::polygon_fill::PolygonFill::default()),
        Box::new(super::perspective::Perspective::default()),
        Box::new(super::forward_diff::ForwardDiff::default()),
        Box::new(super::implicit_curve::ImplicitCurve::default()),
        Box::new(super::bresenham::Bresenham::default()),
        Box::new(super::circle::Circle::default()),
        Box::new(super::zbuffer::ZBuffer::default()),
        Box::new(super::gouraud_phong::GouraudPhong::default()),
        Box::new(super::texture::Texture::default()),
        Box::new(super::fog::Fog::default()),
        Box::new(super::transparency::Transparency::default()),
        Box::new(super::clipping::Clipping::default()),
        Box::new(super::hierarchy::Hierarchy::default()),
        Box::new(super::ray_generation::RayGeneration::default()),
        Box::new(super::ray_plane::RayPlane::default()),
        Box::new(super::ray_sphere::RaySphere::default()),
        Box::new(super::ray_aabb::RayAabb::default()),
        Box::new(super::inverse_mapping::InverseMapping::default()),
        Box::new(super::lighting::Lighting::default()),
        Box::new(super::refract::Refract::default()),
        Box::new(super::raytrace::Raytrace::default()),
        Box::new(super::global_illumination::GlobalIllumination::default()),
        Box::new(super::photon_map::PhotonMapLesson::default()),
        Box::new(super::sampling::Sampling::default()),
    ]
}

/// The lesson with id `id`, with its default inputs.
pub fn by_id(id: &str) -> Option<Box<dyn Lesson>> {
    all().into_iter().find(|l| l.id() == id)
}

/// The chapters and sections of the booklet, for the lesson picker's headings.
pub const SECTIONS: &[(&str, &str)] = &[
    ("1", "Rasterization"),
    ("1.4", "Rasterizing a line segment"),
    ("1.5", "Polygon contents"),
    ("1.6", "Extensions of DDA"),
    ("1.7", "Fragment shading"),
    ("1.8", "Rasterization-time clipping"),
    ("2", "Ray tracing"),
    ("2.1", "Introduction to ray tracing"),
    ("2.2", "Primary rays"),
    ("2.3", "Rays and intersections"),
    ("2.4", "Inverse mapping"),
    ("2.5", "Direct illumination"),
    ("2.6", "Shadows, reflection, refraction"),
    ("2.7", "Photon mapping"),
    ("2.8", "Sampling"),
];
