//! The overconstrained scissors double-hoop truss of paper 2, exactly as SPEC §2, for any N ≥ 3,
//! as data for the general engine, plus its symmetric fast path ([`fast`]).
//!
//! ```text
//!  top view (z out of page), one sector j = vertex j + side j → j+1        side j (its plane, normal z × u)
//!
//!        vertex j+1                                             IT_j ─┐                          ┌─ IT_j+1
//!        OT/OB_j+1 ●───────────● IT/IB_j+1                       ╲ISb_j(7)  ITC1 ╲__ITCm__╱ ITC2  ISa_j(6)╱
//!                 ╱   outer    ╱  side j                          ╲ (top chord 8, 9, straight at θ = φ) ╱
//!                ╱    side j  ╱ (inner)                             ╲                                 ╱
//!               ╱            ╱                                        ───────────── IH ─────────────      mid-plane z = 0
//!   OT/OB_j ●──CS_j──● IT/IB_j       ──→ e_j (radial)               ╱  (bottom chord 10, 11)        ╲
//!      (outer)  connected   (inner)                              ╱ISa_j      IBC1 ‾‾IBCm‾‾ IBC2  ISb_j╲
//!               scissors                                      IB_j ─┘                          └─ IB_j+1
//!
//!  connected scissors at vertex j (radial plane, normal z × e_j):  CSa_j from IB_j to OT_j, CSb_j from
//!  IT_j to OB_j, hinge CH_j on the mid-plane, l from the inner ends.  The outer side is the same as the
//!  inner one with OT/OB, OSa/OSb, OTC/OBC and L, n, k for l, m, h.
//! ```
//!
//! # Numbering
//! Sector `j` (0 ≤ j < N) owns bodies `18 j + slot` and joints `27 j + slot`:
//!
//! | body slot | name | body slot | name | body slot | name |
//! |---|---|---|---|---|---|
//! | 0 | `IT{j}` inner top node | 6 | `ISa{j}` inner rod IB_j → IT_j+1 | 12 | `OSa{j}` outer rod OB_j → OT_j+1 |
//! | 1 | `IB{j}` inner bottom node | 7 | `ISb{j}` inner rod IT_j → IB_j+1 | 13 | `OSb{j}` outer rod OT_j → OB_j+1 |
//! | 2 | `OT{j}` outer top node | 8, 9 | `ITC1_{j}`, `ITC2_{j}` inner top 3R chord (at j, at j+1) | 14, 15 | `OTC1_{j}`, `OTC2_{j}` |
//! | 3 | `OB{j}` outer bottom node | 10, 11 | `IBC1_{j}`, `IBC2_{j}` inner bottom 3R chord | 16, 17 | `OBC1_{j}`, `OBC2_{j}` |
//! | 4 | `CSa{j}` connected rod IB_j → OT_j | | | | |
//! | 5 | `CSb{j}` connected rod IT_j → OB_j | | | | |
//!
//! Joints (parent → child; the rate is the child's rotation relative to the parent about the
//! axis `z × e_j` (connected scissors) or `z × u` (side j)): slots 0–4 the connected scissors
//! `CSa{j}|IB{j}`, `CSa{j}|OT{j}`, `CSb{j}|IT{j}`, `CSb{j}|OB{j}` (node → rod) and the hinge
//! `CH{j}` (CSb → CSa); slots 5–15 the inner side: `ISa{j}|IB{j}`, `ISa{j}|IT{j+1}`, `ISb{j}|IT{j}`,
//! `ISb{j}|IB{j+1}` (node → rod), the hinge `IH{j}` (ISb → ISa), the top chord `ITC1_{j}|ISb{j}`
//! (ISb → ITC1), `ITCm{j}` (ITC1 → ITC2), `ITC2_{j}|ISa{j}` (ISa → ITC2), the bottom chord
//! `IBC1_{j}|ISa{j}`, `IBCm{j}`, `IBC2_{j}|ISb{j}`; slots 16–26 the outer side likewise. Vertex j+1
//! is vertex 0 for j = N − 1. A chord's end joint is coaxial with the rod–node joint at the same
//! end (same point, same axis), as SPEC requires.
//!
//! The fixed body is `OB0` (body 3, paper 2's node B), the drive is `CH0` (joint 4, paper 2's
//! joint 1), whose rate is dθ/dt. The spanning tree (breadth-first from OB0) leaves 9N + 1 cut
//! joints, one per independent loop; the sparse solver uses its own short cycle basis of the same
//! cycle space ([`crate::kinematics::sparse`]).
//!
//! Orientation conventions: a rod's body frame has its z axis along the rod and its y axis along
//! the normal of its plane; every rod–node joint has the node as parent, the scissors hinges have
//! the `Sb` rod as parent and the `Sa` rod as child, a chord's end joints have the scissors rod as
//! parent, so that every hinge turns at +dθ/dt and `Sa`/`Sb` rods at ±dθ/dt / 2.
//!
//! # Two solution paths
//! The general path is [`crate::kinematics::update`] on the model (the engine picks its sparse
//! solver for more than 64 joints). The symmetric fast path is [`fast::FastPath`]; it fills the
//! same `Data` fields. At θ = φ (the 3R chords straight, the mechanism locked) both paths accept
//! only zero speed ([`fast::check_motion`]); [`fast::general_update`] and
//! [`fast::FastPath::update`] then store the locked state (placement, all rates zero), while
//! [`crate::kinematics::update`] itself reports the singular constraint system. The world frame W has the hoop frame's axes and its origin at
//! the centre of OB0. The sub-assemblies of paper 2 ([`Part`]) number their bodies the same way:
//! one side has sector 0 and vertex 1's nodes and connected scissors (bodies 18–23, joints
//! 27–31); two sides have sectors 0, 1 and vertex 2's (bodies 36–41, joints 54–58).
//!
//! # Paper 2's selected components (Figs. 18–21)
//! With paper 2's unit of Figs. 10–11 as our sector 0 (its frame at node B): node B = `OB0`,
//! A = `OT0`, C = `OB1`, D = `OT1`, G = `IB0`, H = `IT0`, E = `IT1`, F = `IB1`; so
//! **node E = `IT1`**, **inner rod EG = `ISa0`**, **connected rod BH = `CSb0`**,
//! **outer rod BD = `OSa0`**, **outer node D = `OT1`** ([`SELECTED_COMPONENTS`]). Paper 2's
//! joints 1–4 are `CH0`, `CSb0|OB0`, `OSa0|OB0` and `OH0`.
//!
//! # Parameters (SPEC §2 names)
//! [`DoubleHoopParams`]: `sides` = N, `big_l` = L, `node_n` = n, `phi` = φ, `lambda` = λ,
//! `m_inner_node`, `m_outer_node`, `g` = `g[1..3]`.

pub mod fast;
pub(crate) mod geometry;

use crate::graph::{Body, BodyId, Joint, JointId};
use crate::model::{BuildError, DriveRange, Geometry, JointPlacement, Model, Placement};
use geometry::{
    BODIES_PER_SECTOR, BODIES_PER_VERTEX, BODY_SLOTS, BodySlot, Frames, JOINTS_PER_SECTOR,
    JOINTS_PER_VERTEX, JointSlot, Kind, Sizes, rod_inertia, sector_rotation,
};
use nalgebra::{
    Isometry3, Matrix3, Point3, Rotation3, Translation3, Unit, UnitQuaternion, Vector3,
};

crate::parameters! {
    /// Parameters of the double hoop (SPEC §2). `Default` is SPEC's: N = 12, L = 1.0, n = 0.05,
    /// φ = 120°, λ = 0.3, inner node 0.10 kg, outer node 0.15 kg, no gravity (in orbit).
    #[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
    pub struct DoubleHoopParams {
        /// Number of sides N (≥ 3); fixed when an FMU is packaged, so not an FMU parameter.
        pub sides: usize = 12,
        /// Half length of an outer scissors rod (a rod is 2L), > 0
        pub big_l: f64 = 1.0 => ("L", "m", Some(0.0), None, Geometry),
        /// Outer node offset: node centre to its rod joints, > 0
        pub node_n: f64 = 0.05 => ("n", "m", Some(0.0), None, Geometry),
        /// Full-deployment scissors angle, in (0, pi)
        pub phi: f64 = 120f64.to_radians()
            => ("phi", "rad", Some(0.0), Some(std::f64::consts::PI), Geometry),
        /// Linear density of every rod, > 0
        pub lambda: f64 = 0.3 => ("lambda", "kg/m", Some(0.0), None, Mass),
        /// Mass of an inner node (point mass)
        pub m_inner_node: f64 = 0.10 => ("m_inner_node", "kg", Some(0.0), None, Mass),
        /// Mass of an outer node (point mass)
        pub m_outer_node: f64 = 0.15 => ("m_outer_node", "kg", Some(0.0), None, Mass),
        /// Gravity
        pub g: Vector3<f64> = Vector3::zeros() => ("g", "m/s2", None, None, Gravity),
    }
}

/// The double hoop with `n` sides as an FMU serves it (the registry entry of
/// [`crate::mechanisms::catalogue::MechanismKind::DoubleHoop`]).
pub fn catalogue(n: u32) -> crate::mechanisms::catalogue::Mechanism {
    use crate::mechanisms::catalogue::{
        Built, DeployedStop, Measure, Mechanism, MechanismDecl, StopDecl,
    };
    use crate::mechanisms::params::Parameters;
    let sides = n as usize;
    // The body names are the builder's (18 per sector); an invalid N has none and fails at
    // build time with the builder's message.
    let body_names = build(&DoubleHoopParams {
        sides,
        ..DoubleHoopParams::default()
    })
    .map(|m| m.bodies.iter().map(|b| b.name.clone()).collect())
    .unwrap_or_default();
    let decl = MechanismDecl {
        model_identifier: "DoubleHoopTruss".into(),
        description: "Overconstrained scissors double-hoop truss deployable antenna mechanism, \
                      motion-driven inverse dynamics by screw theory"
            .into(),
        params: DoubleHoopParams::specs(),
        body_names,
        fixed_body: 3,
        drive_symbol: "theta".into(),
        // Declared limits of angle_in: (0, pi) holds for every phi; the engine checks the
        // actual (0, phi].
        drive_limits: (0.0, std::f64::consts::PI),
        drive_range_doc: "(0, phi] rad, at phi only at rest".into(),
        experiment: (0.0, DEFAULT_STOP_TIME, 1.0),
        sketch: SKETCH.into(),
        measures: vec![
            Measure {
                name: "aperture.diameter",
                description: "Aperture diameter: diameter 2 R_out of the circle through the outer \
                              node centres",
                eval: |p| aperture(p).0,
            },
            Measure {
                name: "aperture.height",
                description: "Height of the hoop: outer top node above outer bottom node, 2 L \
                              cos(theta/2)",
                eval: |p| aperture(p).1,
            },
        ],
        stops: StopDecl {
            folded_default: 1f64.to_radians(),
            folded_description: "Folded end stop of theta (rebounds with restitution), in (0, \
                                 phi) (driveMode = 1)"
                .into(),
            deployed: DeployedStop::Parameter { name: "phi".into() },
        },
    };
    Mechanism::new(decl, default_scenario, move |values| {
        let p = DoubleHoopParams {
            sides,
            ..DoubleHoopParams::default()
        }
        .with_values(values)
        .map_err(|e| BuildError::Parameter {
            name: "parameter values",
            value: values.len() as f64,
            reason: e.to_string(),
        })?;
        let model = build(&p)?;
        let fast = fast::FastPath::new(&p, Part::Hoop)?;
        Ok(Built {
            model,
            evaluator: Box::new(fast),
        })
    })
}

/// The sketch in the FMU's documentation.
const SKETCH: &str = r"  top view, sector j (vertex j + side j -> j+1); z out of the page
        vertex j+1
        OT/OB_j+1 o-----------o IT/IB_j+1        outer hoop (rods 2L)   inner hoop (rods 2l = 2 rho L)
                 /   outer    /  side j          each side: a scissors (rods Sa, Sb, hinge on the
                /    side j  /  (inner)          mid-plane) and two 3R chords (top, bottom)
   OT/OB_j o--CS_j--o IT/IB_j                    connected scissors CS_j (radial plane) at every vertex
  nodes (IT, IB, OT, OB) translate; OB0 is fixed; the drive is the hinge CH0 of the connected
  scissors at vertex 0, angle theta between the two rods of a scissors (0 folded, phi deployed).";

/// Which assembly to build: the closed hoop or one of paper 2's open sub-assemblies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Part {
    /// The closed hoop: 18N bodies, 27N joints.
    #[default]
    Hoop,
    /// One side of each hoop with the connected scissors at both ends (paper 2, Figs. 10–11):
    /// 24 bodies, 32 joints.
    OneSector,
    /// Two sides (paper 2, Fig. 12): 42 bodies, 59 joints.
    TwoSectors,
}

impl Part {
    /// Full sectors and whether a final vertex (nodes + connected scissors) closes the strip.
    fn layout(self, sides: usize) -> (usize, bool) {
        match self {
            Part::Hoop => (sides, false),
            Part::OneSector => (1, true),
            Part::TwoSectors => (2, true),
        }
    }

    /// The CLI spelling: "hoop", "one-sector", "two-sectors".
    pub fn name(self) -> &'static str {
        match self {
            Part::Hoop => "hoop",
            Part::OneSector => "one-sector",
            Part::TwoSectors => "two-sectors",
        }
    }
}

/// Paper 2's selected components of Figs. 18–21 and our body names (see the module docs).
pub const SELECTED_COMPONENTS: [(&str, &str); 5] = [
    ("node E", "IT1"),
    ("inner rod EG", "ISa0"),
    ("connected rod BH", "CSb0"),
    ("outer rod BD", "OSa0"),
    ("outer node D", "OT1"),
];

/// θ0 of the default scenario (rad): 10°.
pub const SCENARIO_THETA0: f64 = 10.0 * std::f64::consts::PI / 180.0;
/// θ1 of the default scenario (rad): 118°.
pub const SCENARIO_THETA1: f64 = 118.0 * std::f64::consts::PI / 180.0;
/// End time (s) of the default scenario, its duration T.
pub const DEFAULT_STOP_TIME: f64 = 120.0;

/// The default scenario of SPEC §2: rest-to-rest cycloidal deployment from 10° to 118° in
/// 120 s, `θ(t) = θ0 + (θ1 − θ0)(t/T − sin(2πt/T)/(2π))`. Returns `(θ, θ̇, θ̈)` (rad, rad/s,
/// rad/s²); before 0 and after T the mechanism rests at θ0 and θ1.
pub fn default_scenario(t: f64) -> (f64, f64, f64) {
    let big_t = DEFAULT_STOP_TIME;
    let span = SCENARIO_THETA1 - SCENARIO_THETA0;
    if t <= 0.0 {
        return (SCENARIO_THETA0, 0.0, 0.0);
    }
    if t >= big_t {
        return (SCENARIO_THETA1, 0.0, 0.0);
    }
    let w = 2.0 * std::f64::consts::PI / big_t;
    (
        SCENARIO_THETA0 + span * (t / big_t - (w * t).sin() / (2.0 * std::f64::consts::PI)),
        span / big_t * (1.0 - (w * t).cos()),
        span / big_t * w * (w * t).sin(),
    )
}

/// Checks the design and resolves the sizes of SPEC §2.
pub(crate) fn validate(p: &DoubleHoopParams) -> Result<Sizes, BuildError> {
    let bad = |name: &'static str, value: f64, reason: &str| BuildError::Parameter {
        name,
        value,
        reason: reason.into(),
    };
    if p.sides < 3 {
        return Err(bad("N", p.sides as f64, "the hoop needs N >= 3 sides"));
    }
    if p.sides > 100_000 {
        return Err(bad("N", p.sides as f64, "N must be at most 100000"));
    }
    if !(p.phi.is_finite() && p.phi > 0.0 && p.phi < std::f64::consts::PI) {
        return Err(bad("phi", p.phi, "must be in (0, pi) rad"));
    }
    for (name, v) in [("L", p.big_l), ("n", p.node_n), ("lambda", p.lambda)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(bad(name, v, "must be finite and > 0"));
        }
    }
    for (name, v) in [
        ("m_inner_node", p.m_inner_node),
        ("m_outer_node", p.m_outer_node),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(bad(name, v, "must be finite and >= 0"));
        }
    }
    for (name, v) in [("g[1]", p.g.x), ("g[2]", p.g.y), ("g[3]", p.g.z)] {
        if !v.is_finite() {
            return Err(bad(name, v, "must be finite"));
        }
    }
    Ok(Sizes::new(p.sides, p.big_l, p.node_n, p.phi))
}

/// The arena index of body `slot` of sector `sector` (sector counted modulo N for the hoop).
pub fn body_index(sides: usize, part: Part, sector: usize, slot: usize) -> usize {
    let s = if part == Part::Hoop {
        sector % sides
    } else {
        sector
    };
    BODIES_PER_SECTOR * s + slot
}

/// The arena index of joint `slot` of sector `sector`.
pub fn joint_index(sector: usize, slot: usize) -> usize {
    JOINTS_PER_SECTOR * sector + slot
}

/// Builds the closed hoop of SPEC §2.
pub fn build(p: &DoubleHoopParams) -> Result<Model, BuildError> {
    build_part(p, Part::Hoop)
}

/// Builds the closed hoop or one of paper 2's sub-assemblies. Rejects N < 3, φ outside (0, π),
/// non-positive L, n or λ, negative node masses and non-finite gravity.
pub fn build_part(p: &DoubleHoopParams, part: Part) -> Result<Model, BuildError> {
    let sz = validate(p)?;
    let (bslots, jslots) = sz.sector();
    let (full, extra) = part.layout(p.sides);
    let mut bodies = Vec::new();
    let mut joints = Vec::new();
    let sectors = full + usize::from(extra);
    for s in 0..sectors {
        let nb = if s < full {
            BODIES_PER_SECTOR
        } else {
            BODIES_PER_VERTEX
        };
        for (slot, b) in bslots.iter().enumerate().take(nb) {
            let (mass, inertia_b) = match b.kind {
                Kind::Node { outer } => (
                    if outer {
                        p.m_outer_node
                    } else {
                        p.m_inner_node
                    },
                    Matrix3::zeros(),
                ),
                Kind::Rod { len, .. } => {
                    let mass = p.lambda * len;
                    (mass, rod_inertia(mass, len))
                }
            };
            bodies.push(Body {
                name: format!("{}{s}", BODY_SLOTS[slot]),
                mass,
                inertia_b,
            });
        }
        let nj = if s < full {
            JOINTS_PER_SECTOR
        } else {
            JOINTS_PER_VERTEX
        };
        for js in jslots.iter().take(nj) {
            let body = |(slot, off): (usize, usize)| {
                BodyId(body_index(p.sides, part, s + off, slot) as u32)
            };
            joints.push(Joint {
                name: joint_name(js, s, p.sides, part),
                parent: body(js.parent),
                child: body(js.child),
                kind: crate::graph::JointKind::Revolute,
            });
        }
    }
    let geometry = HoopGeometry::new(sz, part);
    Model::new(
        model_name(p.sides, part),
        bodies,
        joints,
        BodyId(3),
        JointId(4),
        p.g,
        DriveRange {
            min: 0.0,
            max: p.phi,
            min_included: false,
            max_included: true,
            symbol: "θ",
        },
        length_scale(&sz),
        Box::new(geometry),
    )
}

/// The model's name: "DoubleHoop(N=12)" or "DoubleHoop(N=12, one-sector)".
fn model_name(sides: usize, part: Part) -> String {
    match part {
        Part::Hoop => format!("DoubleHoop(N={sides})"),
        _ => format!("DoubleHoop(N={sides}, {})", part.name()),
    }
}

/// The hoop's outer diameter at full deployment (m): every position in W is within it.
fn length_scale(sz: &Sizes) -> f64 {
    2.0 * (sz.big_l * sz.big_s + sz.n) / sz.alpha.sin()
}

/// `ISa3|IB3` style names: a slot name's `+` stands for the next vertex.
fn joint_name(js: &JointSlot, s: usize, sides: usize, part: Part) -> String {
    let next = if part == Part::Hoop {
        (s + 1) % sides
    } else {
        s + 1
    };
    match js.name.split_once('|') {
        Some((rod, node)) => {
            let rod = if rod.ends_with('1') || rod.ends_with('2') {
                format!("{rod}_{s}")
            } else {
                format!("{rod}{s}")
            };
            match node.strip_suffix('+') {
                Some(n) => format!("{rod}|{n}{next}"),
                None => format!("{rod}|{node}{s}"),
            }
        }
        None => format!("{}{s}", js.name),
    }
}

/// The closed-form placement of SPEC §2 for every sector of a part.
#[derive(Debug, Clone)]
pub(crate) struct HoopGeometry {
    pub sz: Sizes,
    pub bodies: [BodySlot; BODIES_PER_SECTOR],
    pub joints: [JointSlot; JOINTS_PER_SECTOR],
    /// Sector rotations `Rz(2πj/N)` for every sector of the part.
    pub rotations: Vec<Rotation3<f64>>,
    pub quats: Vec<UnitQuaternion<f64>>,
    pub full: usize,
    pub extra: bool,
}

impl HoopGeometry {
    pub fn new(sz: Sizes, part: Part) -> Self {
        let (bodies, joints) = sz.sector();
        let (full, extra) = part.layout(sz.sides);
        let rotations: Vec<_> = (0..full + usize::from(extra))
            .map(|j| sector_rotation(sz.sides, j))
            .collect();
        let quats = rotations
            .iter()
            .map(UnitQuaternion::from_rotation_matrix)
            .collect();
        Self {
            sz,
            bodies,
            joints,
            rotations,
            quats,
            full,
            extra,
        }
    }
}

impl Geometry for HoopGeometry {
    fn place(&self, theta: f64, out: &mut Placement) {
        let f = self.sz.basis(theta)[0];
        let frames = Frames::new(self.sz.alpha);
        let origin = self.bodies[3].com.eval(&f);
        let mut b = 0;
        let mut jn = 0;
        for (s, (rot, quat)) in self.rotations.iter().zip(&self.quats).enumerate() {
            let full = s < self.full;
            let nb = if full {
                BODIES_PER_SECTOR
            } else {
                BODIES_PER_VERTEX
            };
            for slot in &self.bodies[..nb] {
                let c = rot * slot.com.eval(&f) - origin;
                let q = match slot.kind {
                    Kind::Node { .. } => *quat,
                    Kind::Rod { plane, tilt, .. } => {
                        let gamma = self.sz.tilt(&tilt, theta)[0];
                        quat * frames.rod_rotation(plane, gamma)
                    }
                };
                out.poses[b] = Isometry3::from_parts(Translation3::from(c), q);
                b += 1;
            }
            let nj = if full {
                JOINTS_PER_SECTOR
            } else {
                JOINTS_PER_VERTEX
            };
            for js in &self.joints[..nj] {
                let axis = rot * frames.plane(js.plane).1;
                out.joints[jn] = JointPlacement {
                    axis: Unit::new_normalize(axis),
                    point: Point3::from(rot * js.point.eval(&f) - origin),
                };
                jn += 1;
            }
        }
    }
}

/// The deployment measures of SPEC §2 from a placement of the full hoop (metres; N is its
/// number of bodies over the 18 of a sector): the aperture diameter `2 R_out` of the circle
/// through the outer node centres (from the chord `OB0 → OB1`, of length `2 R_out sin(π/N)`),
/// and the height `2 L cos(θ/2)` between the outer top and bottom nodes (`OT0` above `OB0`).
pub fn aperture(placement: &Placement) -> (f64, f64) {
    let at = |k: usize| placement.poses[k].translation.vector;
    let (ob0, ot0, ob1) = (at(3), at(2), at(BODIES_PER_SECTOR + 3));
    let sides = placement.poses.len() / BODIES_PER_SECTOR;
    let alpha = std::f64::consts::PI / sides as f64;
    let diameter = (ob1 - ob0).norm() / alpha.sin();
    (diameter, ot0.z - ob0.z)
}

/// Body names in arena order.
pub fn body_names(model: &Model) -> Vec<&str> {
    model.bodies.iter().map(|b| b.name.as_str()).collect()
}
