//! The triple scissor-like-element (SLE) deployable unit of paper 1, exactly as SPEC §1.
//!
//! ```text
//!            top hubs (height H)                       plan view (z up, out of page)
//!     hub1 ─C──┐        ┌──L─ hub2 ─N──┐                        V3 (hubs 4 top, 5 bottom)
//!              7 ╲    ╱ 6              9 ╲ ...                  ╱  ╲
//!                  B                      P                 W ╱      ╲ P
//!              6 ╱    ╲ 7              8 ╱                    ╱        ╲
//!     hub0 ─A──┘        └──K─ hub3 ─Q──┘              V1 ──────B────── V2
//!          V1   side V1→V2     V2                 (hubs 0 bottom, 1 top) (hubs 3 bottom, 2 top)
//! ```
//! Bodies: hubs 0–5 (translate only; hub 0 is fixed) and links 6–11 (rotate in the vertical
//! plane of their side). Joints (15, named as in the paper):
//!
//! | side | bottom→top link | top→bottom link | hinge |
//! |---|---|---|---|
//! | V1→V2 | 6: A on hub 0, L on hub 2 | 7: C on hub 1, K on hub 3 | B (parent 7, child 6) |
//! | V2→V3 | 8: Q on hub 3, R on hub 4 | 9: N on hub 2, S on hub 5 | P (parent 9, child 8) |
//! | V1→V3 | 11: E on hub 0, U on hub 4 | 10: H on hub 1, T on hub 5 | W (parent 10, child 11) |
//!
//! Hub joints have the hub as parent and the link as child. Every joint on a side has the axis
//! `n = z × u` (`u` the side's unit vector), so a bottom→top link turns at `+β̇ n`, a top→bottom
//! link at `−β̇ n`, and each hinge's rate is `+2β̇`. The drive is A, with rate `β̇`.
//! The spanning tree (breadth-first from hub 0) leaves four cut joints, one per independent loop.

use crate::graph::{Body, BodyId, Joint, JointId};
use crate::kinematics::ConstantRates;
use crate::model::{BuildError, DriveRange, Geometry, JointPlacement, Model, Placement};
use nalgebra::{
    Isometry3, Matrix3, Point3, Rotation3, Translation3, Unit, UnitQuaternion, Vector3,
};

crate::parameters! {
    /// Parameters of the triple-SLE unit (SPEC §1). `Default` is SPEC's: paper 1's Table 1 plus
    /// `l1 = 0.1` m.
    #[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
    pub struct TripleSleParams {
        /// Half link length (a link is 2l between its end joints), > 0
        pub l: f64 = 2.0 => ("l", "m", Some(0.0), None, Geometry),
        /// Hub offset: hub centre to its joints along the side
        pub l1: f64 = 0.1 => ("l1", "m", Some(0.0), None, Geometry),
        /// Link section width along the joint axis, > 0
        pub b: f64 = 0.02 => ("b", "m", Some(0.0), None, Section),
        /// Link section height in the plane of the SLE, > 0
        pub h: f64 = 0.05 => ("h", "m", Some(0.0), None, Section),
        /// Mass of one link (uniform bar), > 0
        pub m_link: f64 = 0.5 => ("m_link", "kg", Some(0.0), None, Mass),
        /// Mass of one hub (point mass)
        pub m_hub: f64 = 0.025 => ("m_hub", "kg", Some(0.0), None, Mass),
        /// Gravity
        pub g: Vector3<f64> = Vector3::new(0.0, 0.0, -9.8) => ("g", "m/s2", None, None, Gravity),
    }
}

/// The default scenario of SPEC §1: `β(t) = 0.1 + 1 − cos t`, `ω_A = sin t`, `t ∈ [0, 2]` s.
/// Returns `(β, β̇, β̈)`.
pub fn default_scenario(t: f64) -> (f64, f64, f64) {
    (1.1 - t.cos(), t.sin(), t.cos())
}

/// End time (s) of the default scenario.
pub const DEFAULT_STOP_TIME: f64 = 2.0;

/// Default of `beta_max` (rad), the deployment stop in torque-driven mode: below the flat
/// singular position π/2 and above the default scenario's largest angle 1.1 − cos 2 = 1.516 rad,
/// so that the motion-driven default scenario replayed in torque mode does not reach the stop.
pub const DEFAULT_BETA_MAX: f64 = 1.55;

/// The triple-SLE as an FMU serves it (the registry entry of
/// [`crate::mechanisms::catalogue::MechanismKind::TripleSle`]).
pub fn catalogue() -> crate::mechanisms::catalogue::Mechanism {
    use crate::mechanisms::catalogue::{
        Built, DeployedStop, Measure, Mechanism, MechanismDecl, StopDecl,
    };
    use crate::mechanisms::params::Parameters;
    let decl = MechanismDecl {
        model_identifier: "TripleSLE".into(),
        description: "Triple scissor-like-element deployable unit (Sun et al. 2014), \
                      motion-driven inverse dynamics by screw theory"
            .into(),
        params: TripleSleParams::specs(),
        body_names: BODY_NAMES.iter().map(|s| s.to_string()).collect(),
        fixed_body: 0,
        drive_symbol: "beta".into(),
        drive_limits: (0.0, std::f64::consts::FRAC_PI_2),
        drive_range_doc: "(0, pi/2) rad".into(),
        experiment: (0.0, DEFAULT_STOP_TIME, 0.01),
        sketch: SKETCH.into(),
        measures: vec![
            Measure {
                name: "triangle.side",
                description: "Side of the equilateral triangle of hub centres, 2 l1 + 2 l \
                              sin(beta)",
                eval: |p| triangle(p).0,
            },
            Measure {
                name: "triangle.height",
                description: "Height between the bottom and the top hubs, 2 l cos(beta)",
                eval: |p| triangle(p).1,
            },
        ],
        stops: StopDecl {
            folded_default: 0.05,
            folded_description: "Folded end stop of beta (rebounds with restitution), in (0, \
                                 beta_max) (driveMode = 1)"
                .into(),
            deployed: DeployedStop::Setting {
                name: "beta_max".into(),
                default: DEFAULT_BETA_MAX,
                max: std::f64::consts::FRAC_PI_2,
                range: "(0, pi/2)".into(),
                description: "Deployment end stop of beta (latch or rebound per stopMode), < \
                              pi/2 (driveMode = 1)"
                    .into(),
            },
        },
    };
    Mechanism::new(decl, default_scenario, |values| {
        let p = TripleSleParams::default()
            .with_values(values)
            .map_err(|e| BuildError::Parameter {
                name: "parameter values",
                value: values.len() as f64,
                reason: e.to_string(),
            })?;
        Ok(Built {
            model: build(&p)?,
            evaluator: Box::new(evaluator()),
        })
    })
}

/// The triple-SLE's joint-rate ratios (arena order, per unit `β̇`): every link turns at `±β̇`
/// about its side's fixed axis `n`, so a hub joint's rate is `±β̇` and a hinge's `2β̇`, constant
/// multiples of the drive rate (paper 1, Eqs. 3–10): the child link's rate minus the parent's,
/// link rates `+1` (bottom→top links), `−1` (top→bottom), `0` (hubs). The built-in's evaluator
/// is [`ConstantRates`] with them: no loop equations solved, only the tree sums of the Jacobians
/// and velocity-product terms, the same rates, Jacobians and accelerations as the general screw
/// solve to rounding (`tests/it/sle3_kinematics.rs`); the drive range `(0, π/2)` holds no
/// singular configuration (SPEC §1: rank 14 on it).
pub fn rate_ratios() -> [f64; 15] {
    let link_rate = |body: u32| {
        let b = body as usize;
        SIDES.iter().fold(0.0, |r, &(_, _, up, down)| {
            if b == up {
                1.0
            } else if b == down {
                -1.0
            } else {
                r
            }
        })
    };
    JOINTS.map(|(parent, child, _, _)| link_rate(child) - link_rate(parent))
}

/// The built-in's evaluator: [`ConstantRates`] with [`rate_ratios`].
pub fn evaluator() -> ConstantRates {
    ConstantRates::new(rate_ratios().to_vec())
}

/// The sketch in the FMU's documentation.
const SKETCH: &str = r"           top hubs (height H = 2 l cos(beta))           plan view (z up)
    hub1 -C--+        +--L- hub2 -N--+                        V3 (hubs 4 top, 5 bottom)
             7 \    / 6              9 \  ...                 /  \
                 B                      P                W  /      \  P
             6 /    \ 7              8 /                    /        \
    hub0 -A--+        +--K- hub3 -Q--+             V1 ---------B-------- V2
        V1    side V1->V2     V2               (hubs 0 bottom, 1 top) (hubs 3 bottom, 2 top)
  hubs 0-5 translate (hub 0 fixed), links 6-11 rotate in the vertical plane of their side;
  drive: joint A (hub 0 - link 6), angle beta between a link and the z axis.";

/// The deployment measures of SPEC §1 from a placement of the unit: the side `s` of the
/// equilateral triangle of hub centres (`s = 2 l1 + 2 l sin β`, measured between the bottom hubs
/// 0 and 3 at V1 and V2) and the height `H` between the bottom and the top hubs
/// (`H = 2 l cos β`, hub 1 above hub 0), both in metres.
pub fn triangle(placement: &Placement) -> (f64, f64) {
    let at = |k: usize| placement.poses[k].translation.vector;
    let side = (at(3) - at(0)).xy().norm();
    let height = at(1).z - at(0).z;
    (side, height)
}

/// Joint names in arena order.
pub const JOINT_NAMES: [&str; 15] = [
    "A", "B", "C", "E", "H", "K", "L", "N", "P", "Q", "R", "S", "T", "U", "W",
];

/// Body names in arena order: hubs 0–5, links 6–11.
pub const BODY_NAMES: [&str; 12] = [
    "hub0", "hub1", "hub2", "hub3", "hub4", "hub5", "link6", "link7", "link8", "link9", "link10",
    "link11",
];

/// The three sides: (from vertex, to vertex, bottom→top link, top→bottom link).
const SIDES: [(usize, usize, usize, usize); 3] = [(0, 1, 6, 7), (1, 2, 8, 9), (0, 2, 11, 10)];

/// For each joint (arena order): (parent body, child body, side, position on the side).
/// Position: 0 = at vertex a, bottom; 1 = at a, top; 2 = at b, bottom; 3 = at b, top; 4 = hinge.
const JOINTS: [(u32, u32, usize, u8); 15] = [
    (0, 6, 0, 0),   // A: hub 0 – link 6, at V1 bottom
    (7, 6, 0, 4),   // B: hinge of side V1→V2
    (1, 7, 0, 1),   // C: hub 1 – link 7, at V1 top
    (0, 11, 2, 0),  // E: hub 0 – link 11, at V1 bottom
    (1, 10, 2, 1),  // H: hub 1 – link 10, at V1 top
    (3, 7, 0, 2),   // K: hub 3 – link 7, at V2 bottom
    (2, 6, 0, 3),   // L: hub 2 – link 6, at V2 top
    (2, 9, 1, 1),   // N: hub 2 – link 9, at V2 top
    (9, 8, 1, 4),   // P: hinge of side V2→V3
    (3, 8, 1, 0),   // Q: hub 3 – link 8, at V2 bottom
    (4, 8, 1, 3),   // R: hub 4 – link 8, at V3 top
    (5, 9, 1, 2),   // S: hub 5 – link 9, at V3 bottom
    (5, 10, 2, 2),  // T: hub 5 – link 10, at V3 bottom
    (4, 11, 2, 3),  // U: hub 4 – link 11, at V3 top
    (10, 11, 2, 4), // W: hinge of side V1→V3
];

/// Vertex and height of each hub: (vertex, is top).
const HUBS: [(usize, bool); 6] = [
    (0, false),
    (0, true),
    (1, true),
    (1, false),
    (2, true),
    (2, false),
];

/// Builds the model. Rejects non-finite or non-positive sizes and masses.
pub fn build(p: &TripleSleParams) -> Result<Model, BuildError> {
    let positive = |name: &'static str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(BuildError::Parameter {
                name,
                value: v,
                reason: "must be finite and > 0".into(),
            })
        }
    };
    positive("l", p.l)?;
    positive("b", p.b)?;
    positive("h", p.h)?;
    positive("m_link", p.m_link)?;
    for (name, v) in [("l1", p.l1), ("m_hub", p.m_hub)] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(BuildError::Parameter {
                name,
                value: v,
                reason: "must be finite and >= 0".into(),
            });
        }
    }
    for (name, v) in [("g[1]", p.g.x), ("g[2]", p.g.y), ("g[3]", p.g.z)] {
        if !v.is_finite() {
            return Err(BuildError::Parameter {
                name,
                value: v,
                reason: "must be finite".into(),
            });
        }
    }
    let len = 2.0 * p.l;
    let (m, b, h) = (p.m_link, p.b, p.h);
    // Body frame of a link: x = n × d, y = n (joint axis), z = d (bar axis).
    let link_inertia = Matrix3::from_diagonal(&Vector3::new(
        m * (len * len + b * b) / 12.0,
        m * (len * len + h * h) / 12.0,
        m * (b * b + h * h) / 12.0,
    ));
    let bodies = BODY_NAMES
        .iter()
        .enumerate()
        .map(|(k, name)| Body {
            name: (*name).to_string(),
            mass: if k < 6 { p.m_hub } else { p.m_link },
            inertia_b: if k < 6 {
                Matrix3::zeros()
            } else {
                link_inertia
            },
        })
        .collect();
    let joints = JOINTS
        .iter()
        .zip(JOINT_NAMES)
        .map(|(&(pa, ch, _, _), name)| Joint {
            name: name.to_string(),
            parent: BodyId(pa),
            child: BodyId(ch),
            kind: crate::graph::JointKind::Revolute,
        })
        .collect();
    Model::new(
        "TripleSLE",
        bodies,
        joints,
        BodyId(0),
        JointId(0),
        p.g,
        DriveRange {
            min: 0.0,
            max: std::f64::consts::FRAC_PI_2,
            min_included: false,
            max_included: false,
            symbol: "β",
        },
        2.0 * (p.l + p.l1),
        Box::new(SleGeometry { p: *p }),
    )
}

/// The closed-form positions of SPEC §1.
#[derive(Debug, Clone, Copy)]
struct SleGeometry {
    p: TripleSleParams,
}

impl SleGeometry {
    /// Hub-centre triangle vertices V1, V2, V3 (z = 0) and the height H.
    fn frame(&self, beta: f64) -> ([Vector3<f64>; 3], f64) {
        let s = 2.0 * self.p.l1 + 2.0 * self.p.l * beta.sin();
        let hgt = 2.0 * self.p.l * beta.cos();
        let (s60, c60) = (std::f64::consts::FRAC_PI_3.sin(), 0.5);
        (
            [
                Vector3::zeros(),
                Vector3::new(0.0, s, 0.0),
                Vector3::new(s * s60, s * c60, 0.0),
            ],
            hgt,
        )
    }
}

impl Geometry for SleGeometry {
    fn place(&self, beta: f64, out: &mut Placement) {
        let (v, hgt) = self.frame(beta);
        let z = Vector3::z();
        for (k, &(vertex, top)) in HUBS.iter().enumerate() {
            let c = v[vertex] + if top { z * hgt } else { Vector3::zeros() };
            out.poses[k] = Isometry3::from_parts(Translation3::from(c), UnitQuaternion::identity());
        }
        // Unit vector along each side and the joint axis of the side, computed once.
        let mut side_axes = [(Vector3::zeros(), Vector3::z_axis()); 3];
        for (&(a, bv, up, down), axes) in SIDES.iter().zip(side_axes.iter_mut()) {
            let u = (v[bv] - v[a]).normalize();
            let n = Unit::new_normalize(z.cross(&u));
            *axes = (u, n);
            let centre = (v[a] + v[bv]) * 0.5 + z * (hgt * 0.5);
            let base_up = Rotation3::from_basis_unchecked(&[u, n.into_inner(), z]);
            let base_down = Rotation3::from_basis_unchecked(&[-u, n.into_inner(), -z]);
            let r_up = Rotation3::from_axis_angle(&n, beta) * base_up;
            let r_down = Rotation3::from_axis_angle(&n, -beta) * base_down;
            out.poses[up] = Isometry3::from_parts(
                Translation3::from(centre),
                UnitQuaternion::from_rotation_matrix(&r_up),
            );
            out.poses[down] = Isometry3::from_parts(
                Translation3::from(centre),
                UnitQuaternion::from_rotation_matrix(&r_down),
            );
        }
        for (k, &(_, _, side, at)) in JOINTS.iter().enumerate() {
            let (a, bv, _, _) = SIDES[side];
            let (u, n) = side_axes[side];
            let l1 = self.p.l1;
            let point = match at {
                0 => v[a] + u * l1,
                1 => v[a] + u * l1 + z * hgt,
                2 => v[bv] - u * l1,
                3 => v[bv] - u * l1 + z * hgt,
                _ => (v[a] + v[bv]) * 0.5 + z * (hgt * 0.5),
            };
            out.joints[k] = JointPlacement {
                axis: n,
                point: Point3::from(point),
            };
        }
    }
}
