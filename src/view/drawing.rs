//! The drawing of a mechanism, derived from its model alone: every body becomes convex solids
//! (prisms) in its own frame, which the page (in JavaScript) and the icon (in Rust, [`super::raster`])
//! move with the body's pose and render the same way.
//!
//! # How a body is drawn
//! A body's *anchors* are the points where its joints' axes pass, in the body's frame (constant:
//! the body is rigid). With `spread` the largest distance between two anchors of a body:
//! - a **hub** (spread ≤ [`HUB_SPREAD_RATIO`] × the largest spread of any body: the joints are
//!   close together, as on a node or a hub) is a cube around the anchors' centroid;
//! - otherwise a **bar**: a hexagonal prism between the two anchors farthest apart, one side
//!   facing along the axis of the joint at its first end, plus a strut from each other anchor
//!   that lies off that segment to its nearest point on it (an L- or T-shaped body);
//! - a body with one joint only gets its centre of mass as a second anchor.
//!
//! The fixed body is drawn as the **base** (its shape in the base colour on a ground plate,
//! normal to "up": against gravity, or +z without gravity); the **drive joint** is marked by a
//! red pin along its axis, carried by the joint's second body.
//!
//! Sizes follow the mechanism: the bar thickness is [`BAR_THICKNESS_RATIO`] × the median bar
//! length, within [`MIN_THICKNESS_RATIO`] and [`MAX_THICKNESS_RATIO`] × the extent (the diagonal of the box around every
//! joint point and centre of mass at the reference configuration and every centre of mass along
//! the motion).

use crate::model::{Model, Placement};
use nalgebra::{Matrix3, Point3, Unit, Vector3};

/// A body is a hub when its anchors spread at most this fraction of the largest spread of any
/// body: the scissor mechanisms' hubs and nodes spread 2.5 % (triple SLE: 0.1 m against 4 m
/// links) and 5 % (double hoop: 0.1 m against 2 m rods); their shortest bars, the hoop's chord
/// halves, spread more than 20 %.
pub const HUB_SPREAD_RATIO: f64 = 0.15;

/// Bar thickness as a fraction of the median bar length: visible at the page's size without
/// hiding the pivots (the real sections, e.g. paper 1's 0.02 m × 0.05 m for 4 m links, would be
/// thinner than a pixel).
pub const BAR_THICKNESS_RATIO: f64 = 0.025;

/// Largest bar thickness as a fraction of the extent, for mechanisms made of a few long bars.
pub const MAX_THICKNESS_RATIO: f64 = 0.012;

/// Sides of a bar's cross-section polygon (a hexagon reads as a round bar at six faces).
const BAR_SIDES: usize = 6;

/// Sides of the drive pin (a cylinder along the drive axis).
const PIN_SIDES: usize = 12;

/// Radius of the drive pin, in bar thicknesses: wider than the bars it passes.
const DRIVE_PIN_RADIUS: f64 = 0.7;

/// How far the drive pin sticks out of the bodies around it, in bar thicknesses.
const DRIVE_PIN_OUT: f64 = 2.5;

/// Smallest hub half size, in bar thicknesses: a hub is wider than the bars it joins.
const HUB_MIN_HALF: f64 = 1.6;

/// Half the side of the cube of a hub whose anchors spread `s`: around them with a bar
/// thickness to spare.
fn hub_half_size(s: f64, thickness: f64) -> f64 {
    (s / 2.0 + thickness).max(HUB_MIN_HALF * thickness)
}

/// Smallest bar thickness as a fraction of the extent: mechanisms of many short bars (the
/// hoop's chord halves) stay visible in a view of the whole.
pub const MIN_THICKNESS_RATIO: f64 = 0.004;

/// What a solid stands for; it selects its colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// A bar (link, rod, chord).
    Bar,
    /// A hub or a node.
    Hub,
    /// The fixed body.
    Base,
    /// The ground plate under the fixed body.
    Ground,
    /// The pin that marks the drive joint.
    Drive,
}

impl Role {
    /// Every role, in the order of [`Role::index`].
    pub const ALL: [Role; 5] = [Role::Bar, Role::Hub, Role::Base, Role::Ground, Role::Drive];

    /// The role's index (the page's palette index).
    pub fn index(self) -> usize {
        self as usize
    }

    /// The role's colour, sRGB.
    pub fn rgb(self) -> [u8; 3] {
        match self {
            Role::Bar => [0x4a, 0x7d, 0xb8],
            Role::Hub => [0xe3, 0xa1, 0x2f],
            Role::Base => [0x4b, 0x52, 0x5c],
            Role::Ground => [0xa8, 0xad, 0xb3],
            Role::Drive => [0xd6, 0x27, 0x28],
        }
    }
}

/// A convex solid carried by one body: vertices in the body's frame (m) and faces as vertex
/// indices, counter-clockwise seen from outside.
#[derive(Clone, Debug, PartialEq)]
pub struct Solid {
    /// Index of the body that carries it.
    pub body: usize,
    /// What it stands for.
    pub role: Role,
    /// Vertices, body frame (m).
    pub vertices: Vec<Point3<f64>>,
    /// Faces, counter-clockwise seen from outside.
    pub faces: Vec<Vec<usize>>,
}

/// The drawing of a mechanism (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Drawing {
    /// The solids, bodies in model order, the drive pin last.
    pub solids: Vec<Solid>,
    /// Bar thickness (m).
    pub thickness: f64,
    /// Diagonal of the box around every joint point and centre of mass at the reference
    /// configuration and every centre of mass along the motion (m).
    pub extent: f64,
    /// The "up" direction of the views: against gravity, +z without gravity (world frame).
    pub up: Unit<Vector3<f64>>,
    /// How many bodies are drawn as hubs.
    pub hubs: usize,
    /// How many bodies are drawn as bars.
    pub bars: usize,
}

/// A body's anchors in its frame, and the joint axis at each (body frame).
fn anchors(model: &Model, reference: &Placement) -> Vec<Vec<(Point3<f64>, Vector3<f64>)>> {
    let mut out = vec![Vec::new(); model.nbodies()];
    for (j, joint) in model.joints.iter().enumerate() {
        let Some(jp) = reference.joints.get(j) else {
            continue;
        };
        for b in [joint.parent.index(), joint.child.index()] {
            if let (Some(pose), Some(list)) = (reference.poses.get(b), out.get_mut(b)) {
                let p = pose.inverse_transform_point(&jp.point);
                let a = pose.inverse_transform_vector(&jp.axis);
                list.push((p, a));
            }
        }
    }
    out
}

fn spread(points: &[(Point3<f64>, Vector3<f64>)]) -> (f64, usize, usize) {
    let mut best = (0.0, 0, 0);
    for (i, a) in points.iter().enumerate() {
        for (k, b) in points.iter().enumerate().skip(i + 1) {
            let d = (a.0 - b.0).norm();
            if d > best.0 {
                best = (d, i, k);
            }
        }
    }
    best
}

/// A unit vector orthogonal to `v` (unit), as close to `hint` as possible.
fn orthogonal(v: &Vector3<f64>, hint: &Vector3<f64>) -> Vector3<f64> {
    let h = hint - v * v.dot(hint);
    if h.norm() > 1e-6 * hint.norm().max(1e-300) {
        return h.normalize();
    }
    let e = if v.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    (e - v * v.dot(&e)).normalize()
}

/// A prism of `sides` around the segment `a → b` with circumradius `r`, one vertex of the
/// section along `u` (orthogonal to the segment).
fn prism(a: Point3<f64>, b: Point3<f64>, u: Vector3<f64>, r: f64, sides: usize) -> Solid {
    let axis = (b - a).normalize();
    let w = axis.cross(&u);
    let mut vertices = Vec::with_capacity(2 * sides);
    for end in [a, b] {
        for k in 0..sides {
            let phi = std::f64::consts::TAU * (k as f64 + 0.5) / sides as f64;
            vertices.push(end + r * (phi.cos() * u + phi.sin() * w));
        }
    }
    let mut faces = Vec::with_capacity(sides + 2);
    // Sides: counter-clockwise seen from outside (u, w, axis is right-handed).
    for k in 0..sides {
        let k1 = (k + 1) % sides;
        faces.push(vec![k, k1, sides + k1, sides + k]);
    }
    faces.push((0..sides).rev().collect());
    faces.push((sides..2 * sides).collect());
    Solid {
        body: 0,
        role: Role::Bar,
        vertices,
        faces,
    }
}

/// A box centred at `c` with half sizes `h` along the frame's axes `e`.
fn cuboid(c: Point3<f64>, e: [Vector3<f64>; 3], h: [f64; 3]) -> Solid {
    let mut vertices = Vec::with_capacity(8);
    for k in 0..8 {
        let s = |bit: usize| if k & (1 << bit) != 0 { 1.0 } else { -1.0 };
        vertices.push(c + s(0) * h[0] * e[0] + s(1) * h[1] * e[1] + s(2) * h[2] * e[2]);
    }
    // Vertex k has bit 0 = +x, bit 1 = +y, bit 2 = +z.
    let faces = vec![
        vec![0, 4, 6, 2], // -x
        vec![1, 3, 7, 5], // +x
        vec![0, 1, 5, 4], // -y
        vec![2, 6, 7, 3], // +y
        vec![0, 2, 3, 1], // -z
        vec![4, 5, 7, 6], // +z
    ];
    Solid {
        body: 0,
        role: Role::Hub,
        vertices,
        faces,
    }
}

fn median(mut v: Vec<f64>) -> Option<f64> {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied()
}

impl Drawing {
    /// The drawing of `model` from its configuration `reference` (body poses and joint axes),
    /// sized for a motion of the given extent (m; at least the reference configuration's).
    pub fn new(model: &Model, reference: &Placement, extent: f64) -> Self {
        let mut anchors = anchors(model, reference);
        // A body with one joint: its centre of mass (the frame's origin) is its second anchor.
        for list in &mut anchors {
            if list.len() == 1 {
                let axis = list.first().map_or(Vector3::z(), |a| a.1);
                list.push((Point3::origin(), axis));
            }
        }
        let extent = extent.max(reference_extent(reference)).max(1e-9);
        let spreads: Vec<(f64, usize, usize)> = anchors.iter().map(|a| spread(a)).collect();
        let largest = spreads.iter().map(|s| s.0).fold(0.0, f64::max);
        let is_hub = |s: f64| s <= HUB_SPREAD_RATIO * largest;
        let bar_lengths: Vec<f64> = spreads
            .iter()
            .map(|s| s.0)
            .filter(|&s| !is_hub(s))
            .collect();
        let thickness = median(bar_lengths)
            .map_or(MAX_THICKNESS_RATIO * extent, |l| BAR_THICKNESS_RATIO * l)
            .clamp(MIN_THICKNESS_RATIO * extent, MAX_THICKNESS_RATIO * extent);
        let r_bar = thickness / 2.0 / (std::f64::consts::PI / BAR_SIDES as f64).cos();
        let up = Unit::try_new(-model.gravity, 1e-12).unwrap_or(Vector3::z_axis());
        let fixed = model.fixed.index();
        let (mut hubs, mut bars) = (0, 0);
        let mut solids = Vec::new();
        for (b, list) in anchors.iter().enumerate() {
            let (s, i, k) = spreads.get(b).copied().unwrap_or((0.0, 0, 0));
            let role = if b == fixed {
                Role::Base
            } else if is_hub(s) {
                Role::Hub
            } else {
                Role::Bar
            };
            if list.is_empty() {
                continue;
            }
            if is_hub(s) {
                hubs += 1;
                let n = list.len() as f64;
                let c = Point3::from(list.iter().map(|a| a.0.coords).sum::<Vector3<f64>>() / n);
                let h = hub_half_size(s, thickness);
                let mut cube = cuboid(c, [Vector3::x(), Vector3::y(), Vector3::z()], [h; 3]);
                cube.body = b;
                cube.role = role;
                solids.push(cube);
            } else {
                bars += 1;
                let (Some(&(pa, axis_a)), Some(&(pb, _))) = (list.get(i), list.get(k)) else {
                    continue;
                };
                let dir = (pb - pa).normalize();
                let u = orthogonal(&dir, &axis_a);
                let half = thickness / 2.0;
                let mut bar = prism(pa - half * dir, pb + half * dir, u, r_bar, BAR_SIDES);
                bar.body = b;
                bar.role = role;
                solids.push(bar);
                for (p, _) in list.iter() {
                    let foot = pa + dir * (p - pa).dot(&dir).clamp(0.0, s);
                    let off = p - foot;
                    if off.norm() > thickness {
                        let d = off.normalize();
                        let mut strut = prism(foot, p + half * d, orthogonal(&d, &dir), r_bar, 6);
                        strut.body = b;
                        strut.role = role;
                        solids.push(strut);
                    }
                }
            }
        }
        // The ground plate under the fixed body's solids.
        let fixed_pose = reference.poses.get(fixed).copied().unwrap_or_default();
        let up_b = fixed_pose.inverse_transform_vector(&up);
        let base_points: Vec<Point3<f64>> = solids
            .iter()
            .filter(|s| s.body == fixed)
            .flat_map(|s| s.vertices.iter().copied())
            .collect();
        if let Some(low) = base_points
            .iter()
            .map(|p| p.coords.dot(&up_b))
            .min_by(f64::total_cmp)
        {
            let n = base_points.len() as f64;
            let c = Point3::from(base_points.iter().map(|p| p.coords).sum::<Vector3<f64>>() / n);
            let c = c - up_b * (c.coords.dot(&up_b) - low + thickness / 4.0);
            let e1 = orthogonal(&up_b, &Vector3::x());
            let e2 = up_b.cross(&e1);
            let mut plate = cuboid(
                c,
                [e1, e2, up_b],
                [6.0 * thickness, 6.0 * thickness, thickness / 4.0],
            );
            plate.body = fixed;
            plate.role = Role::Ground;
            solids.push(plate);
        }
        // The drive pin: a red rod along the drive axis, through the joint and out of the
        // bodies on both sides (a hub around the joint is 2 × its half size across), carried by
        // the joint's second body.
        let drive = model.drive.index();
        if let (Some(joint), Some(jp)) = (model.joints.get(drive), reference.joints.get(drive)) {
            let child = joint.child.index();
            let around = [joint.parent.index(), joint.child.index()]
                .iter()
                .filter_map(|&b| spreads.get(b))
                .filter(|s| is_hub(s.0))
                .map(|s| hub_half_size(s.0, thickness))
                .fold(thickness, f64::max);
            if let Some(pose) = reference.poses.get(child) {
                let p = pose.inverse_transform_point(&jp.point);
                let a = pose.inverse_transform_vector(&jp.axis);
                let half = around + DRIVE_PIN_OUT * thickness;
                let u = orthogonal(&a, &Vector3::x());
                let r = DRIVE_PIN_RADIUS * thickness;
                let mut pin = prism(p - half * a, p + half * a, u, r, PIN_SIDES);
                pin.body = child;
                pin.role = Role::Drive;
                solids.push(pin);
            }
        }
        Self {
            solids,
            thickness,
            extent,
            up,
            hubs,
            bars,
        }
    }
}

impl Drawing {
    /// One body (index 0, its frame at the centre of mass) drawn as its equivalent uniform box
    /// (see [`crate::view::bus_icon`]) with a drive-coloured pin from the centre through `mark`
    /// and out of the box.
    pub fn equivalent_box(mass: f64, inertia: &Matrix3<f64>, mark: &Vector3<f64>) -> Self {
        let eig = inertia.symmetric_eigen();
        let m = eig.eigenvalues;
        // A uniform box of sides a: I_1 = mass (a_2² + a_3²) / 12, so a_1² = 6 (I_2 + I_3 − I_1) / mass.
        let side = |k: usize| {
            let (i, j, l) = (m[k], m[(k + 1) % 3], m[(k + 2) % 3]);
            (6.0 * (j + l - i) / mass).sqrt()
        };
        let sides = [side(0), side(1), side(2)];
        let (axes, half) = if sides.iter().all(|a| a.is_finite() && *a > 0.0) {
            (
                [0, 1, 2].map(|k| eig.eigenvectors.column(k).into_owned()),
                sides.map(|a| a / 2.0),
            )
        } else {
            ([Vector3::x(), Vector3::y(), Vector3::z()], [0.5; 3])
        };
        // Right-handed axes, so that the faces stay counter-clockwise from outside.
        let axes = if axes[0].cross(&axes[1]).dot(&axes[2]) < 0.0 {
            [axes[0], axes[1], -axes[2]]
        } else {
            axes
        };
        let extent = 2.0 * (half[0].powi(2) + half[1].powi(2) + half[2].powi(2)).sqrt();
        let thickness = MAX_THICKNESS_RATIO * extent;
        let mut body = cuboid(Point3::origin(), axes, half);
        body.role = Role::Hub;
        let mut solids = vec![body];
        if let Some(dir) = Unit::try_new(*mark, 1e-12) {
            let out = half
                .iter()
                .zip(&axes)
                .map(|(h, e)| h * e.dot(&dir).abs())
                .sum::<f64>()
                .max(mark.norm());
            let tip = Point3::from(dir.into_inner() * (out + 0.15 * extent));
            let u = orthogonal(&dir, &Vector3::x());
            let mut pin = prism(Point3::origin(), tip, u, 2.0 * thickness, PIN_SIDES);
            pin.role = Role::Drive;
            solids.push(pin);
        }
        Self {
            solids,
            thickness,
            extent,
            up: Vector3::z_axis(),
            hubs: 1,
            bars: 0,
        }
    }
}

/// The diagonal of the box around every joint point and centre of mass of a placement (m).
pub fn reference_extent(reference: &Placement) -> f64 {
    let points: Vec<Point3<f64>> = reference
        .joints
        .iter()
        .map(|j| j.point)
        .chain(reference.poses.iter().map(|p| p.translation.vector.into()))
        .collect();
    bounding_diagonal(&points)
}

/// The diagonal of the axis-aligned box around `points` (0 for fewer than two).
pub fn bounding_diagonal(points: &[Point3<f64>]) -> f64 {
    let mut lo = Vector3::repeat(f64::INFINITY);
    let mut hi = Vector3::repeat(f64::NEG_INFINITY);
    for p in points {
        lo = lo.inf(&p.coords);
        hi = hi.sup(&p.coords);
    }
    if points.is_empty() {
        0.0
    } else {
        (hi - lo).norm()
    }
}
