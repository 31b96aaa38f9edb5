//! Motion-driven co-simulation (driveMode = 0): the initial outputs at the commanded motion,
//! and the step that carries the commanded motion to the step's end ([`crate::sim::stepping`]).

use super::{CoSim, CoSimError, fail, no_model, write_step_mean};
use crate::dynamics::base;
use crate::sim::{Mechanism, Source, stepping};

impl CoSim {
    /// The outputs at the commanded motion and base motion, the start of the first step's
    /// means. Leaves the values unchanged on error.
    pub(super) fn start_motion_driven(&mut self, mech: &Mechanism) -> Result<(), CoSimError> {
        let [q, qd, qdd] = self.v.inputs.motion;
        let base = self.base_motion();
        self.ensure_sim(mech, q, "angle_in")?;
        let mut out = std::mem::take(&mut self.v.outputs);
        let r = match self.sim.as_mut() {
            Some(sim) => sim.evaluate_moving(q, qd, qdd, &base, &mut out).map(Some),
            None => Ok(None),
        };
        self.v.outputs = out;
        let snap = r.map_err(|e| fail(format!("cannot evaluate the initial state: {e}")))?;
        let v = &mut self.v;
        v.motion = [q, qd, qdd];
        v.snap = snap;
        v.prev_motion = None;
        v.mean_pending = None;
        v.inputs_dirty = false;
        v.dof = self.sim.as_ref().map_or(0, |s| s.dof() as i32);
        v.forward = None;
        v.deployed = false;
        v.latch_impulse = 0.0;
        v.latch_energy = 0.0;
        v.events = 0;
        v.outputs_pending = false;
        v.outputs_valid = true;
        Ok(())
    }

    /// A motion-driven step from `tc` to `t_end = tc + h` (see the module docs).
    pub(super) fn step_motion_driven(
        &mut self,
        mech: &Mechanism,
        tc: f64,
        h: f64,
        t_end: f64,
    ) -> Result<(), CoSimError> {
        let [qa, qv, qacc] = self.v.inputs.motion;
        let base = self.base_motion();
        let range = self
            .sim
            .as_ref()
            .map(|s| s.model().drive_range)
            .ok_or_else(|| fail("the model was not built"))?;
        // NOTE: a file mechanism's model range carries the loop closure's continuation margin
        // beyond the user's [min, max]; the check and the message use the user's range.
        // Written only when a message needs it (not on every step).
        let range_doc = || match mech.source {
            Source::File { .. } => mech.drive_range_doc.clone(),
            _ => range.describe(),
        };
        let admissible =
            |q: f64| range.contains(q) && q >= mech.drive_limits.0 && q <= mech.drive_limits.1;
        if !admissible(qa) {
            return Err(fail(format!(
                "angle_in = {qa} rad at t = {tc} is outside the admissible range {} of {}",
                range_doc(),
                mech.drive_symbol
            )));
        }
        let jerk = self
            .v
            .jerk_in
            .or_else(|| stepping::estimate_jerk(self.v.prev_motion, tc, qv, qacc))
            .unwrap_or(0.0);
        let snap_d = self.v.snap_in.unwrap_or(0.0);
        let (q, qd, qdd) = stepping::carry(qa, qv, qacc, jerk, snap_d, h);
        if !admissible(q) {
            return Err(fail(format!(
                "the commanded motion reaches {} = {q} rad at t = {t_end} (angle_in + speed_in*h \
                 + accel_in*h^2/2 + jerk*h^3/6), outside the admissible range {}",
                mech.drive_symbol,
                range_doc(),
            )));
        }
        let start = self
            .v
            .snap
            .ok_or_else(|| fail("the motion-driven state was not initialized"))?;
        let base_end = base.carried(h);
        let mut out = std::mem::take(&mut self.v.outputs);
        let r = match self.sim.as_mut() {
            Some(s) => s
                .evaluate_moving(q, qd, qdd, &base_end, &mut out)
                .map(|end| (end, s.model().gravity)),
            None => Err(no_model()),
        };
        let (end, g) = match r {
            Ok(x) => x,
            Err(e) => {
                self.v.outputs = out;
                return Err(fail(format!("step to t = {t_end}: {e}")));
            }
        };
        let mean = base::step_mean(&start, &end, h, &base, &g);
        write_step_mean(self.layout, &mut out, &mean);
        let v = &mut self.v;
        v.outputs = out;
        v.snap = Some(end);
        v.prev_motion = Some([tc, qa, qv, qacc]);
        v.jerk_in = None;
        v.snap_in = None;
        v.inputs_dirty = false;
        v.motion = [q, qd, qdd];
        v.time = t_end;
        Ok(())
    }
}
