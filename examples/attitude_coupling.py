"""Attitude coupling: the double-hoop truss (DoubleHoopTruss.fmu) deploying on a free-floating
spacecraft bus (SpacecraftBus.fmu), co-simulated by an explicit fmpy master loop (SPEC §4 ports).

Three wirings (all in the base frame B, which is the bus body frame at its attachment point):

- "mean" (issue 12; the default): the bus integrates the hoop's rigid inertia with its own and
  takes the rest of the hoop's wrench, both as the hoop's means over the step just completed
  (the momentum the hoop delivered over it, end-stop impulses included):

    hoop base.meanBiasForce[1..3], base.meanBiasTorque[1..3] -> bus force[1..3], torque[1..3]
    hoop mass, meanCom[1..3], meanInertia[1..6]              -> bus load.mass, load.com[1..3], load.inertia[1..6]
    bus omega[1..3], alpha[1..3], accel[1..3]                -> hoop base.omega[1..3], base.alpha[1..3], base.accel[1..3]

- "effector" (issue 6): the same with the bias wrench and the mass properties sampled at the
  communication point (base.biasForce, base.biasTorque; mass, com, inertia);

- "wrench" (SPEC §4's plain wiring): the whole wrench, the bus alone:

    hoop base.force[1..3], base.torque[1..3]  ->  bus force[1..3], torque[1..3]
    bus omega[1..3], alpha[1..3], accel[1..3] ->  hoop base.omega[1..3], base.alpha[1..3], base.accel[1..3]

Drive of the hoop (`--drive`):
- `spring` (default): torque-driven (driveMode = 1) by the FMU's drive model, a preloaded damped
  torsion spring (`spring_preload` 0.4 N·m, `spring_stiffness` 0.05 N·m/rad, `damping`
  2 N·m·s/rad, reference = start = 10°, at rest); it deploys and latches at theta = phi.
- `cycloidal`: motion-driven (driveMode = 0) by SPEC §2's default profile, 10° -> 118° in 120 s,
  rest to rest; the master sets angle_in, speed_in, accel_in at the start of every step.

The master steps both FMUs with FMU2Slave at a fixed communication step (`--step`, 10 ms), by
one of seven schemes (`--scheme`):
- `mean-gauss-seidel` (default): mean wiring, the hoop steps first from the bus's outputs at t,
  the bus then with the hoop's means over [t, t + h] (fmucontainer's sequential mode): the total
  momentum is conserved to second order in h, the latch's impulse reaches the bus in its step
  (docs/coupling.md);
- `mean-jacobi`: mean wiring, both FMUs step from the other's outputs at t (fmpy's SSP runner,
  fmucontainer's default): the bus gets the means one step late (first order);
- `effector-gauss-seidel`, `effector-jacobi`: the effector wiring of issue 6 (first order; the
  latch's impulse never reaches the bus);
- `interface-jacobian`: wrench wiring; at each communication point the master solves the linear
  part of the coupling through the base accelerations (the hoop's rigid inertia riding on the
  bus: an algebraic loop) for consistent inputs, then steps both FMUs from t (InterfaceJacobian);
- `jacobi`, `gauss-seidel`: wrench wiring, plain explicit coupling as above. They diverge at the
  default bus once the hoop is past theta ~ 70° (its inertia about the rim node OB_0 then
  exceeds the bus's: the loop's gain is above 1), and on a light bus at once; they are here to
  show that.

Total angular momentum about the inertial origin, in I (derived in `total_momentum`):
R = the bus attitude (B -> I), r_O, v_O = attach.position/velocity, omega in B, and the hoop's
m, c, I_O, p, h (mass, com, inertia, momentum, angularMomentum, all in B, about B's origin):

    P_mech = R (m (R^T v_O + omega x c) + p)
    H_mech = R (h + I_O omega + m c x (R^T v_O)) + r_O x P_mech
    H_total = bus.angularMomentum + H_mech,   P_total = bus.momentum + P_mech

Both stay 0 for the free-floating system up to the co-simulation's error (tables:
scripts/latch_coupling.py, tests/python/test_coupling.py). The summary prints |H_total| before
and after the latch.

Writes into `--out` (default out/coupling/): attitude_coupling_<drive>.csv, .png (bus attitude,
rate, interface torque, momentum), and the spring system (effector wiring) as
attitude_coupling.ssp (run by `fmpy.ssp.simulation.simulate_ssp`).
Run after `cargo xtask fmu`:

    .venv/bin/python examples/attitude_coupling.py [--drive spring|cycloidal] [--out DIR]
"""

import argparse
import math
import shutil
import sys
import time
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cosim_files import System, write_ssp  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FMU_DIR = ROOT / "target" / "fmu"
HOOP_FMU = FMU_DIR / "DoubleHoopTruss.fmu"
BUS_FMU = FMU_DIR / "SpacecraftBus.fmu"

THETA0 = math.radians(10.0)
THETA1 = math.radians(118.0)
T_PROFILE = 120.0

# No gravity: a bus in orbit and its mechanism fall freely together, so in the bus's frame no
# gravity acts (the bus feels only the mechanism's wrench). The hoop's default g is 0 already;
# a file mechanism keeps its file's gravity unless told, which would pull its bodies as on the
# ground and spin the bus.
ORBIT = {"g[1]": 0.0, "g[2]": 0.0, "g[3]": 0.0}

# The spring deployment of examples/torque_deployment.py (it latches at phi within 120 s).
SPRING = {
    "angle_start": THETA0,
    "speed_start": 0.0,
    "spring_preload": 0.4,
    "spring_stiffness": 0.05,
    "spring_reference": THETA0,
    "damping": 2.0,
    **ORBIT,
}


def vec(name, n):
    return [f"{name}[{i}]" for i in range(1, n + 1)]


# SPEC §4 / TEAM.md port names.
WRENCH = vec("base.force", 3) + vec("base.torque", 3)
# the wrench at zero base acceleration, and the rigid mass properties (the effector wiring)
BIAS = vec("base.biasForce", 3) + vec("base.biasTorque", 3)
RIGID = ["mass"] + vec("com", 3) + vec("inertia", 6)
# their means over the step just completed, end-stop impulses included (the mean wiring, issue 12)
MEAN_BIAS = vec("base.meanBiasForce", 3) + vec("base.meanBiasTorque", 3)
MEAN_RIGID = ["mass"] + vec("meanCom", 3) + vec("meanInertia", 6)
BASE_IN = vec("base.omega", 3) + vec("base.alpha", 3) + vec("base.accel", 3)
BUS_IN = vec("force", 3) + vec("torque", 3)
LOAD_IN = ["load.mass"] + vec("load.com", 3) + vec("load.inertia", 6)
BUS_MOTION = vec("omega", 3) + vec("alpha", 3) + vec("accel", 3)
MASS_PROPS = RIGID + vec("momentum", 3) + vec("angularMomentum", 3)
HOOP_OUT = (
    WRENCH
    + BIAS
    + MASS_PROPS
    + MEAN_BIAS
    + MEAN_RIGID[1:]
    + vec("base.meanForce", 3)
    + vec("base.meanTorque", 3)
    + ["angle", "speed", "torque", "aperture.diameter", "aperture.height"]
)
BUS_OUT = (
    BUS_MOTION
    + vec("quaternion", 4)
    + vec("attach.position", 3)
    + vec("attach.velocity", 3)
    + vec("momentum", 3)
    + vec("angularMomentum", 3)
    + vec("position", 3)
    + vec("velocity", 3)
)


# scheme -> (wiring, order): "effector" passes the hoop's bias wrench and rigid mass properties
# to the bus (which integrates that inertia with its own), "wrench" the whole wrench; "jacobi": both
# FMUs step from the other's outputs at t, "gauss-seidel": the hoop first, the bus then with the
# hoop's outputs at t + h; "interface-jacobian": wrench wiring, the loop solved by the master.
SCHEMES = {
    "mean-gauss-seidel": ("mean", "gauss-seidel"),
    "mean-jacobi": ("mean", "jacobi"),
    "effector-jacobi": ("effector", "jacobi"),
    "effector-gauss-seidel": ("effector", "gauss-seidel"),
    "interface-jacobian": ("wrench", "interface-jacobian"),
    "gauss-seidel": ("wrench", "gauss-seidel"),
    "jacobi": ("wrench", "jacobi"),
}
DEFAULT_SCHEME = "mean-gauss-seidel"


def wiring_ports(wiring):
    """(hoop outputs, bus inputs) connected by a wiring, in matching order."""
    if wiring == "mean":
        return MEAN_BIAS + MEAN_RIGID, BUS_IN + LOAD_IN
    if wiring == "effector":
        return BIAS + RIGID, BUS_IN + LOAD_IN
    return WRENCH, BUS_IN


def ac_inertia(el):
    """3×3 tensor from the elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx."""
    xx, yy, zz, xy, yz, zx = el
    return np.array([[xx, xy, zx], [xy, yy, yz], [zx, yz, zz]])


def cycloidal(t):
    """SPEC §2's default profile: angle, rate, acceleration (rad, rad/s, rad/s²) at t."""
    if t >= T_PROFILE:
        return THETA1, 0.0, 0.0
    w = 2 * math.pi / T_PROFILE
    span = THETA1 - THETA0
    return (
        THETA0 + span * (t / T_PROFILE - math.sin(w * t) / (2 * math.pi)),
        span / T_PROFILE * (1 - math.cos(w * t)),
        span / T_PROFILE * w * math.sin(w * t),
    )


class Slave:
    """One FMU instance stepped by hand, with optional timing of every FMI call."""

    def __init__(self, fmu_path, name, integers=None, reals=None, timers=None):
        md = read_model_description(str(fmu_path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.start = {v.name: v.start for v in md.modelVariables}
        self.unzipdir = extract(str(fmu_path))
        self.owns_unzipdir = True  # removed by close()
        self.fmu = FMU2Slave(
            guid=md.guid, unzipDirectory=self.unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name
        )
        self.name = name
        self.timers = timers
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        if integers:
            self.fmu.setInteger(self.refs(integers), list(integers.values()))
        if reals:
            self.fmu.setReal(self.refs(reals), [float(x) for x in reals.values()])
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def refs(self, names):
        missing = [n for n in names if n not in self.vr]
        if missing:
            raise SystemExit(f"{self.name}: the FMU has no variable {missing[0]!r} (SPEC §4 ports missing?)")
        return [self.vr[n] for n in names]

    def _timed(self, what, f, *args):
        if self.timers is None:
            return f(*args)
        t0 = time.perf_counter()
        r = f(*args)
        key = (self.name, what)
        self.timers[key] = self.timers.get(key, 0.0) + time.perf_counter() - t0
        return r

    def get(self, refs):
        return self._timed("getReal", self.fmu.getReal, refs)

    def set(self, refs, values):
        self._timed("setReal", self.fmu.setReal, refs, values)

    def step(self, t, h):
        self._timed("doStep", self.fmu.doStep, t, h)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        if getattr(self, "owns_unzipdir", False):
            shutil.rmtree(self.unzipdir, ignore_errors=True)


def skew(v):
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


class InterfaceJacobian:
    """The linear part of the coupling through the base accelerations, solved at each
    communication point (the "added-mass" correction of an explicit co-simulation).

    The hoop's wrench depends on the base's accelerations x = (accel, alpha) at once (its inertia
    rides on the base), and the bus's accelerations on the wrench at once: an algebraic loop. An
    explicit scheme that passes x and W = (force, torque) with a step's delay iterates it with the
    gain ~ (the mechanism's inertia about B's origin) / (the bus's), and diverges when that is
    above 1: the deployed hoop about its rim node OB_0 (~60 kg at ~3.5 m) against the default bus
    (800/900/600 kg·m²) gets there at theta ~ 70° (the x and z channels grow by ~1.2 per step).

    Here, at t_k, with the hoop's wrench W_k (computed with the base accelerations x_h it was
    given) and the bus's accelerations x_k (under the wrench W_b it was given), both linearized:
        W = W_k + A (x − x_h),  A = −(spatial inertia of the hoop, rigid, about B's origin),
        x = x_k + B (W − W_b),  B = the bus's response at the attachment point,
    solve for the consistent (x, W) and give x to the hoop, W to the bus (both step from t_k).
    A is exact for the motion-driven hoop (its relative motion does not respond to x); for the
    torque-driven one its free drive makes the true response slightly softer (rank one), which
    leaves a small residual gain. Ignored in both A and B: terms in omega (state, not input)."""

    def __init__(self, bus_mass, bus_inertia, attach):
        i_inv = np.linalg.inv(bus_inertia)
        r = skew(attach)
        # bus: alpha = I⁻¹ (tau + attach × F);  a_O = F / m − attach × alpha ... = F/m − [r] alpha
        b = np.zeros((6, 6))
        b[3:, 3:] = i_inv
        b[3:, :3] = i_inv @ r
        b[:3, :3] = np.eye(3) / bus_mass - r @ b[3:, :3]
        b[:3, 3:] = -r @ b[3:, 3:]
        self.b = b

    def solve(self, mass, com, inertia, w_k, x_h, x_k, w_b):
        c = skew(com)
        a = np.empty((6, 6))
        a[:3, :3] = -mass * np.eye(3)  # F = −m (a_O + alpha × c)
        a[:3, 3:] = mass * c
        a[3:, :3] = -mass * c  # tau = −(m c × a_O + I_O alpha)
        a[3:, 3:] = -inertia
        rhs = x_k + self.b @ (w_k - a @ x_h - w_b)
        x = np.linalg.solve(np.eye(6) - self.b @ a, rhs)
        return x, w_k + a @ (x - x_h)


def run_coupled(
    drive="spring",
    h=0.01,
    stop=120.0,
    scheme=DEFAULT_SCHEME,
    first_inputs="initial",
    hoop_params=None,
    bus_params=None,
    hoop_fmu=HOOP_FMU,
    bus_fmu=BUS_FMU,
    timers=None,
    make_slave=Slave,
):
    """Co-simulate bus + hoop; returns a dict of arrays (one row per communication point, t = 0
    included): time, every HOOP_OUT and BUS_OUT name (hoop outputs as `hoop.<name>`, bus outputs
    as `bus.<name>`).

    scheme: one of SCHEMES (module docs). first_inputs: "initial" (default): the bus is
    initialized with its inputs at their start values (no load) and the first step passes each
    FMU's outputs at t = 0; "zero": 0.0 on every coupling input at the first step (what fmpy's SSP
    runner does); "initialized": the bus is initialized with the hoop's outputs at t = 0 on its
    connected inputs, so its alpha, accel at t = 0 already respond to them (what fmucontainer
    does: it initializes the FMUs in order and passes the links during initialization).
    `timers`, if a dict, accumulates the wall time of every FMI call by (instance, call).
    `make_slave(fmu_path, name, integers, reals, timers)` gives each FMU's instance, initialized
    (default: a new `Slave`; examples/sweep.py hands out one reset instance per partition)."""
    if drive not in ("spring", "cycloidal"):
        raise ValueError(f"drive must be spring or cycloidal, not {drive!r}")
    if scheme not in SCHEMES:
        raise ValueError(f"scheme must be one of {tuple(SCHEMES)}, not {scheme!r}")
    if first_inputs not in ("initial", "zero", "initialized"):
        raise ValueError(f"first_inputs must be initial, zero or initialized, not {first_inputs!r}")
    wiring, order = SCHEMES[scheme]
    src_names, dst_names = wiring_ports(wiring)
    params = dict(SPRING) if drive == "spring" else dict(ORBIT)
    params.update(hoop_params or {})
    hoop = make_slave(hoop_fmu, "hoop", {"driveMode": 1 if drive == "spring" else 0}, params, timers)
    if drive == "cycloidal":
        hoop.set(hoop.refs(["angle_in", "speed_in", "accel_in"]), list(cycloidal(0.0)))
    bus_start = dict(bus_params or {})
    if first_inputs == "initialized":  # fmucontainer's initialization: the hoop's outputs reach the bus
        bus_start.update(zip(dst_names, hoop.get(hoop.refs(src_names))))
    bus = make_slave(bus_fmu, "bus", None, bus_start, timers)
    hoop_out, bus_out = hoop.refs(HOOP_OUT), bus.refs(BUS_OUT)
    base_in, bus_in = hoop.refs(BASE_IN), bus.refs(dst_names)
    motion_in = hoop.refs(["angle_in", "speed_in", "accel_in"])
    src = [HOOP_OUT.index(x) for x in src_names]  # the hoop's outputs the bus takes
    nm = len(BUS_MOTION)  # BUS_MOTION leads BUS_OUT

    n = int(round(stop / h))
    y_hoop = np.empty((n + 1, len(HOOP_OUT)))
    y_bus = np.empty((n + 1, len(BUS_OUT)))
    y_hoop[0] = hoop.get(hoop_out)
    y_bus[0] = bus.get(bus_out)
    load = [0.0] * len(src) if first_inputs == "zero" else list(y_hoop[0, src])
    motion = [0.0] * nm if first_inputs == "zero" else list(y_bus[0, :nm])
    if order == "interface-jacobian":
        bp = {k: float(v) for k, v in bus.start.items() if k in ("mass", "attach[1]", "attach[2]", "attach[3]") or k.startswith("inertia[")}
        bp.update(bus_params or {})
        ij = InterfaceJacobian(
            bp["mass"], ac_inertia([bp[f"inertia[{i}]"] for i in range(1, 7)]), np.array([bp[f"attach[{i}]"] for i in (1, 2, 3)])
        )
        i_mass, i_com, i_inertia = HOOP_OUT.index("mass"), HOOP_OUT.index("com[1]"), HOOP_OUT.index("inertia[1]")
        x_h = np.zeros(6)  # the base accelerations (accel, alpha) the hoop's outputs were computed with
        w_b = np.array(y_hoop[0, src]) if first_inputs == "initialized" else np.zeros(6)  # the bus's load
    for k in range(n):
        t = k * h
        if order == "interface-jacobian":
            yh, yb = y_hoop[k], y_bus[k]
            x, w = ij.solve(
                yh[i_mass], yh[i_com : i_com + 3], ac_inertia(yh[i_inertia : i_inertia + 6]), yh[src], x_h, np.concatenate((yb[6:9], yb[3:6])), w_b
            )
            motion = [*yb[0:3], *x[3:], *x[:3]]  # omega (bus state), alpha, accel
            load = list(w)
            x_h, w_b = x, w
        hoop.set(base_in, motion)
        if drive == "cycloidal":
            hoop.set(motion_in, list(cycloidal(t)))
        if order != "gauss-seidel":
            bus.set(bus_in, load)
        hoop.step(t, h)
        y_hoop[k + 1] = hoop.get(hoop_out)
        load = list(y_hoop[k + 1, src])
        if order == "gauss-seidel":
            bus.set(bus_in, load)
        bus.step(t, h)
        y_bus[k + 1] = bus.get(bus_out)
        motion = list(y_bus[k + 1, :nm])
    hoop.close()
    bus.close()
    res = {"time": np.arange(n + 1) * h}
    for j, name in enumerate(HOOP_OUT):
        res["hoop." + name] = y_hoop[:, j]
    for j, name in enumerate(BUS_OUT):
        res["bus." + name] = y_bus[:, j]
    return res


def rotation(q):
    """Rotation matrices (n, 3, 3) of unit quaternions q = (w, x, y, z) (n, 4), B -> I."""
    w, x, y, z = q.T
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
        ],
        -2,
    )


def inertia_tensor(el):
    """(n, 3, 3) tensors from (n, 6) elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx."""
    xx, yy, zz, xy, yz, zx = el.T
    return np.stack([np.stack([xx, xy, zx], -1), np.stack([xy, yy, yz], -1), np.stack([zx, yz, zz], -1)], -2)


def col(res, prefix, name, n):
    return np.stack([res[f"{prefix}.{name}[{i}]"] for i in range(1, n + 1)], -1)


def total_momentum(res):
    """Total linear and angular momentum (n, 3) of bus + hoop, in I, about I's origin.

    Derivation: a point of the mechanism at rho (in B, relative to B's origin O, moving relative
    to B at rho') is at x = r_O + R rho in I, with velocity v_O + R (omega x rho + rho').
    Summing m v gives P_mech = R (m R^T v_O + omega x m c + p) with p = sum m rho'. Summing
    x x m v (plus the bodies' spin R_i I_i w_i) gives r_O x P_mech + R (m c x R^T v_O + I_O omega + h),
    where I_O omega collects every body's part from the base's rotation (points and spin) and h
    the part relative to B (about O): the mechanism's `angularMomentum` output."""
    R = rotation(col(res, "bus", "quaternion", 4))
    omega = col(res, "bus", "omega", 3)
    r_o = col(res, "bus", "attach.position", 3)
    v_o = col(res, "bus", "attach.velocity", 3)
    m = res["hoop.mass"][:, None]
    c = col(res, "hoop", "com", 3)
    i_o = inertia_tensor(col(res, "hoop", "inertia", 6))
    p = col(res, "hoop", "momentum", 3)
    h = col(res, "hoop", "angularMomentum", 3)
    v_o_b = np.einsum("nji,nj->ni", R, v_o)  # R^T v_O
    p_mech = np.einsum("nij,nj->ni", R, m * v_o_b + m * np.cross(omega, c) + p)
    h_mech = np.einsum("nij,nj->ni", R, h + np.einsum("nij,nj->ni", i_o, omega) + m * np.cross(c, v_o_b)) + np.cross(r_o, p_mech)
    return col(res, "bus", "momentum", 3) + p_mech, col(res, "bus", "angularMomentum", 3) + h_mech


def attitude_angle(res):
    """Rotation angle (rad) of the bus attitude from its start, 2 atan2(|q_xyz|, |q_w|)."""
    q = col(res, "bus", "quaternion", 4)
    return 2 * np.arctan2(np.linalg.norm(q[:, 1:], axis=1), np.abs(q[:, 0]))


def coupled_system(drive="spring", hoop_fmu=HOOP_FMU, bus_fmu=BUS_FMU, hoop_params=None, wiring="mean"):
    """The same system for an SSP file / an fmucontainer: every coupling input connected, by the
    `wiring` of a scheme ("mean", "effector" or "wrench"); the torque-driven hoop only (see cosim_files:
    fmpy's SSP runner feeds 0.0 to every connected input at the first step, and a motion-driven
    hoop refuses angle_in = 0)."""
    if drive != "spring":
        raise ValueError("the SSP / container system is the torque-driven (spring) one")
    if wiring not in ("mean", "effector", "wrench"):
        raise ValueError(f"wiring must be mean, effector or wrench, not {wiring!r}")
    params = {("hoop", "driveMode"): 1}
    for k, v in {**SPRING, **(hoop_params or {})}.items():
        params[("hoop", k)] = float(v)
    src, dst = wiring_ports(wiring)
    conns = [(("hoop", a), ("bus", b)) for a, b in zip(src, dst)]
    conns += [(("bus", a), ("hoop", b)) for a, b in zip(BUS_MOTION, BASE_IN)]
    outs = [("hoop", n) for n in HOOP_OUT if n not in src] + [("bus", n) for n in BUS_OUT if n not in BUS_MOTION]
    return System(
        name="attitude_coupling",
        components={"hoop": str(hoop_fmu), "bus": str(bus_fmu)},
        parameters=params,
        connections=conns,
        outputs=outs,
        order=["hoop", "bus"],
    )


def write_csv(path, res):
    names = list(res)
    data = np.stack([res[k] for k in names], -1)
    with open(path, "w") as f:
        f.write(",".join(names) + "\n")
        for row in data:
            f.write(",".join(repr(float(x)) for x in row) + "\n")


def plot(path, res, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = res["time"]
    q = col(res, "bus", "quaternion", 4)
    w = col(res, "bus", "omega", 3)
    tau = col(res, "hoop", "base.torque", 3)
    _, h_tot = total_momentum(res)
    fig, ax = plt.subplots(5, 1, figsize=(8, 13), sharex=True)
    ax[0].plot(t, np.degrees(res["hoop.angle"]))
    ax[0].set_ylabel("hoop θ (deg)")
    ax2 = ax[1]
    ax2.plot(t, np.degrees(attitude_angle(res)), "k", label="rotation angle (deg)")
    ax2.set_ylabel("bus attitude change (deg)")
    axq = ax2.twinx()
    for i, lab in enumerate("xyz", start=1):
        axq.plot(t, q[:, i], "--", lw=0.8, label=f"q_{lab}")
    axq.set_ylabel("quaternion vector part")
    ax2.legend(loc="upper left")
    axq.legend(loc="lower right")
    for i, lab in enumerate("xyz"):
        ax[2].plot(t, np.degrees(w[:, i]), label=f"ω_{lab}")
    ax[2].set_ylabel("bus rate (deg/s, B)")
    ax[2].legend()
    for i, lab in enumerate("xyz"):
        ax[3].plot(t, tau[:, i], label=f"τ_{lab}")
    ax[3].set_ylabel("interface torque on bus (N·m, B)")
    ax[3].legend()
    for i, lab in enumerate("xyz"):
        ax[4].plot(t, h_tot[:, i], label=f"H_{lab}")
    ax[4].plot(t, np.linalg.norm(h_tot, axis=1), "k", lw=0.8, label="|H|")
    ax[4].set_ylabel("total angular momentum (N·m·s, I)")
    ax[4].set_xlabel("time (s)")
    ax[4].legend()
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


# The hoop is latched once its angle is phi (the largest angle reached) to this much (rad).
LATCH_ANGLE_TOL = 1e-12


def summary(res, drive):
    _, h_tot = total_momentum(res)
    hn = np.linalg.norm(h_tot, axis=1)
    tau = np.linalg.norm(col(res, "hoop", "base.torque", 3), axis=1)
    lines = [
        f"{drive}: final hoop angle {math.degrees(res['hoop.angle'][-1]):.4f} deg, "
        f"final bus attitude change {math.degrees(attitude_angle(res)[-1]):.6f} deg, "
        f"final bus rate |omega| {np.linalg.norm(col(res, 'bus', 'omega', 3)[-1]):.3e} rad/s",
        f"{drive}: peak interface torque |base.torque| {tau.max():.4e} N*m at t = {res['time'][tau.argmax()]:.2f} s",
    ]
    if drive == "spring":
        t = res["time"]
        latched = np.nonzero(res["hoop.angle"] >= res["hoop.angle"].max() - LATCH_ANGLE_TOL)[0]
        k = latched[0] if len(latched) and res["hoop.angle"].max() > THETA1 else len(t)
        if k < len(t):
            early = t < t[k] - 1.0
            lines.append(
                f"{drive}: latched at t = {t[k]:.2f} s; max |H_total| {hn[early].max():.3e} N*m*s until 1 s before, "
                f"{hn[k - 1]:.3e} just before the latch (the final approach); momentum after the latch: "
                f"|H_total| {hn[-1]:.3e} N*m*s, bus rate |omega| {np.linalg.norm(col(res, 'bus', 'omega', 3)[-1]):.3e} rad/s"
            )
        else:
            lines.append(f"{drive}: max |H_total| {hn.max():.3e} N*m*s (not latched)")
    else:
        lines.append(f"{drive}: max |H_total| {hn.max():.3e} N*m*s")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--drive", choices=["spring", "cycloidal"], default="spring")
    parser.add_argument("--scheme", choices=list(SCHEMES), default=DEFAULT_SCHEME)
    parser.add_argument("--step", type=float, default=0.01, help="communication step (s), default 0.01")
    parser.add_argument("--stop", type=float, default=120.0, help="stop time (s), default 120")
    parser.add_argument("--out", default=str(ROOT / "out" / "coupling"))
    args = parser.parse_args()
    for f in (HOOP_FMU, BUS_FMU):
        if not f.exists():
            raise SystemExit(f"{f} missing: run `cargo xtask fmu` first")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    res = run_coupled(args.drive, h=args.step, stop=args.stop, scheme=args.scheme)
    wall = time.perf_counter() - t0
    stem = out / f"attitude_coupling_{args.drive}"
    p_tot, h_tot = total_momentum(res)
    res["H_total[1]"], res["H_total[2]"], res["H_total[3]"] = h_tot.T
    res["P_total[1]"], res["P_total[2]"], res["P_total[3]"] = p_tot.T
    res["bus.attitudeAngle"] = attitude_angle(res)
    write_csv(stem.with_suffix(".csv"), res)
    plot(
        stem.with_suffix(".png"),
        res,
        f"DoubleHoopTruss ({args.drive}) on SpacecraftBus, {args.scheme}, h = {args.step * 1e3:g} ms",
    )
    for line in summary(res, args.drive):
        print(line)
    print(f"{args.drive}: {len(res['time']) - 1} steps of {args.step} s in {wall:.2f} s wall")
    ssp = write_ssp(out / "attitude_coupling.ssp", coupled_system(), args.stop, args.step)
    print(f"wrote {stem}.{{csv,png}} and {ssp} (the spring system for fmpy.ssp.simulation.simulate_ssp)")


if __name__ == "__main__":
    main()
