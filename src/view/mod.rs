//! Pictures of a mechanism: the self-contained HTML page with its 3D view ([`html`]) and the
//! icon ([`icon`], an FMU's `model.png`), both from a [`Model`] and a [`Trajectory`] alone.
//!
//! - [`drawing`] derives the drawing from the model: bars, hubs, the base, the drive joint.
//! - [`trajectory`] holds the motion (every body's pose at each time) and picks the keyframes
//!   the page stores.
//! - [`raster`] is the camera, the shading and a small rasterizer (the icon).
//! - `page` writes the HTML; its script (`viewer.js`, plain Canvas 2D, no library) renders the
//!   drawing with the camera, shading and face order of [`raster`].
//!
//! Everything here is pure: model and motion in, a `String` or an [`raster::Image`] out.
//!
//! ```
//! use screwfmu::mechanisms::sle3;
//! use screwfmu::view::{self, Page, Trajectory};
//! let model = sle3::build(&sle3::TripleSleParams::default()).unwrap();
//! let times: Vec<f64> = (0..=20).map(|k| 0.1 * k as f64).collect();
//! let angles: Vec<f64> = times.iter().map(|&t| sle3::default_scenario(t).0).collect();
//! let traj = Trajectory::from_angles(&model, &times, &angles).unwrap();
//! let page = Page { title: "TripleSLE", ..Page::default() };
//! let html = view::html(&model, &traj, &page).unwrap();
//! assert!(html.contains("<canvas id=\"v3d-canvas\""));
//! let icon = view::icon(&model, &traj, 64).unwrap();
//! assert_eq!(icon.rgba.len(), 4 * 64 * 64);
//! ```

pub mod drawing;
mod page;
pub mod raster;
pub mod trajectory;

pub use page::{Page, STYLE, escape, html, view_section};
pub use trajectory::Trajectory;

use crate::model::Model;

/// Why a picture cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ViewError {
    /// The trajectory has no frame.
    #[error("the trajectory has no frame")]
    Empty,
    /// A list does not have one entry per frame, body or joint.
    #[error("{got} {what} where {expected} are needed")]
    Length {
        /// What the list holds.
        what: &'static str,
        /// The length needed.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// Times do not increase.
    #[error("times must increase: {after} s follows {before} s")]
    Times {
        /// The earlier time (s).
        before: f64,
        /// The time that does not follow it (s).
        after: f64,
    },
    /// A value is NaN or infinite.
    #[error("a time, angle or pose is not finite ({value})")]
    NotFinite {
        /// The value.
        value: f64,
    },
    /// The model cannot be placed at a drive angle (loop closure failed there).
    #[error("cannot place the mechanism at drive angle {angle} rad: {reason}")]
    Place {
        /// The angle (rad).
        angle: f64,
        /// Why, in words.
        reason: String,
    },
    /// A drive angle the model cannot be placed at.
    #[error("drive angle {angle} rad is outside the admissible range {range}")]
    Angle {
        /// The angle (rad).
        angle: f64,
        /// The admissible range, in words.
        range: String,
    },
}

/// Checks that `traj` has a pose for every body of `model` at every frame.
fn check(model: &Model, traj: &Trajectory) -> Result<(), ViewError> {
    if traj.is_empty() {
        return Err(ViewError::Empty);
    }
    for poses in &traj.poses {
        if poses.len() != model.nbodies() {
            return Err(ViewError::Length {
                what: "body poses",
                expected: model.nbodies(),
                got: poses.len(),
            });
        }
    }
    if traj.reference.joints.len() != model.njoints() {
        return Err(ViewError::Length {
            what: "joint axes",
            expected: model.njoints(),
            got: traj.reference.joints.len(),
        });
    }
    Ok(())
}

/// The icon: the drawing at the trajectory's middle frame in the default view, `size × size`
/// pixels on a transparent background (the camera fits the drawing at that frame).
pub fn icon(model: &Model, traj: &Trajectory, size: usize) -> Result<raster::Image, ViewError> {
    check(model, traj)?;
    let drawing = traj.drawing(model);
    let mid = &traj.poses[traj.len() / 2];
    let points: Vec<nalgebra::Point3<f64>> = drawing
        .solids
        .iter()
        .flat_map(|s| {
            let pose = mid.get(s.body).copied().unwrap_or_default();
            s.vertices.iter().map(move |v| pose * v)
        })
        .collect();
    let camera = raster::fit(&points, drawing.up);
    Ok(raster::render(&drawing, mid, &camera, size))
}

/// The icon of a rigid body of `mass` (kg) and `inertia` (kg·m², about the centre of mass):
/// its equivalent uniform box (same mass and principal moments, along the principal axes; a cube
/// of 1 m for inertias no box has) and a red pin from the centre of mass through `mark` (m, from
/// the centre of mass), e.g. a spacecraft bus and its attachment point.
pub fn bus_icon(
    mass: f64,
    inertia: &nalgebra::Matrix3<f64>,
    mark: &nalgebra::Vector3<f64>,
    size: usize,
) -> raster::Image {
    let drawing = drawing::Drawing::equivalent_box(mass, inertia, mark);
    let poses = [nalgebra::Isometry3::identity()];
    let points: Vec<nalgebra::Point3<f64>> = drawing
        .solids
        .iter()
        .flat_map(|s| s.vertices.iter().copied())
        .collect();
    let camera = raster::fit(&points, drawing.up);
    raster::render(&drawing, &poses, &camera, size)
}
