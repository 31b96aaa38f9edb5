//! The torque-driven settings (driveMode = 1) of a mechanism's FMU: the drive model (damping,
//! Coulomb friction, preloaded spring), the end stops the mechanism declares
//! ([`crate::mechanisms::catalogue::StopDecl`]), the stop mode and the integrator tolerance, and
//! the engine's [`ForwardConfig`] made from them.

use super::SimError;
use crate::dynamics::forward::{Coordinate, DriveModel, EndStops, ForwardConfig, StopMode};
use crate::dynamics::integrate::Tolerances;
use crate::mechanisms::catalogue::{DeployedStop, Mechanism, Source};

/// The torque-driven settings (driveMode = 1), in their storage order (see
/// [`ForwardSettings::values`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ForwardParam {
    /// Viscous damping at the drive joint (N·m·s/rad).
    Damping = 0,
    /// Coulomb friction torque at the drive joint (N·m).
    Coulomb = 1,
    /// Torsion spring stiffness (N·m/rad).
    SpringStiffness = 2,
    /// Torsion spring preload (N·m) at `spring_reference`.
    SpringPreload = 3,
    /// Angle of the spring's preload (rad).
    SpringReference = 4,
    /// Coefficient of restitution of the rebounds (1).
    Restitution = 5,
    /// Folded stop (rad).
    AngleMin = 6,
    /// The deployment stop (rad) when the mechanism declares it as a setting
    /// ([`DeployedStop::Setting`]: `beta_max` of the triple-SLE, `angle_max` of a mechanism
    /// file); the hoop's is its parameter φ.
    AngleMax = 7,
}

/// Number of [`ForwardParam`] values.
pub const FORWARD_PARAMS: usize = 8;

/// One torque-driven setting as the variable table declares it.
#[derive(Clone, Debug, PartialEq)]
pub struct ForwardParamSpec {
    /// Which setting.
    pub param: ForwardParam,
    /// Variable name.
    pub name: String,
    /// SI unit (a unit of the variable table; "" for dimensionless).
    pub unit: &'static str,
    /// Default value (SI).
    pub default: f64,
    /// Declared minimum.
    pub min: Option<f64>,
    /// Declared maximum.
    pub max: Option<f64>,
    /// Description.
    pub description: String,
}

/// `stopMode` value: latch at the deployment stop.
pub const STOP_LATCH: i32 = 0;
/// `stopMode` value: rebound at the deployment stop with `restitution`.
pub const STOP_REBOUND: i32 = 1;

/// The bounds of the integrator tolerance taken from `fmi2SetupExperiment`: below 1e-14 the
/// local error test is below the rounding of the stages; above 1e-3 the end-stop location and
/// the energy balance are no longer meaningful.
pub const TOLERANCE_RANGE: (f64, f64) = (1e-14, 1e-3);

/// The torque-driven settings of one instance.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ForwardSettings {
    /// Values in [`ForwardParam`] order.
    pub values: [f64; FORWARD_PARAMS],
    /// `stopMode` ([`STOP_LATCH`] or [`STOP_REBOUND`]).
    pub stop_mode: i32,
    /// `fmi2SetupExperiment`'s tolerance, when defined.
    pub tolerance: Option<f64>,
}

impl ForwardSettings {
    /// The value of `p`.
    pub fn get(&self, p: ForwardParam) -> f64 {
        self.values.get(p as usize).copied().unwrap_or(f64::NAN)
    }
}

impl Mechanism {
    /// The torque-driven settings this mechanism declares: the drive model's, the folded stop
    /// `angle_min`, and the deployment stop when it is a setting ([`DeployedStop::Setting`]).
    pub fn forward_params(&self) -> Vec<ForwardParamSpec> {
        use ForwardParam as F;
        let spec =
            |param, name: &str, unit, default, min, max, description: &str| ForwardParamSpec {
                param,
                name: name.into(),
                unit,
                default,
                min,
                max,
                description: description.into(),
            };
        let mut v = vec![
            spec(
                F::Damping,
                "damping",
                "N.m.s/rad",
                0.0,
                Some(0.0),
                None,
                "Viscous damping at the drive joint: torque -damping*speed (driveMode = 1)",
            ),
            spec(
                F::Coulomb,
                "coulomb",
                "N.m",
                0.0,
                Some(0.0),
                None,
                "Coulomb friction torque at the drive joint: -coulomb*sign(speed) while moving, \
                 sticking at rest while the other torques are within +-coulomb (driveMode = 1)",
            ),
            spec(
                F::SpringStiffness,
                "spring_stiffness",
                "N.m/rad",
                0.0,
                Some(0.0),
                None,
                "Torsion spring at the drive joint: torque spring_preload - \
                 spring_stiffness*(angle - spring_reference) (driveMode = 1)",
            ),
            spec(
                F::SpringPreload,
                "spring_preload",
                "N.m",
                0.0,
                None,
                None,
                "Torsion spring torque at spring_reference (driveMode = 1)",
            ),
            spec(
                F::SpringReference,
                "spring_reference",
                "rad",
                0.0,
                None,
                None,
                "Drive angle at which the spring torque is spring_preload (driveMode = 1)",
            ),
            spec(
                F::Restitution,
                "restitution",
                "",
                0.5,
                Some(0.0),
                Some(1.0),
                "Coefficient of restitution at the stops: the rate reverses, scaled by it (the \
                 deployment stop when stopMode = 1, the folded stop always)",
            ),
            spec(
                F::AngleMin,
                "angle_min",
                "rad",
                self.stops.folded_default,
                Some(self.drive_limits.0.max(0.0)),
                Some(self.drive_limits.1),
                &self.stops.folded_description,
            ),
        ];
        if let DeployedStop::Setting {
            name,
            default,
            max,
            description,
            ..
        } = &self.stops.deployed
        {
            v.push(spec(
                F::AngleMax,
                name,
                "rad",
                *default,
                Some(self.drive_limits.0.max(0.0)),
                Some(*max),
                description,
            ));
        }
        v
    }

    /// Default torque-driven settings (no tolerance given).
    pub fn forward_defaults(&self) -> ForwardSettings {
        let mut values = [0.0; FORWARD_PARAMS];
        for p in self.forward_params() {
            if let Some(x) = values.get_mut(p.param as usize) {
                *x = p.default;
            }
        }
        ForwardSettings {
            values,
            stop_mode: STOP_LATCH,
            tolerance: None,
        }
    }

    /// The engine's forward-dynamics configuration for design parameters `params` and the
    /// torque-driven `settings`. The deployment stop is `beta_max` (triple-SLE, integrated in
    /// the angle) or φ (the hoop, integrated in σ = √(φ − θ), see
    /// [`Coordinate::SqrtToDeployed`]). The integrator's relative and absolute tolerances are both
    /// `fmi2SetupExperiment`'s tolerance when defined, clamped to [`TOLERANCE_RANGE`] (the
    /// absolute one in rad and rad/s, σ units for the hoop), else the engine's default 1e-10.
    pub fn forward_config(
        &self,
        params: &[f64],
        settings: &ForwardSettings,
    ) -> Result<ForwardConfig, SimError> {
        use ForwardParam as F;
        let bad = |name: &str, value: f64, reason: &str| {
            Err(SimError::Setting {
                name: name.into(),
                value,
                reason: reason.into(),
            })
        };
        for p in self.forward_params() {
            let x = settings.get(p.param);
            if !x.is_finite() {
                return bad(&p.name, x, "must be finite");
            }
        }
        for (p, name) in [
            (F::Damping, "damping"),
            (F::Coulomb, "coulomb"),
            (F::SpringStiffness, "spring_stiffness"),
        ] {
            if settings.get(p) < 0.0 {
                return bad(name, settings.get(p), "must be >= 0");
            }
        }
        let e = settings.get(F::Restitution);
        if !(0.0..=1.0).contains(&e) {
            return bad("restitution", e, "must be in [0, 1]");
        }
        let (deployed, coordinate) = match &self.stops.deployed {
            DeployedStop::Setting {
                name, max, range, ..
            } => {
                let b = settings.get(F::AngleMax);
                // NOTE: a built-in's stop lies strictly below its singular end; a file's may
                // be its drive.max (the closure solver reports a configuration it cannot
                // place there).
                let ok = match self.source {
                    Source::BuiltIn(_) => b > self.drive_limits.0 && b < *max,
                    Source::File { .. } => b > self.drive_limits.0 && b <= *max,
                };
                if !ok {
                    return Err(SimError::Setting {
                        name: name.clone(),
                        value: b,
                        reason: format!("must be in {range}"),
                    });
                }
                (b, Coordinate::Angle)
            }
            DeployedStop::Parameter { name } => (
                self.param_index(name)
                    .and_then(|k| params.get(k))
                    .copied()
                    .unwrap_or(f64::NAN),
                Coordinate::SqrtToDeployed,
            ),
        };
        let folded = settings.get(F::AngleMin);
        let lower = self.drive_limits.0;
        match self.source {
            Source::BuiltIn(_) if !(folded > lower && folded < deployed) => {
                return bad(
                    "angle_min",
                    folded,
                    "must be > 0 and below the deployment stop (beta_max, or phi for the hoop)",
                );
            }
            Source::File { .. } if !(folded >= lower && folded < deployed) => {
                return Err(SimError::Setting {
                    name: "angle_min".into(),
                    value: folded,
                    reason: format!("must be in [{lower}, angle_max = {deployed})"),
                });
            }
            _ => {}
        }
        let mode = match settings.stop_mode {
            STOP_LATCH => StopMode::Latch,
            STOP_REBOUND => StopMode::Rebound(e),
            m => return bad("stopMode", f64::from(m), "must be 0 (latch) or 1 (rebound)"),
        };
        let mut tol = Tolerances::default();
        if let Some(t) = settings.tolerance {
            let t = if t.is_finite() {
                t.clamp(TOLERANCE_RANGE.0, TOLERANCE_RANGE.1)
            } else {
                tol.rtol
            };
            tol.rtol = t;
            tol.atol = t;
        }
        Ok(ForwardConfig {
            drive: DriveModel {
                damping: settings.get(F::Damping),
                coulomb: settings.get(F::Coulomb),
                spring_stiffness: settings.get(F::SpringStiffness),
                spring_preload: settings.get(F::SpringPreload),
                spring_reference: settings.get(F::SpringReference),
            },
            stops: EndStops {
                folded,
                deployed,
                mode,
            },
            tol,
            max_steps: FORWARD_MAX_STEPS,
            coordinate,
        })
    }
}

/// Most internal integrator steps in one `fmi2DoStep` (bounds the work of a call; a 33-minute
/// hoop deployment in one step takes a few thousand).
pub const FORWARD_MAX_STEPS: u32 = 10_000_000;
