//! A motion to show: the pose of every body at a sequence of times, and the keyframes the page
//! stores of it.
//!
//! The page does not store every frame: [`Trajectory::keyframes`] keeps the fewest frames such
//! that interpolating between them (positions linearly, orientations by normalized linear
//! interpolation of the quaternions, as the page does) moves no vertex of the drawing more than
//! [`KEYFRAME_TOLERANCE`] × the drawing's extent away from its exact place at any frame.

use super::ViewError;
use super::drawing::Drawing;
use crate::kinematics;
use crate::model::{Data, Model, Placement};
use nalgebra::{Isometry3, Point3, Quaternion, Translation3, UnitQuaternion, Vector3};

/// Largest distance, as a fraction of the drawing's extent, between a vertex drawn from
/// interpolated keyframes and its exact place: a pixel of a 1000-pixel-wide view.
pub const KEYFRAME_TOLERANCE: f64 = 1e-3;

/// The frames examined for keyframes at most: a longer trajectory is first sampled evenly to
/// this many frames (a smooth deployment needs a few dozen keyframes; this bounds the search).
pub const MAX_FRAMES: usize = 2001;

/// The poses of every body of a model at increasing times.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// Times (s), increasing.
    pub times: Vec<f64>,
    /// Drive angle at each time (rad).
    pub angles: Vec<f64>,
    /// `pose_w_b` of every body's centre-of-mass frame at each time, world frame.
    pub poses: Vec<Vec<Isometry3<f64>>>,
    /// The placement (body poses and joint axes) at the first time: the configuration the
    /// drawing is derived from.
    pub reference: Placement,
}

impl Trajectory {
    /// The trajectory of `model` driven through `angles` (rad) at `times` (s), placed by the
    /// model's closed form or loop closure ([`kinematics::place_at_rest`]).
    pub fn from_angles(model: &Model, times: &[f64], angles: &[f64]) -> Result<Self, ViewError> {
        if times.len() != angles.len() {
            return Err(ViewError::Length {
                what: "drive angles",
                expected: times.len(),
                got: angles.len(),
            });
        }
        let mut placements = Vec::with_capacity(times.len());
        let mut data = Data::new(model);
        for &q in angles {
            if !model.drive_range.contains(q) {
                return Err(ViewError::Angle {
                    angle: q,
                    range: model.drive_range.describe(),
                });
            }
            kinematics::place_at_rest(model, &mut data, q).map_err(|e| ViewError::Place {
                angle: q,
                reason: e.to_string(),
            })?;
            placements.push(data.placement.clone());
        }
        Self::from_placements(model, times, angles, placements)
    }

    /// The trajectory of `model` through the given placements (one per time; body poses and
    /// joint axes of every body and joint), e.g. a loop-closure solver's `Data::placement`s.
    pub fn from_placements(
        model: &Model,
        times: &[f64],
        angles: &[f64],
        placements: Vec<Placement>,
    ) -> Result<Self, ViewError> {
        if times.is_empty() {
            return Err(ViewError::Empty);
        }
        for (what, got) in [
            ("drive angles", angles.len()),
            ("placements", placements.len()),
        ] {
            if got != times.len() {
                return Err(ViewError::Length {
                    what,
                    expected: times.len(),
                    got,
                });
            }
        }
        if let Some(t) = times.iter().chain(angles).find(|x| !x.is_finite()) {
            return Err(ViewError::NotFinite { value: *t });
        }
        if let Some(w) = times.windows(2).find(|w| w[1] <= w[0]) {
            return Err(ViewError::Times {
                before: w[0],
                after: w[1],
            });
        }
        for p in &placements {
            if p.poses.len() != model.nbodies() {
                return Err(ViewError::Length {
                    what: "body poses",
                    expected: model.nbodies(),
                    got: p.poses.len(),
                });
            }
            if p.joints.len() != model.njoints() {
                return Err(ViewError::Length {
                    what: "joint axes",
                    expected: model.njoints(),
                    got: p.joints.len(),
                });
            }
            let finite = p.poses.iter().all(|x| {
                x.translation.vector.iter().all(|v| v.is_finite())
                    && x.rotation.coords.iter().all(|v| v.is_finite())
            });
            if !finite {
                return Err(ViewError::NotFinite { value: f64::NAN });
            }
        }
        let reference = placements.first().cloned().unwrap_or_default();
        Ok(Self {
            times: times.to_vec(),
            angles: angles.to_vec(),
            poses: placements.into_iter().map(|p| p.poses).collect(),
            reference,
        })
    }

    /// The diagonal (m) of the box around every joint point and centre of mass of the first
    /// frame and every centre of mass of the others.
    pub fn extent(&self) -> f64 {
        let mut points: Vec<nalgebra::Point3<f64>> =
            self.reference.joints.iter().map(|j| j.point).collect();
        points.extend(
            self.poses
                .iter()
                .flatten()
                .map(|p| nalgebra::Point3::from(p.translation.vector)),
        );
        super::drawing::bounding_diagonal(&points)
    }

    /// The drawing of `model` for this motion.
    pub fn drawing(&self, model: &Model) -> Drawing {
        Drawing::new(model, &self.reference, self.extent())
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Whether there is no frame (never true for a constructed trajectory).
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// Indices of the keyframes the page stores (see the module docs); the first and the last
    /// frame are always kept.
    ///
    /// Each keyframe is followed by the farthest frame that passes the test (found by doubling
    /// then bisection); the test bounds a body's vertex error by that of the centre `c` of its
    /// vertices plus the rotation error times their radius `r` around it:
    /// `|Δp + ΔR c| + ‖ΔR‖ r`, with `‖R_a − R_b‖ = 2 sin(θ/2) = 2 √(1 − (q_a·q_b)²)`.
    pub fn keyframes(&self, drawing: &Drawing) -> Vec<usize> {
        let n = self.len();
        if n == 0 {
            return Vec::new();
        }
        let stride = n.div_ceil(MAX_FRAMES).max(1);
        let mut candidates: Vec<usize> = (0..n).step_by(stride).collect();
        if candidates.last() != Some(&(n - 1)) {
            candidates.push(n - 1);
        }
        let spheres = body_spheres(drawing, self.poses.first().map_or(0, Vec::len));
        let tol = KEYFRAME_TOLERANCE * drawing.extent;
        let ok = |i: usize, j: usize| self.interpolates(&spheres, &candidates[i..=j], tol);
        let last = candidates.len() - 1;
        let mut keys = vec![candidates[0]];
        let mut i = 0;
        while i < last {
            // Doubling: the first step that fails (or the end) …
            let mut good = i + 1;
            let mut step = 1;
            let mut bad = None;
            while bad.is_none() {
                let j = (i + 2 * step).min(last);
                if ok(i, j) {
                    good = j;
                    if j == last {
                        break;
                    }
                    step *= 2;
                } else {
                    bad = Some(j);
                }
            }
            // … then bisection between the last success and the first failure.
            if let Some(mut hi) = bad {
                while hi - good > 1 {
                    let mid = (good + hi) / 2;
                    if ok(i, mid) {
                        good = mid;
                    } else {
                        hi = mid;
                    }
                }
            }
            keys.push(candidates[good]);
            i = good;
        }
        keys
    }

    /// Whether the frames strictly inside `window` are within `tol` of the interpolation
    /// between its ends, by the bound of [`Trajectory::keyframes`].
    fn interpolates(
        &self,
        spheres: &[Option<(Point3<f64>, f64)>],
        window: &[usize],
        tol: f64,
    ) -> bool {
        let (Some(&a), Some(&b)) = (window.first(), window.last()) else {
            return true;
        };
        let (ta, tb) = (self.times[a], self.times[b]);
        window[1..window.len() - 1].iter().all(|&k| {
            let s = (self.times[k] - ta) / (tb - ta);
            spheres.iter().enumerate().all(|(body, sphere)| {
                let Some((c, r)) = sphere else {
                    return true;
                };
                let pose = interpolate(&self.poses[a][body], &self.poses[b][body], s);
                let exact = &self.poses[k][body];
                let dot = pose.rotation.coords.dot(&exact.rotation.coords);
                let rotation = 2.0 * (1.0 - dot * dot).max(0.0).sqrt();
                (pose * c - exact * c).norm() + rotation * r <= tol
            })
        })
    }
}

/// Per body, the centre of the box around its solids' vertices and their largest distance from
/// it (body frame); `None` for a body without solids.
fn body_spheres(drawing: &Drawing, nbodies: usize) -> Vec<Option<(Point3<f64>, f64)>> {
    let mut out = vec![None; nbodies];
    for (b, slot) in out.iter_mut().enumerate() {
        let points: Vec<Point3<f64>> = drawing
            .solids
            .iter()
            .filter(|s| s.body == b)
            .flat_map(|s| s.vertices.iter().copied())
            .collect();
        if points.is_empty() {
            continue;
        }
        let lo = points
            .iter()
            .fold(Vector3::repeat(f64::INFINITY), |m, p| m.inf(&p.coords));
        let hi = points
            .iter()
            .fold(Vector3::repeat(f64::NEG_INFINITY), |m, p| m.sup(&p.coords));
        let c = Point3::from((lo + hi) / 2.0);
        let r = points.iter().map(|p| (p - c).norm()).fold(0.0, f64::max);
        *slot = Some((c, r));
    }
    out
}

/// The pose between `a` (s = 0) and `b` (s = 1) as the page interpolates it: the position
/// linearly, the orientation by normalized linear interpolation of the quaternions (on the
/// same hemisphere).
pub fn interpolate(a: &Isometry3<f64>, b: &Isometry3<f64>, s: f64) -> Isometry3<f64> {
    let p = a.translation.vector.lerp(&b.translation.vector, s);
    let qa = a.rotation.coords;
    let mut qb = b.rotation.coords;
    if qa.dot(&qb) < 0.0 {
        qb = -qb;
    }
    let q = UnitQuaternion::new_normalize(Quaternion::from(qa.lerp(&qb, s)));
    Isometry3::from_parts(Translation3::from(p), q)
}

/// The unit quaternion `(w, x, y, z)` of `q` on the hemisphere of `previous` (so that frames
/// interpolate the short way and their differences stay small).
pub fn continuous(q: &UnitQuaternion<f64>, previous: Option<[f64; 4]>) -> [f64; 4] {
    let c = [q.w, q.i, q.j, q.k];
    match previous {
        Some(p) if c.iter().zip(&p).map(|(a, b)| a * b).sum::<f64>() < 0.0 => c.map(|x| -x),
        _ => c,
    }
}

/// The position of a pose.
pub fn position(pose: &Isometry3<f64>) -> Vector3<f64> {
    pose.translation.vector
}
