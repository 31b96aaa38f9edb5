"""Exact values at communication points in motion-driven mode (issue 12, item 4), through fmpy.

(a) a host that gives the jerk by fmi2SetRealInputDerivatives (canInterpolateInputs="true") gets
    the torque at t + h exactly for polynomial inputs of degree <= 3;
(b) a host that gives none (fmpy's plain simulate_fmu) gets the jerk estimated from the previous
    step's inputs: the default experiment's torque at t = 1 s within 2e-3 N·m of SPEC's value;
(c) inputs set after fmi2DoStep are direct feedthrough: the outputs read next reflect them, as the
    model structure's <Outputs> dependencies declare.

Run after `cargo xtask fmu`.
"""

import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]
SPEC_T1 = -22.90293045  # SPEC's check value: the triple-SLE's torque at t = 1 s (N·m)


def fmu_file(ident):
    path = ROOT / "target" / "fmu" / f"{ident}.fmu"
    if not path.exists():
        pytest.fail(f"{path} missing: run `cargo xtask fmu` first")
    return str(path)


class Slave:
    def __init__(self, ident, integers=None):
        path = fmu_file(ident)
        self.md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.fmu = FMU2Slave(
            guid=self.md.guid, unzipDirectory=self.unzip(path), modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=ident
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        for k, v in (integers or {}).items():
            self.fmu.setInteger([self.vr[k]], [v])

    def init(self, reals):
        self.set(reals)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def set(self, reals):
        self.fmu.setReal([self.vr[k] for k in reals], [float(x) for x in reals.values()])

    def get(self, name):
        return self.fmu.getReal([self.vr[name]])[0]

    def unzip(self, path):
        self.unzipdir = extract(path)
        return self.unzipdir

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzipdir, ignore_errors=True)


def motion(q, qd, qdd):
    return {"angle_in": q, "speed_in": qd, "accel_in": qdd}


def test_a_the_jerk_given_by_the_host_makes_cubic_inputs_exact():
    """A master that sets the motion inputs and the derivative of accel_in (the jerk) at the
    start of every step gets, at t + h, the torque of the exact state of a cubic motion
    beta(t) = 0.3 + 0.4 t + 0.5 t² − 0.35 t³: the same value as the FMU's own evaluation at that
    state (the inputs set at t + h, read without a step: direct feedthrough)."""
    c = (0.3, 0.4, 0.5, -0.35)
    exact = lambda t: (  # noqa: E731
        c[0] + c[1] * t + c[2] * t * t + c[3] * t**3,
        c[1] + 2 * c[2] * t + 3 * c[3] * t * t,
        2 * c[2] + 6 * c[3] * t,
    )
    s = Slave("TripleSLE")
    s.init(motion(*exact(0.0)))
    assert s.md.coSimulation.canInterpolateInputs
    jerk_vr = [s.vr["accel_in"]]
    h, worst, scale = 0.05, 0.0, 0.0
    for k in range(20):
        t = k * h
        s.set(motion(*exact(t)))
        s.fmu.setRealInputDerivatives(jerk_vr, [1], [6 * c[3]])
        s.fmu.doStep(t, h)
        stepped = s.get("torque"), s.get("angle"), s.get("accel")
        s.set(motion(*exact(t + h)))  # the exact state at t + h, evaluated without a step
        ref = s.get("torque"), s.get("angle"), s.get("accel")
        worst = max(worst, abs(stepped[0] - ref[0]) / abs(ref[0]))
        scale = max(scale, abs(ref[0]))
        assert abs(stepped[1] - ref[1]) <= 1e-13 and abs(stepped[2] - ref[2]) <= 1e-12
    s.close()
    print(f"\ncubic inputs with the jerk given: worst relative torque error {worst:.2e} (|torque| up to {scale:.2f} N·m)")
    assert worst <= 1e-9


def test_a_derivatives_of_the_other_inputs_are_accepted_with_a_warning_or_refused():
    s = Slave("TripleSLE")
    s.init(motion(0.3, 0.0, 0.0))
    # redundant orders of angle_in / speed_in: accepted
    s.fmu.setRealInputDerivatives([s.vr["angle_in"], s.vr["speed_in"]], [1, 1], [0.0, 0.0])
    # torque_in and a base input: held over a step, a warning (fmpy raises only above it)
    s.fmu.setRealInputDerivatives([s.vr["torque_in"], s.vr["base.omega[1]"]], [1, 1], [1.0, 1.0])
    from fmpy.fmi1 import FMICallException

    with pytest.raises(FMICallException):
        s.fmu.setRealInputDerivatives([s.vr["accel_in"]], [3], [1.0])  # beyond the quartic
    with pytest.raises(FMICallException):
        s.fmu.setRealInputDerivatives([s.vr["angle"]], [1], [1.0])  # an output
    s.close()


def test_b_plain_simulate_fmu_of_the_default_experiment_estimates_the_jerk():
    """fmpy sets the inputs at the start of each step and reads the outputs at its end; with the
    default scenario sampled at the communication points as its input signal, the torque at
    t = 1 s is within 2e-3 N·m of SPEC's check value (0.19 N·m with the acceleration held)."""
    t = np.linspace(0.0, 2.0, 201)
    sig = np.zeros(len(t), dtype=[("time", np.float64), ("angle_in", np.float64), ("speed_in", np.float64), ("accel_in", np.float64)])
    sig["time"], sig["angle_in"], sig["speed_in"], sig["accel_in"] = t, 0.1 + 1 - np.cos(t), np.sin(t), np.cos(t)
    r = simulate_fmu(fmu_file("TripleSLE"), fmi_type="CoSimulation", input=sig, output=["torque", "angle"])
    k = int(np.argmin(np.abs(r["time"] - 1.0)))
    assert abs(r["time"][k] - 1.0) < 1e-12
    err = abs(r["torque"][k] - SPEC_T1)
    print(f"\nsimulate_fmu, default experiment: torque at t = 1 s {r['torque'][k]:.8f} N·m, {err:.2e} from SPEC")
    assert err <= 2e-3


def test_c_inputs_set_after_a_step_are_direct_feedthrough():
    """After fmi2DoStep, the exact inputs at the new point read back SPEC's torque at once (no
    step), in motion-driven mode; in torque-driven mode a new torque_in changes accel and torque
    at once, not the angle; the step means do not change; the description declares exactly that."""
    s = Slave("TripleSLE")
    s.init(motion(0.1, 0.0, 1.0))
    h = 0.01
    for k in range(100):
        t = k * h
        s.set(motion(0.1 + 1 - math.cos(t), math.sin(t), math.cos(t)))
        s.fmu.doStep(t, h)
    stepped, mean = s.get("torque"), s.get("base.meanTorque[1]")
    s.set(motion(0.1 + 1 - math.cos(1.0), math.sin(1.0), math.cos(1.0)))
    assert abs(s.get("torque") - SPEC_T1) <= 1e-9 * abs(SPEC_T1)
    assert abs(s.get("angle") - 0.5596976941) <= 1e-9
    assert s.get("base.meanTorque[1]") == mean and s.get("torque") != stepped
    s.close()

    s = Slave("TripleSLE", {"driveMode": 1})
    s.init({"angle_start": 0.3, "speed_start": 0.0, "torque_in": 2.0})
    s.fmu.doStep(0.0, 0.01)
    angle, accel, torque = s.get("angle"), s.get("accel"), s.get("torque")
    s.set({"torque_in": 5.0})
    assert s.get("angle") == angle and s.get("torque") == pytest.approx(torque + 3.0, abs=1e-12)
    assert s.get("accel") > accel  # the drive accelerates at once under the larger torque
    s.close()

    md = read_model_description(fmu_file("TripleSLE"))
    index = {v.name: k for k, v in enumerate(md.modelVariables)}
    deps = {md.modelVariables[index[u.variable.name]].name: {d.name for d in u.dependencies} for u in md.outputs}
    assert deps["angle"] == {"angle_in"}
    assert deps["speed"] == {"speed_in"}
    assert {"angle_in", "speed_in", "accel_in", "torque_in", "base.alpha[2]"} <= deps["torque"]
    assert deps["base.meanTorque[1]"] == set() and deps["mass"] == set() and deps["dof"] == set()
    assert deps["body.link6.velocity[1]"] == {"angle_in", "speed_in"}
