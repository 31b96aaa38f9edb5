//! Torque-driven co-simulation (driveMode = 1): the start of the forward dynamics at
//! `(angle_start, speed_start)`, the step through [`crate::dynamics::forward`] with its event
//! log, and the outputs it leaves pending until they are read.

use super::state::PendingMean;
use super::{CoSim, CoSimError, Note, fail, no_model, write_step_mean};
use crate::dynamics::base::{self, BaseMotion};
use crate::dynamics::forward::EventKind;
use crate::sim::{DeployedStop, Mechanism, slot};

impl CoSim {
    /// The forward-dynamics state at `(angle_start, speed_start)` and the outputs there. Leaves
    /// the values unchanged on error.
    pub(super) fn start_torque_driven(&mut self, mech: &Mechanism) -> Result<(), CoSimError> {
        let (q0, qd0) = (self.v.angle_start, self.v.speed_start);
        self.ensure_sim(mech, q0, "angle_start")?;
        let cfg = mech
            .forward_config(&self.v.params, &self.v.fwd)
            .map_err(|e| fail(format!("torque-driven settings: {e}")))?;
        // The start inside the end stops, said with the parameters' names (the engine's check
        // below knows no names).
        if !(q0 >= cfg.stops.folded && q0 <= cfg.stops.deployed) {
            let deployed = match &mech.stops.deployed {
                DeployedStop::Setting { name, .. } | DeployedStop::Parameter { name } => name,
            };
            return Err(fail(format!(
                "angle_start = {q0} rad is outside the end stops [angle_min, {deployed}] = [{}, {}] \
                 rad: move angle_start or the stop",
                cfg.stops.folded, cfg.stops.deployed
            )));
        }
        let t0 = self.v.start_time;
        let inputs = self.drive_inputs(t0);
        let mut out = self.v.outputs.clone();
        let sim = self.built()?;
        let st = sim
            .forward_start(&cfg, t0, q0, qd0, inputs)
            .map_err(|e| fail(format!("cannot start the torque-driven motion: {e}")))?;
        let p = st.current();
        let snap = sim
            .evaluate_moving(p.q, p.qd, p.qdd, &inputs.base, &mut out)
            .map_err(|e| fail(format!("cannot evaluate the initial state: {e}")))?;
        if let Some(x) = out.get_mut(slot::TORQUE) {
            *x = st.applied_torque(&cfg, inputs.torque);
        }
        let dof = sim.dof() as i32;
        let v = &mut self.v;
        v.outputs = out;
        v.motion = [p.q, p.qd, p.qdd];
        v.dof = dof;
        v.forward = Some(st);
        v.deployed = st.latched;
        v.latch_impulse = 0.0;
        v.latch_energy = 0.0;
        v.events = 0;
        v.outputs_pending = false;
        v.outputs_valid = true;
        v.snap = Some(snap);
        v.prev_motion = None;
        v.mean_pending = None;
        v.inputs_dirty = false;
        self.cfg = Some(cfg);
        Ok(())
    }

    /// A torque-driven step from `tc` to `t_end`: the motion and the drive outputs; the rest is
    /// left pending ([`CoSim::evaluate_pending`]).
    pub(super) fn step_torque_driven(
        &mut self,
        mech: &Mechanism,
        tc: f64,
        t_end: f64,
    ) -> Result<(), CoSimError> {
        let not_started = || fail("the torque-driven motion was not initialized");
        let cfg = self.cfg.ok_or_else(not_started)?;
        let mut st = self.v.forward.ok_or_else(not_started)?;
        let inputs = self.drive_inputs(tc);
        let torque = inputs.torque;
        let events = self
            .built()?
            .forward_advance(&cfg, &mut st, &inputs, t_end)
            .map_err(|e| {
                fail(format!(
                    "torque-driven step from t = {tc} to {t_end} under torque_in = {torque} N.m: {e}"
                ))
            })?;
        let p = st.current();
        for ev in &events {
            self.v.events = self.v.events.saturating_add(1);
            if matches!(
                ev.kind,
                EventKind::Latched
                    | EventKind::ReboundDeployed
                    | EventKind::ReboundFolded
                    | EventKind::Rested
            ) {
                self.v.latch_impulse = ev.impulse;
                self.v.latch_energy = -ev.energy;
            }
            self.notes.push(Note {
                warning: false,
                text: format!(
                    "{:?} at t = {} s ({} stop), impulse {:e}, kinetic energy change {:e} J",
                    ev.kind, ev.t, mech.drive_symbol, ev.impulse, ev.energy
                ),
            });
        }
        let applied = st.applied_torque(&cfg, torque);
        let v = &mut self.v;
        for (k, x) in [
            (slot::ANGLE, p.q),
            (slot::SPEED, p.qd),
            (slot::ACCEL, p.qdd),
            (slot::TORQUE, applied),
        ] {
            if let Some(o) = v.outputs.get_mut(k) {
                *o = x;
            }
        }
        // The means of this step are computed with the other lazy outputs, from the start
        // state (the previous step's end) and the end state.
        v.mean_pending = Some(PendingMean {
            start: v.motion,
            start_snap: v.snap,
            h: t_end - tc,
            base: inputs.base,
        });
        v.snap = None;
        v.forward = Some(st);
        v.deployed = st.latched;
        v.motion = [p.q, p.qd, p.qdd];
        v.outputs_pending = true;
        v.inputs_dirty = false;
        v.time = t_end;
        Ok(())
    }

    /// Evaluates the outputs a torque-driven step left pending (see the module docs).
    pub(super) fn evaluate_pending(&mut self) -> Result<(), CoSimError> {
        if !self.v.outputs_pending {
            return Ok(());
        }
        let [q, qd, qdd] = self.v.motion;
        let t = self.v.time;
        // The base motion the step was taken under at its end (the inputs may have been set
        // since).
        let base = self
            .v
            .forward
            .map(|f| f.inputs.at(t).base)
            .unwrap_or_default();
        let mut out = std::mem::take(&mut self.v.outputs);
        let torque = out.get(slot::TORQUE).copied().unwrap_or(f64::NAN);
        let pending = self.v.mean_pending;
        let r = match self.sim.as_mut() {
            Some(sim) => sim
                .evaluate_moving(q, qd, qdd, &base, &mut out)
                .and_then(|end| {
                    let mean = match pending {
                        Some(pm) => {
                            let start = match pm.start_snap {
                                Some(s) => s,
                                None => {
                                    // The start's outputs were never read: its mass properties
                                    // (relative to B, so independent of the base motion).
                                    let [q0, qd0, qdd0] = pm.start;
                                    let mut scratch = vec![0.0; out.len()];
                                    sim.evaluate_moving(
                                        q0,
                                        qd0,
                                        qdd0,
                                        &BaseMotion::default(),
                                        &mut scratch,
                                    )?
                                }
                            };
                            let g = sim.model().gravity;
                            Some(base::step_mean(&start, &end, pm.h, &pm.base, &g))
                        }
                        None => None,
                    };
                    Ok((end, mean))
                }),
            None => Err(no_model()),
        };
        if let Some(x) = out.get_mut(slot::TORQUE) {
            *x = torque;
        }
        let (end, mean) = match r {
            Ok(x) => x,
            Err(e) => {
                self.v.outputs = out;
                return Err(fail(format!(
                    "cannot evaluate the outputs at t = {}: {e}",
                    self.v.time
                )));
            }
        };
        if let Some(m) = mean {
            write_step_mean(self.layout, &mut out, &m);
        }
        self.v.outputs = out;
        self.v.snap = Some(end);
        self.v.mean_pending = None;
        self.v.outputs_pending = false;
        Ok(())
    }

    /// Re-evaluates the outputs at the current communication point under the inputs set since
    /// the step (direct feedthrough): motion-driven, at the motion the inputs command;
    /// torque-driven, at the step's end state with the acceleration under the new `torque_in`
    /// and base motion. The step means (of the step just completed) are kept. On error nothing
    /// changes.
    pub(super) fn refresh_feedthrough(&mut self) -> Result<(), CoSimError> {
        self.evaluate_pending()?;
        let t = self.v.time;
        let means = self.layout.step_mean_slots();
        let kept: Vec<f64> = self.v.outputs.get(means.clone()).unwrap_or(&[]).to_vec();
        let mut out = std::mem::take(&mut self.v.outputs);
        let r = if self.v.drive_mode == 1 {
            let (cfg, st) = (self.cfg, self.v.forward);
            let inputs = self.drive_inputs(t);
            match (self.sim.as_mut(), cfg, st) {
                (Some(sim), Some(cfg), Some(mut st)) => sim
                    .forward_advance(&cfg, &mut st, &inputs, t)
                    .and_then(|_| {
                        let p = st.current();
                        sim.evaluate_moving(p.q, p.qd, p.qdd, &inputs.base, &mut out)?;
                        if let Some(x) = out.get_mut(slot::TORQUE) {
                            *x = st.applied_torque(&cfg, inputs.torque);
                        }
                        Ok(())
                    }),
                _ => Ok(()),
            }
        } else {
            let [q, qd, qdd] = self.v.inputs.motion;
            let base = self.base_motion();
            match self.sim.as_mut() {
                Some(sim) => sim.evaluate_moving(q, qd, qdd, &base, &mut out).map(|_| ()),
                None => Ok(()),
            }
        };
        if let Some(dst) = out.get_mut(means) {
            dst.copy_from_slice(&kept);
        }
        self.v.outputs = out;
        r.map_err(|e| {
            fail(format!(
                "cannot evaluate the outputs at t = {t} under the inputs set since the step: {e}"
            ))
        })?;
        self.v.inputs_dirty = false;
        Ok(())
    }
}
