//! The camera, the shading and a small software rasterizer: the icon (`model.png`) is the
//! drawing rendered here exactly as the page's script renders it (same camera, same flat
//! shading, same back-to-front order of the faces), without the page's edge lines.
//!
//! # Camera
//! An orbit camera looks at `target` from the direction
//! `cos(el) (cos(az) e1 + sin(az) e2) + sin(el) up`, where `up` is the drawing's up, `e1` the
//! world axis x made orthogonal to it (or y when x is along up) and `e2 = up × e1`; it is at the
//! distance that fits a sphere of `radius` in the vertical field of view `fov`.
//! Faces are flat-shaded: `AMBIENT + DIFFUSE · max(0, n · l)` with `l` a light fixed to the
//! camera, above and left of it. The faces turned to the camera are painted far to near.

use super::drawing::Drawing;
use nalgebra::{Isometry3, Point3, Unit, Vector3};

/// Ambient share of the shading: a face turned away from the light keeps 40 % of its colour.
pub const AMBIENT: f64 = 0.4;
/// Diffuse share of the shading (ambient + diffuse = 1: a face facing the light has its colour).
pub const DIFFUSE: f64 = 0.6;
/// The light's direction in the camera frame (right, up, towards the viewer), unnormalized.
pub const LIGHT: [f64; 3] = [-0.35, 0.6, 0.75];
/// Default azimuth of the views (rad): a three-quarter view.
pub const DEFAULT_AZIMUTH: f64 = -0.95;
/// Default elevation of the views (rad): 28° above the horizon.
pub const DEFAULT_ELEVATION: f64 = 0.49;
/// Vertical field of view (rad): 30°, a mild perspective.
pub const FIELD_OF_VIEW: f64 = std::f64::consts::FRAC_PI_6;
/// Share of the view's height the fitted sphere spans: a margin around the mechanism.
pub const FILL: f64 = 0.92;
/// Samples per pixel side of the rasterizer (16 samples per pixel: smooth edges).
const SUPERSAMPLING: usize = 4;

/// An orbit camera (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The point looked at (world frame, m).
    pub target: Point3<f64>,
    /// Radius (m) of the sphere around `target` the view fits.
    pub radius: f64,
    /// The views' up (world frame).
    pub up: Unit<Vector3<f64>>,
    /// Azimuth (rad).
    pub azimuth: f64,
    /// Elevation (rad).
    pub elevation: f64,
}

/// The horizontal axes `(e1, e2)` of the views for `up`.
pub fn horizontal_axes(up: &Unit<Vector3<f64>>) -> (Vector3<f64>, Vector3<f64>) {
    let x = if up.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let e1 = (x - up.as_ref() * up.dot(&x)).normalize();
    (e1, up.cross(&e1))
}

/// A point in the camera frame: right, up and depth in front of the camera (m).
#[derive(Clone, Copy, Debug)]
struct Projector {
    eye: Point3<f64>,
    right: Vector3<f64>,
    up: Vector3<f64>,
    forward: Vector3<f64>,
    focal: f64,
    cx: f64,
    cy: f64,
}

impl Projector {
    fn new(cam: &Camera, width: f64, height: f64) -> Self {
        let (e1, e2) = horizontal_axes(&cam.up);
        let (ca, sa) = (cam.azimuth.cos(), cam.azimuth.sin());
        let (ce, se) = (cam.elevation.cos(), cam.elevation.sin());
        let dir = ce * (ca * e1 + sa * e2) + se * cam.up.as_ref();
        let half = FIELD_OF_VIEW / 2.0;
        let distance = cam.radius / half.sin();
        let eye = cam.target + distance * dir;
        let forward = -dir;
        let right = forward.cross(&cam.up).normalize();
        let up = right.cross(&forward);
        let focal = FILL * height / 2.0 / half.tan();
        Self {
            eye,
            right,
            up,
            forward,
            focal,
            cx: width / 2.0,
            cy: height / 2.0,
        }
    }

    /// Screen coordinates (pixels, y down) and depth (m).
    fn project(&self, p: &Point3<f64>) -> (f64, f64, f64) {
        let d = p - self.eye;
        let depth = d.dot(&self.forward).max(1e-9);
        (
            self.cx + self.focal * d.dot(&self.right) / depth,
            self.cy - self.focal * d.dot(&self.up) / depth,
            depth,
        )
    }
}

/// An RGBA image, rows top to bottom, 8 bits per channel, straight alpha.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    /// Width (pixels).
    pub width: usize,
    /// Height (pixels).
    pub height: usize,
    /// `4 · width · height` bytes.
    pub rgba: Vec<u8>,
}

/// A face ready to paint: screen polygon, depth, colour.
struct Painted {
    points: Vec<(f64, f64)>,
    depth: f64,
    rgb: [f64; 3],
}

/// The shade of a face of world normal `n` seen by `p`: `AMBIENT + DIFFUSE · max(0, n · l)`.
fn shade(p: &Projector, n: &Vector3<f64>) -> f64 {
    let l = Vector3::from(LIGHT).normalize();
    let n_cam = Vector3::new(n.dot(&p.right), n.dot(&p.up), -n.dot(&p.forward));
    AMBIENT + DIFFUSE * n_cam.dot(&l).max(0.0)
}

/// The faces of `drawing` at `poses` turned to the camera, far to near.
fn faces(drawing: &Drawing, poses: &[Isometry3<f64>], p: &Projector) -> Vec<Painted> {
    let mut out = Vec::new();
    for solid in &drawing.solids {
        let Some(pose) = poses.get(solid.body) else {
            continue;
        };
        let world: Vec<Point3<f64>> = solid.vertices.iter().map(|v| pose * v).collect();
        for face in &solid.faces {
            let pts: Vec<&Point3<f64>> = face.iter().filter_map(|&i| world.get(i)).collect();
            let (Some(a), Some(b), Some(c)) = (pts.first(), pts.get(1), pts.get(2)) else {
                continue;
            };
            let n = (*b - *a).cross(&(*c - *a));
            let centroid =
                Point3::from(pts.iter().map(|q| q.coords).sum::<Vector3<f64>>() / pts.len() as f64);
            if n.dot(&(p.eye - centroid)) <= 0.0 {
                continue;
            }
            let n = n.normalize();
            let s = shade(p, &n);
            let rgb = solid.role.rgb().map(|c| f64::from(c) * s);
            let projected: Vec<(f64, f64, f64)> = pts.iter().map(|q| p.project(q)).collect();
            let depth = projected.iter().map(|q| q.2).sum::<f64>() / projected.len() as f64;
            out.push(Painted {
                points: projected.iter().map(|q| (q.0, q.1)).collect(),
                depth,
                rgb,
            });
        }
    }
    // Far to near; the sort is stable, so equal depths keep the drawing's order.
    out.sort_by(|a, b| b.depth.total_cmp(&a.depth));
    out
}

/// Renders `drawing` at `poses` (one per body) seen by `camera` into a `size × size` image on a
/// transparent background.
pub fn render(drawing: &Drawing, poses: &[Isometry3<f64>], camera: &Camera, size: usize) -> Image {
    let n = size * SUPERSAMPLING;
    let p = Projector::new(camera, n as f64, n as f64);
    // One colour per sample, painted far to near; alpha 0 where nothing is.
    let mut samples = vec![[0.0f64; 4]; n * n];
    for face in faces(drawing, poses, &p) {
        fill_convex(&face.points, n, |x, y| {
            if let Some(s) = samples.get_mut(y * n + x) {
                *s = [face.rgb[0], face.rgb[1], face.rgb[2], 1.0];
            }
        });
    }
    let mut rgba = vec![0u8; 4 * size * size];
    for y in 0..size {
        for x in 0..size {
            let mut acc = [0.0f64; 4];
            for sy in 0..SUPERSAMPLING {
                for sx in 0..SUPERSAMPLING {
                    let k = (y * SUPERSAMPLING + sy) * n + x * SUPERSAMPLING + sx;
                    if let Some(s) = samples.get(k) {
                        for c in 0..3 {
                            acc[c] += s[c] * s[3];
                        }
                        acc[3] += s[3];
                    }
                }
            }
            let o = 4 * (y * size + x);
            if acc[3] > 0.0 {
                let count = (SUPERSAMPLING * SUPERSAMPLING) as f64;
                for c in 0..3 {
                    rgba[o + c] = (acc[c] / acc[3]).round().clamp(0.0, 255.0) as u8;
                }
                rgba[o + 3] = (255.0 * acc[3] / count).round() as u8;
            }
        }
    }
    Image {
        width: size,
        height: size,
        rgba,
    }
}

/// Calls `put(x, y)` for every sample whose centre lies in the convex polygon `pts` (either
/// orientation), clipped to `[0, n)²`.
fn fill_convex(pts: &[(f64, f64)], n: usize, mut put: impl FnMut(usize, usize)) {
    let ymin = pts.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let ymax = pts.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    if !(ymin.is_finite() && ymax.is_finite()) {
        return;
    }
    let y0 = (ymin - 0.5).ceil().max(0.0) as usize;
    let y1 = ((ymax - 0.5).floor().min(n as f64 - 1.0)).max(-1.0);
    if y1 < 0.0 {
        return;
    }
    for y in y0..=(y1 as usize) {
        let yc = y as f64 + 0.5;
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for (k, a) in pts.iter().enumerate() {
            let b = pts[(k + 1) % pts.len()];
            if (a.1 <= yc && yc < b.1) || (b.1 <= yc && yc < a.1) {
                let x = a.0 + (yc - a.1) * (b.0 - a.0) / (b.1 - a.1);
                lo = lo.min(x);
                hi = hi.max(x);
            }
        }
        if lo > hi {
            continue;
        }
        let x0 = (lo - 0.5).ceil().max(0.0) as usize;
        let x1 = (hi - 0.5).floor().min(n as f64 - 1.0);
        if x1 < 0.0 {
            continue;
        }
        for x in x0..=(x1 as usize) {
            put(x, y);
        }
    }
}

/// The camera that fits `points` (world frame) in the default view.
pub fn fit(points: &[Point3<f64>], up: Unit<Vector3<f64>>) -> Camera {
    let mut lo = Vector3::repeat(f64::INFINITY);
    let mut hi = Vector3::repeat(f64::NEG_INFINITY);
    for p in points {
        lo = lo.inf(&p.coords);
        hi = hi.sup(&p.coords);
    }
    let (target, radius) = if points.is_empty() {
        (Point3::origin(), 1.0)
    } else {
        let c = Point3::from((lo + hi) / 2.0);
        let r = points.iter().map(|p| (p - c).norm()).fold(0.0, f64::max);
        (c, r.max(1e-9))
    };
    Camera {
        target,
        radius,
        up,
        azimuth: DEFAULT_AZIMUTH,
        elevation: DEFAULT_ELEVATION,
    }
}
