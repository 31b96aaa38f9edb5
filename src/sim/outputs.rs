//! The layout of a mechanism's outputs: the drive quantities ([`slot`]), then for every body
//! [`BODY_QUANTITIES`], then the SPEC §4 coupling block [`COUPLING_QUANTITIES`], then the
//! mechanism's deployment measures. Every count is computed from these tables.

/// One body quantity of the output layout: name suffix, number of components, unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BodyQuantity {
    /// Name in `body.<body>.<name>[i]`.
    pub name: &'static str,
    /// Components.
    pub len: usize,
    /// SI unit ("" for dimensionless).
    pub unit: &'static str,
    /// Derivative order in the drive motion: 0 position level, 1 velocity, 2 acceleration.
    pub order: u8,
    /// Description (the component is appended).
    pub description: &'static str,
}

/// The per-body output quantities, in layout order.
pub const BODY_QUANTITIES: [BodyQuantity; 6] = [
    BodyQuantity {
        name: "position",
        len: 3,
        unit: "m",
        order: 0,
        description: "centre of mass position in the world frame",
    },
    BodyQuantity {
        name: "orientation",
        len: 4,
        unit: "",
        order: 0,
        description: "unit quaternion (w, x, y, z) of the body frame in the world frame, w >= 0",
    },
    BodyQuantity {
        name: "velocity",
        len: 3,
        unit: "m/s",
        order: 1,
        description: "centre of mass velocity in the world frame",
    },
    BodyQuantity {
        name: "omega",
        len: 3,
        unit: "rad/s",
        order: 1,
        description: "angular velocity in the world frame",
    },
    BodyQuantity {
        name: "acceleration",
        len: 3,
        unit: "m/s2",
        order: 2,
        description: "centre of mass acceleration in the world frame",
    },
    BodyQuantity {
        name: "alpha",
        len: 3,
        unit: "rad/s2",
        order: 2,
        description: "angular acceleration in the world frame",
    },
];

/// The number of values of a block of quantities (the sum of their lengths).
pub const fn block_len(block: &[BodyQuantity]) -> usize {
    let mut n = 0;
    let mut k = 0;
    while k < block.len() {
        n += block[k].len;
        k += 1;
    }
    n
}

/// Values per body in the output layout.
pub const PER_BODY: usize = block_len(&BODY_QUANTITIES);

/// The coupling outputs of SPEC §4, in layout order after the bodies: in the base frame B,
/// about its origin, SI units (see [`crate::dynamics::base`]). The mechanism's deployment
/// measures ([`crate::mechanisms::catalogue::Mechanism::measures`]) follow them.
pub const COUPLING_QUANTITIES: [BodyQuantity; 17] = [
    BodyQuantity {
        name: "base.force",
        len: 3,
        unit: "N",
        order: 2,
        description: "force the mechanism exerts on the base, base frame B",
    },
    BodyQuantity {
        name: "base.torque",
        len: 3,
        unit: "N.m",
        order: 2,
        description: "torque about B's origin the mechanism exerts on the base, base frame B",
    },
    BodyQuantity {
        name: "base.biasForce",
        len: 3,
        unit: "N",
        order: 2,
        description: "the part of base.force not proportional to the base's accelerations: \
                      base.force at base.alpha = 0, base.accel = 0 (for a bus that integrates \
                      the mechanism's rigid inertia with its own), base frame B",
    },
    BodyQuantity {
        name: "base.biasTorque",
        len: 3,
        unit: "N.m",
        order: 2,
        description: "the part of base.torque not proportional to the base's accelerations: \
                      base.torque at base.alpha = 0, base.accel = 0, base frame B",
    },
    BodyQuantity {
        name: "mass",
        len: 1,
        unit: "kg",
        order: 0,
        description: "mass of the mechanism (every body but the base)",
    },
    BodyQuantity {
        name: "com",
        len: 3,
        unit: "m",
        order: 0,
        description: "centre of mass of the mechanism, base frame B",
    },
    BodyQuantity {
        name: "comRate",
        len: 3,
        unit: "m/s",
        order: 1,
        description: "rate of the centre of mass relative to B, base frame B",
    },
    BodyQuantity {
        name: "inertia",
        len: 6,
        unit: "kg.m2",
        order: 0,
        description: "inertia tensor of the mechanism about B's origin, base frame B, elements \
                      (I_xx, I_yy, I_zz, I_xy, I_yz, I_zx) (products of inertia carry the minus \
                      sign)",
    },
    BodyQuantity {
        name: "inertiaRate",
        len: 6,
        unit: "kg.m2/s",
        order: 1,
        description: "rate of the inertia tensor relative to B, elements as inertia",
    },
    BodyQuantity {
        name: "momentum",
        len: 3,
        unit: "kg.m/s",
        order: 1,
        description: "linear momentum of the mechanism relative to B, base frame B",
    },
    BodyQuantity {
        name: "angularMomentum",
        len: 3,
        unit: "N.m.s",
        order: 1,
        description: "angular momentum of the mechanism about B's origin relative to B, base \
                      frame B",
    },
    BodyQuantity {
        name: "base.meanForce",
        len: 3,
        unit: "N",
        order: 2,
        description: "mean of base.force over the step just completed, end-stop impulses \
                      included (the momentum delivered to the base over the step divided by its \
                      length; base.force itself at initialization), base frame B",
    },
    BodyQuantity {
        name: "base.meanTorque",
        len: 3,
        unit: "N.m",
        order: 2,
        description: "mean of base.torque over the step just completed, end-stop impulses \
                      included (base.torque itself at initialization), base frame B",
    },
    BodyQuantity {
        name: "base.meanBiasForce",
        len: 3,
        unit: "N",
        order: 2,
        description: "mean of base.biasForce over the step just completed, end-stop impulses \
                      included (base.biasForce itself at initialization): connect to a bus's \
                      force in the momentum-exact effector wiring, base frame B",
    },
    BodyQuantity {
        name: "base.meanBiasTorque",
        len: 3,
        unit: "N.m",
        order: 2,
        description: "mean of base.biasTorque over the step just completed, end-stop impulses \
                      included (base.biasTorque itself at initialization), base frame B",
    },
    BodyQuantity {
        name: "meanCom",
        len: 3,
        unit: "m",
        order: 0,
        description: "mean centre of mass over the step just completed (com itself at \
                      initialization), base frame B",
    },
    BodyQuantity {
        name: "meanInertia",
        len: 6,
        unit: "kg.m2",
        order: 0,
        description: "mean inertia tensor about B's origin over the step just completed \
                      (inertia itself at initialization), elements as inertia",
    },
];

/// Values of [`COUPLING_QUANTITIES`].
pub const COUPLING_LEN: usize = block_len(&COUPLING_QUANTITIES);

/// Index in [`COUPLING_QUANTITIES`] of the first step mean (`base.meanForce`); the step means
/// ([`crate::dynamics::base::StepMean`], issue 12) are the rest of the table.
pub const STEP_MEAN_QUANTITY: usize = 11;

/// Values of the step means (the tail of [`COUPLING_QUANTITIES`] from [`STEP_MEAN_QUANTITY`]).
pub const STEP_MEAN_LEN: usize = COUPLING_LEN - block_len_prefix(STEP_MEAN_QUANTITY);

/// Values of the first `n` entries of [`COUPLING_QUANTITIES`].
const fn block_len_prefix(n: usize) -> usize {
    let mut k = 0;
    let mut len = 0;
    while k < n {
        len += COUPLING_QUANTITIES[k].len;
        k += 1;
    }
    len
}

/// The step means in their output order (the tail of [`COUPLING_QUANTITIES`]).
pub fn step_mean_values(m: &crate::dynamics::base::StepMean) -> [f64; STEP_MEAN_LEN] {
    let i6 = crate::dynamics::base::MassProperties::inertia6(&m.inertia);
    let (f, n, bf, bn, c) = (m.force, m.torque, m.bias_force, m.bias_torque, m.com);
    [
        f.x, f.y, f.z, n.x, n.y, n.z, bf.x, bf.y, bf.z, bn.x, bn.y, bn.z, c.x, c.y, c.z, i6[0],
        i6[1], i6[2], i6[3], i6[4], i6[5],
    ]
}

/// Slots of the drive quantities at the start of the output layout.
pub mod slot {
    /// Drive angle (rad).
    pub const ANGLE: usize = 0;
    /// Drive rate (rad/s).
    pub const SPEED: usize = 1;
    /// Drive acceleration (rad/s²).
    pub const ACCEL: usize = 2;
    /// Drive torque (N·m).
    pub const TORQUE: usize = 3;
    /// Kinetic energy (J).
    pub const KINETIC: usize = 4;
    /// Potential energy (J).
    pub const POTENTIAL: usize = 5;
    /// Number of drive slots; the bodies follow.
    pub const DRIVE_SLOTS: usize = 6;
}

/// The layout of the flat output slice of a mechanism.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OutputLayout {
    /// Number of bodies.
    pub bodies: usize,
    /// Number of deployment measures (after [`COUPLING_QUANTITIES`]).
    pub measures: usize,
}

impl OutputLayout {
    /// The layout of `mech`'s outputs: its bodies and deployment measures.
    pub fn of(mech: &crate::mechanisms::catalogue::Mechanism) -> Self {
        Self {
            bodies: mech.body_names.len(),
            measures: mech.measures.len(),
        }
    }

    /// Total number of output values.
    pub fn len(&self) -> usize {
        self.measures_start() + self.measures
    }

    /// First slot of the deployment measures.
    pub fn measures_start(&self) -> usize {
        self.coupling_start() + COUPLING_LEN
    }

    /// First slot of the coupling block ([`COUPLING_QUANTITIES`], then the measures).
    pub fn coupling_start(&self) -> usize {
        slot::DRIVE_SLOTS + PER_BODY * self.bodies
    }

    /// Slot of component `i` (0-based) of coupling quantity `q` (index into
    /// [`COUPLING_QUANTITIES`]; `q = COUPLING_QUANTITIES.len()` is the measures, `i` the
    /// measure).
    pub fn coupling_slot(&self, q: usize, i: usize) -> usize {
        let offset: usize = COUPLING_QUANTITIES.iter().take(q).map(|x| x.len).sum();
        self.coupling_start() + offset + i
    }

    /// The slots of the step means ([`step_mean_values`] order).
    pub fn step_mean_slots(&self) -> std::ops::Range<usize> {
        let start = self.coupling_slot(STEP_MEAN_QUANTITY, 0);
        start..start + STEP_MEAN_LEN
    }

    /// Whether the layout is empty (never: the drive slots are always there).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Slot of component `i` (0-based) of quantity `q` (index into [`BODY_QUANTITIES`]) of
    /// body `b`.
    pub fn body_slot(&self, b: usize, q: usize, i: usize) -> usize {
        let offset: usize = BODY_QUANTITIES.iter().take(q).map(|x| x.len).sum();
        slot::DRIVE_SLOTS + PER_BODY * b + offset + i
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_matches_quantities() {
        let l = OutputLayout {
            bodies: 2,
            measures: 2,
        };
        assert_eq!(l.body_slot(1, 5, 2), l.coupling_start() - 1);
        assert_eq!(l.body_slot(0, 0, 0), slot::DRIVE_SLOTS);
        assert_eq!(l.coupling_slot(COUPLING_QUANTITIES.len(), 1), l.len() - 1);
        assert_eq!(
            l.coupling_slot(COUPLING_QUANTITIES.len(), 0),
            l.measures_start()
        );
        assert_eq!(PER_BODY, 19);
        assert_eq!(
            COUPLING_QUANTITIES[STEP_MEAN_QUANTITY].name,
            "base.meanForce"
        );
        assert_eq!(STEP_MEAN_LEN, 21);
        assert_eq!(l.step_mean_slots().end, l.measures_start());
    }
}
