"""Attitude coupling (issue 6, SPEC §4) through fmpy: the base ports of TripleSLE.fmu and
DoubleHoopTruss.fmu, SpacecraftBus.fmu, and the coupled system run three ways (the master
script examples/attitude_coupling.py, an SSP file run by fmpy's simulate_ssp, an fmucontainer
container FMU).

Run after `cargo xtask fmu`: `pytest tests/python/test_coupling.py -q -s` (-s shows the tables).
"""

import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import attitude_coupling as ac  # noqa: E402
import cosim_files  # noqa: E402

sys.path.insert(0, str(ROOT / "scripts"))
import latch_coupling  # noqa: E402

G = -9.81  # gravity (m/s², along −z) for the fixed-base identities of the triple-SLE

# Free-floating bus + hoop: the communication steps of the momentum table, and the least error
# ratio per halving accepted as first order (exactly 2 in the asymptotic range; 1.7 leaves room
# for the higher-order terms still visible at 40 ms).
MOMENTUM_STEPS = (0.04, 0.02, 0.01, 0.005)
FIRST_ORDER_MIN_RATIO = 1.7
# ... and the most: a ratio above 2.6 (order > 1.4) would mean the error is not the coupling's
# O(h) but something else shrinking faster (e.g. only the bus's RK4 error), i.e. the table
# would not be measuring what it says.
FIRST_ORDER_MAX_RATIO = 2.6


def fmu_file(ident):
    path = ROOT / "target" / "fmu" / f"{ident}.fmu"
    if not path.exists():
        pytest.fail(f"{path} missing: run `cargo xtask fmu` first")
    return path


def vec(name, n):
    return [f"{name}[{i}]" for i in range(1, n + 1)]


class Single:
    """One FMU instance alone (fixed base unless base inputs are set), stepped by hand."""

    def __init__(self, ident, integers=None, reals=None):
        path = fmu_file(ident)
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.var = {v.name: v for v in self.md.modelVariables}
        self.unzipdir = extract(str(path))
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=ident,
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        if integers:
            self.fmu.setInteger([self.vr[k] for k in integers], list(integers.values()))
        if reals:
            self.fmu.setReal([self.vr[k] for k in reals], [float(v) for v in reals.values()])
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def run(self, names, h, n, inputs=None):
        """Outputs `names` at t = 0, h, ..., n h (rows); `inputs(t)` -> {name: value} is set
        at the start of every step."""
        refs = [self.vr[k] for k in names]
        rows = [self.fmu.getReal(refs)]
        for k in range(n):
            t = k * h
            if inputs is not None:
                u = inputs(t)
                self.fmu.setReal([self.vr[x] for x in u], list(u.values()))
            self.fmu.doStep(t, h)
            rows.append(self.fmu.getReal(refs))
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzipdir, ignore_errors=True)
        return np.array(rows)


def columns(rows, names, prefix, n):
    return rows[:, [names.index(f"{prefix}[{i}]") for i in range(1, n + 1)]]


def central(x, h):
    """Central differences of rows x (n, k) sampled at step h: rows 1 .. n-2."""
    return (x[2:] - x[:-2]) / (2 * h)


# --- fixed-base identities (SPEC §4) -----------------------------------------------------------

# The torque-driven runs for the identities: triple-SLE with gravity and a constant torque from
# 0.3 rad at rest (1 s at 1 ms), the hoop by its spring before it latches (30 s at 50 ms).
FIXED_BASE_CASES = {
    "TripleSLE": dict(reals={"angle_start": 0.3, "speed_start": 0.0, "g[3]": G}, torque=2.0, h=1e-3, n=1000),
    "DoubleHoopTruss": dict(reals=ac.SPRING, torque=0.0, h=0.05, n=600),
}
# Central differences err by h²/6 · (third derivative): for the triple-SLE (h = 1 ms, rates
# ~3 rad/s, so a third derivative ~10 times the first) about 2e-6 of the scale; for the hoop
# (h = 50 ms, a slow deployment) less. Measured: 1.5e-6 (force) and 1.8e-6 (torque) for the
# triple-SLE, 2.6e-7 and 8.6e-7 for the hoop; the bounds leave a factor of about 3.
IDENTITY_TOL = {"TripleSLE": 5e-6, "DoubleHoopTruss": 3e-6}


def fixed_base_run(ident, names):
    case = FIXED_BASE_CASES[ident]
    s = Single(ident, {"driveMode": 1}, {**case["reals"], "torque_in": case["torque"]})
    gvec = np.array([s.var[f"g[{i}]"].start for i in (1, 2, 3)], dtype=float)
    if "g[3]" in case["reals"]:
        gvec[2] = case["reals"]["g[3]"]
    return s.run(names, case["h"], case["n"]), case["h"], gvec


@pytest.mark.parametrize("ident", ["TripleSLE", "DoubleHoopTruss"])
def test_fixed_base_wrench_is_gravity_minus_the_rate_of_momentum(ident):
    """base.force = mass g − dp/dt and base.torque = c × mass g − dL/dt (about B's origin), with
    dp/dt, dL/dt by central differences of the momentum outputs."""
    names = vec("base.force", 3) + vec("base.torque", 3) + ["mass"] + vec("com", 3) + vec("momentum", 3) + vec("angularMomentum", 3)
    rows, h, g = fixed_base_run(ident, names)
    force, torque = columns(rows, names, "base.force", 3), columns(rows, names, "base.torque", 3)
    m, c = rows[:, names.index("mass")], columns(rows, names, "com", 3)
    p, ang = columns(rows, names, "momentum", 3), columns(rows, names, "angularMomentum", 3)
    want_f = m[1:-1, None] * g - central(p, h)
    want_t = np.cross(c[1:-1], m[1:-1, None] * g) - central(ang, h)
    scale_f = max(np.abs(force).max(), 1e-300)
    scale_t = max(np.abs(torque).max(), 1e-300)
    err_f = np.abs(force[1:-1] - want_f).max() / scale_f
    err_t = np.abs(torque[1:-1] - want_t).max() / scale_t
    print(f"{ident}: |base.force| up to {scale_f:.4e} N, |base.torque| up to {scale_t:.4e} N*m; "
          f"relative residuals of the identities {err_f:.2e} (force), {err_t:.2e} (torque)")
    assert scale_f > 1e-6 and scale_t > 1e-6  # a wrench that is there to check
    assert err_f <= IDENTITY_TOL[ident] and err_t <= IDENTITY_TOL[ident]


# --- mass properties against direct sums over the bodies ----------------------------------------


def body_table(ident, s):
    """{body: (mass, diagonal body-frame central inertia)} of every body but the base, from the
    FMU's parameters (SPEC §1/§2 mass models; body frames: a link's or rod's z along its axis)."""
    p = {v.name: v.start for v in s.md.modelVariables if v.causality == "parameter"}
    bodies = sorted({v.name.split(".")[1] for v in s.md.modelVariables if v.name.startswith("body.")})
    table = {}
    if ident == "TripleSLE":
        length, b, hh, ml = 2 * float(p["l"]), float(p["b"]), float(p["h"]), float(p["m_link"])
        link = ml / 12 * np.array([length**2 + b**2, length**2 + hh**2, b**2 + hh**2])
        for name in bodies:
            if name == "hub0":
                continue
            table[name] = (float(p["m_hub"]), np.zeros(3)) if name.startswith("hub") else (ml, link)
        return table
    big_l, phi, lam = float(p["L"]), float(p["phi"]), float(p["lambda"])
    nsides = sum(1 for x in bodies if x.startswith("OT") and x[2:].isdigit())  # one top outer node per vertex
    rho = (1 - math.sin(math.pi / nsides)) / (1 + math.sin(math.pi / nsides))
    small_l = rho * big_l
    lengths = {
        "ISa": 2 * small_l, "ISb": 2 * small_l, "OSa": 2 * big_l, "OSb": 2 * big_l,
        "ITC": small_l * math.sin(phi / 2), "IBC": small_l * math.sin(phi / 2),
        "OTC": big_l * math.sin(phi / 2), "OBC": big_l * math.sin(phi / 2),
        "CSa": small_l + big_l, "CSb": small_l + big_l,
    }  # fmt: skip
    for name in bodies:
        if name == "OB0":
            continue
        kind = name[:3] if name[:3] in lengths else name.rstrip("0123456789")  # ISa0, IBC1_0 / IT1
        if kind in ("IT", "IB"):
            table[name] = (float(p["m_inner_node"]), np.zeros(3))
        elif kind in ("OT", "OB"):
            table[name] = (float(p["m_outer_node"]), np.zeros(3))
        else:
            ln = lengths[kind]
            mass = lam * ln
            table[name] = (mass, mass * ln * ln / 12 * np.array([1.0, 1.0, 0.0]))
    return table


def quat_matrix(q):
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


# Direct sums in floating point against the FMU's own accumulation: both sum ~200 terms of
# magnitude up to the total, so 1e-12 relative is rounding with a margin.
SUM_TOL = 1e-12


@pytest.mark.parametrize("ident", ["TripleSLE", "DoubleHoopTruss"])
def test_mass_properties_and_momenta_are_the_sums_over_the_bodies(ident):
    s = Single(ident, {"driveMode": 1}, FIXED_BASE_CASES[ident]["reals"])
    table = body_table(ident, s)
    body_names = [f"body.{b}.{q}" for b in table for q in vec("position", 3) + vec("orientation", 4) + vec("velocity", 3) + vec("omega", 3)]
    props = ["mass"] + vec("com", 3) + vec("inertia", 6) + vec("momentum", 3) + vec("angularMomentum", 3)
    names = props + body_names
    rows = s.run(names, 0.5 if ident == "DoubleHoopTruss" else 0.05, 4)
    for row in rows[1:]:  # moving
        val = dict(zip(names, row))
        m_tot, first, inertia, p, ang = 0.0, np.zeros(3), np.zeros((3, 3)), np.zeros(3), np.zeros(3)
        for b, (m, ib) in table.items():
            x = np.array([val[f"body.{b}.position[{i}]"] for i in (1, 2, 3)])
            v = np.array([val[f"body.{b}.velocity[{i}]"] for i in (1, 2, 3)])
            w = np.array([val[f"body.{b}.omega[{i}]"] for i in (1, 2, 3)])
            r = quat_matrix([val[f"body.{b}.orientation[{i}]"] for i in (1, 2, 3, 4)])
            ic = r @ np.diag(ib) @ r.T
            m_tot += m
            first += m * x
            inertia += m * (x @ x * np.eye(3) - np.outer(x, x)) + ic
            p += m * v
            ang += m * np.cross(x, v) + ic @ w
        el = [inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[1, 2], inertia[2, 0]]
        got_el = [val[f"inertia[{i}]"] for i in range(1, 7)]
        scale_i = np.abs(el).max()
        assert abs(val["mass"] - m_tot) <= SUM_TOL * m_tot
        assert np.abs(np.array([val[f"com[{i}]"] for i in (1, 2, 3)]) - first / m_tot).max() <= SUM_TOL * (1 + np.abs(first / m_tot).max())
        assert np.abs(np.array(got_el) - el).max() <= SUM_TOL * scale_i
        assert np.abs(np.array([val[f"momentum[{i}]"] for i in (1, 2, 3)]) - p).max() <= SUM_TOL * (1e-300 + np.abs(p).max())
        assert np.abs(np.array([val[f"angularMomentum[{i}]"] for i in (1, 2, 3)]) - ang).max() <= SUM_TOL * (1e-300 + np.abs(ang).max())
        assert np.abs(p).max() > 0 and np.abs(ang).max() > 0  # moving: the sums are not of zeros


# Central differences of com and inertia (h²/6 · third derivative, as above) against their rate
# outputs. Measured: 1.6e-6 (comRate) and 1.2e-6 (inertiaRate) for the triple-SLE, 1.8e-7 and
# 1.4e-6 for the hoop; the bounds leave a factor of about 3.
RATE_TOL = {"TripleSLE": 5e-6, "DoubleHoopTruss": 5e-6}


@pytest.mark.parametrize("ident", ["TripleSLE", "DoubleHoopTruss"])
def test_com_and_inertia_rates_are_the_derivatives_of_com_and_inertia(ident):
    names = ["mass"] + vec("com", 3) + vec("comRate", 3) + vec("inertia", 6) + vec("inertiaRate", 6) + vec("momentum", 3)
    rows, h, _ = fixed_base_run(ident, names)
    for q, dq, n in (("com", "comRate", 3), ("inertia", "inertiaRate", 6)):
        x, dx = columns(rows, names, q, n), columns(rows, names, dq, n)
        scale = np.abs(dx).max()
        err = np.abs(dx[1:-1] - central(x, h)).max() / scale
        print(f"{ident}: {dq} vs central differences of {q}: relative {err:.2e} (scale {scale:.3e})")
        assert scale > 0 and err <= RATE_TOL[ident]
    # comRate = momentum / mass (p = m ċ), to rounding.
    m = rows[:, names.index("mass")][:, None]
    assert np.allclose(columns(rows, names, "comRate", 3) * m, columns(rows, names, "momentum", 3), rtol=1e-12, atol=1e-15)


# --- zero base inputs are the fixed base, bit for bit -------------------------------------------

ZERO_BASE = {k: 0.0 for k in vec("base.omega", 3) + vec("base.alpha", 3) + vec("base.accel", 3)}


@pytest.mark.parametrize("ident", ["TripleSLE", "DoubleHoopTruss"])
@pytest.mark.parametrize("mode", [0, 1])
def test_zero_base_inputs_reproduce_the_fixed_base_run_bit_for_bit(ident, mode):
    """The same run with the base inputs never touched (start 0) and set to 0.0 before every step:
    every Real output identical to the bit; and in motion mode both equal the committed golden
    trajectory of the fixed-base FMU (tests/golden/<id>_default.csv, from before the ports)."""
    md = read_model_description(str(fmu_file(ident)))
    outs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    h = 0.01 if ident == "TripleSLE" else 1.0
    n = 200 if ident == "TripleSLE" else 120
    if mode == 0:
        with open(ROOT / "tests" / "golden" / f"{ident}_default.csv") as f:
            f.readline()  # start values: none in the default run
            header = f.readline().strip().split(",")
            golden = np.array([[float(x) for x in line.split(",")] for line in f])
        # the step from t_k = k h takes row k's inputs (the scenario at t_k; tests/golden/README.md)
        motion = lambda t: {k: golden[int(round(t / h)), header.index(k)] for k in ("angle_in", "speed_in", "accel_in")}  # noqa: E731
        reals = {}
    else:
        motion = None
        reals = {"angle_start": 0.3, "torque_in": 2.0, "g[3]": G} if ident == "TripleSLE" else ac.SPRING
        n = 100 if ident == "TripleSLE" else 60
        h = 0.01 if ident == "TripleSLE" else 0.5

    def with_zero(t):
        u = dict(ZERO_BASE)
        if motion:
            u.update(motion(t))
        return u

    untouched = Single(ident, {"driveMode": mode}, reals).run(outs, h, n, motion)
    zeroed = Single(ident, {"driveMode": mode}, reals).run(outs, h, n, with_zero)
    assert untouched.tobytes() == zeroed.tobytes()
    if mode == 0:
        cols = [c for c in header if c in outs]
        assert len(cols) >= 30  # the hoop's golden holds the drive outputs and some bodies
        worst = max(float(np.abs(untouched[:, outs.index(c)] - golden[:, header.index(c)]).max()) for c in cols)
        print(f"{ident}: {len(cols)} outputs against the fixed-base golden: largest difference {worst:.1e}")
        # SPEC's check values support 1e-9 (the goldens' tolerance in test_fmu.py, for another libm)
        for c in cols:
            want = golden[:, header.index(c)]
            assert np.all(np.abs(untouched[:, outs.index(c)] - want) <= 1e-9 * (1 + np.abs(want))), c


# --- the bus ------------------------------------------------------------------------------------


def test_bus_angular_momentum_output_is_about_the_inertial_origin():
    """bus.angularMomentum = R I_c ω + r_c × m v_c (in I, about I's origin) while a constant
    force and torque act off the centre of mass and the bus spins."""
    s = Single("SpacecraftBus", None, {"omega_start[1]": 0.02, "omega_start[3]": -0.01})
    names = vec("quaternion", 4) + vec("omega", 3) + vec("position", 3) + vec("velocity", 3) + vec("momentum", 3) + vec("angularMomentum", 3)
    par = {v.name: float(v.start) for v in s.md.modelVariables if v.causality == "parameter" and v.type == "Real"}
    mass = par["mass"]
    ic = ac.inertia_tensor(np.array([[par[f"inertia[{i}]"] for i in range(1, 7)]]))[0]
    rows = s.run(names, 0.1, 100, lambda t: {"force[1]": 5.0, "force[2]": -2.0, "torque[3]": 1.5})
    for row in rows[1:]:
        val = dict(zip(names, row))
        r = quat_matrix([val[f"quaternion[{i}]"] for i in (1, 2, 3, 4)])
        w = np.array([val[f"omega[{i}]"] for i in (1, 2, 3)])
        x = np.array([val[f"position[{i}]"] for i in (1, 2, 3)])
        v = np.array([val[f"velocity[{i}]"] for i in (1, 2, 3)])
        want = r @ ic @ w + mass * np.cross(x, v)
        got = np.array([val[f"angularMomentum[{i}]"] for i in (1, 2, 3)])
        assert np.abs(got - want).max() <= 1e-12 * np.abs(want).max()
        assert np.allclose([val[f"momentum[{i}]"] for i in (1, 2, 3)], mass * v, rtol=1e-13, atol=0)
    assert np.abs(rows[-1, names.index("position[1]")]) > 1e-3  # it moved


# --- the total-momentum formula of TEAM.md (used by the example and the tests below) -------------


def test_total_momentum_formula_is_the_direct_sum_over_moving_bodies_on_a_moving_base():
    """ac.total_momentum against Σ m x × v + R_i I_i w_i summed in I, for random rigid bodies
    (mass, spin inertia, relative motion) on a translating, rotating base."""
    rng = np.random.default_rng(6)
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    rot = quat_matrix(q)
    w, r_o, v_o = rng.normal(size=3), rng.normal(size=3), rng.normal(size=3)
    m = rng.uniform(1, 2, size=5)
    rho, rho_dot, w_rel = rng.normal(size=(5, 3)), rng.normal(size=(5, 3)), rng.normal(size=(5, 3))
    spin = [(lambda a: a @ a.T)(rng.normal(size=(3, 3))) for _ in m]  # central inertias in B
    mass, com = m.sum(), (m[:, None] * rho).sum(0) / m.sum()
    i_o = sum(mi * (r @ r * np.eye(3) - np.outer(r, r)) + ic for mi, r, ic in zip(m, rho, spin))
    p = (m[:, None] * rho_dot).sum(0)
    h = sum(mi * np.cross(r, rd) + ic @ wr for mi, r, rd, ic, wr in zip(m, rho, rho_dot, spin, w_rel))
    x = r_o + rho @ rot.T
    v = v_o + (np.cross(w, rho) + rho_dot) @ rot.T
    p_direct = (m[:, None] * v).sum(0)
    h_direct = sum(mi * np.cross(xi, vi) + rot @ ic @ (w + wr) for mi, xi, vi, ic, wr in zip(m, x, v, spin, w_rel))
    res = {"hoop.mass": np.array([mass])}
    for name, value in [("bus.quaternion", q), ("bus.omega", w), ("bus.attach.position", r_o), ("bus.attach.velocity", v_o),
                        ("hoop.com", com), ("hoop.momentum", p), ("hoop.angularMomentum", h),
                        ("hoop.inertia", [i_o[0, 0], i_o[1, 1], i_o[2, 2], i_o[0, 1], i_o[1, 2], i_o[2, 0]]),
                        ("bus.momentum", np.zeros(3)), ("bus.angularMomentum", np.zeros(3))]:  # fmt: skip
        for i, x_i in enumerate(value, start=1):
            res[f"{name}[{i}]"] = np.array([x_i])
    p_tot, h_tot = ac.total_momentum(res)
    # 1e-13: rounding of sums of O(10) terms of magnitude O(10)
    assert np.abs(p_tot[0] - p_direct).max() <= 1e-13 * np.abs(p_direct).max() * 10
    assert np.abs(h_tot[0] - h_direct).max() <= 1e-13 * np.abs(h_direct).max() * 10


# --- free-floating bus + hoop: momentum ---------------------------------------------------------


@pytest.mark.parametrize("scheme", ["effector-gauss-seidel", "effector-jacobi", "mean-jacobi"])
@pytest.mark.parametrize("drive, stop", [("cycloidal", 120.0), ("spring", 40.0)])
def test_free_floating_total_angular_momentum_stays_zero_at_first_order(drive, stop, scheme):
    """Bus + hoop (motion-driven by the cycloidal profile, rest to rest in 120 s; or torque-driven
    by its spring, the first 40 s, theta 10° -> 64°, before the fast final approach and the latch
    at 54 s); g = 0; no external load; at rest at t = 0: total angular and linear momentum stay 0
    up to the explicit coupling's O(h), i.e. the worst |H_total| halves with the communication
    step. Both effector schemes (the default, Gauss-Seidel, and Jacobi, what the SSP runner
    does: the bus integrates the hoop's rigid inertia; plain wrench-wiring coupling diverges past
    theta ~ 70°)."""
    rows = []
    for h in MOMENTUM_STEPS:
        res = ac.run_coupled(drive, h=h, stop=stop, scheme=scheme)
        p_tot, h_tot = ac.total_momentum(res)
        h_mech = np.linalg.norm(ac.col(res, "hoop", "angularMomentum", 3), axis=1).max()
        rows.append((h, np.linalg.norm(h_tot, axis=1).max(), np.linalg.norm(p_tot, axis=1).max(), h_mech, math.degrees(ac.attitude_angle(res)[-1])))
    print(f"\nfree-floating bus + hoop ({drive}), {scheme} scheme, {stop:g} s:")
    print(f"{'h (ms)':>7} {'max|H_total| (N m s)':>21} {'ratio':>6} {'order':>6} {'max|P_total| (N s)':>19} {'ratio':>6} {'max|h_mech|':>12} {'attitude (deg)':>15}")
    for k, (h, eh, ep, hm, att) in enumerate(rows):
        if k:
            r_h, r_p = rows[k - 1][1] / eh, rows[k - 1][2] / ep
            print(f"{h * 1e3:7.0f} {eh:21.3e} {r_h:6.2f} {math.log2(r_h):6.2f} {ep:19.3e} {r_p:6.2f} {hm:12.4e} {att:15.6f}")
        else:
            print(f"{h * 1e3:7.0f} {eh:21.3e} {'':>6} {'':>6} {ep:19.3e} {'':>6} {hm:12.4e} {att:15.6f}")
    for k in range(1, len(rows)):
        ratio = rows[k - 1][1] / rows[k][1]
        assert FIRST_ORDER_MIN_RATIO <= ratio <= FIRST_ORDER_MAX_RATIO, (rows[k - 1][0], rows[k][0], ratio)
    # the error is small against the momentum that is being exchanged
    assert rows[-1][1] <= 1e-2 * rows[-1][3]


# Issue 12: the mean wiring (the hoop's step means of its bias wrench and mass properties to the
# bus), Gauss-Seidel: second order over the whole run, the spring deployment's latch included.
# Measured (|H_total|, N·m·s, at 40/20/10/5 ms; see scripts/latch_coupling.py for the full table):
MEAN_TABLE_STOP = {"cycloidal": 120.0, "spring": 56.0}
SECOND_ORDER_MIN_RATIO = 3.2
SECOND_ORDER_MAX_RATIO = 4.8
# After the latch (the spring run's end, 1.5 s after it, bus + hoop one rigid body): |H_total| at
# 10 ms (the bound) and the bus's rate, which momentum conservation says is 0.
AFTER_LATCH_H_MAX = 1e-3


@pytest.mark.parametrize("drive", ["cycloidal", "spring"])
def test_free_floating_mean_wiring_is_second_order_and_delivers_the_latch(drive):
    """The default scheme (mean wiring, Gauss-Seidel) over the whole cycloidal deployment and the
    whole spring deployment with its latch at 54.45 s: the worst |H_total| and |P_total| over the
    run fall at second order, and after the latch |H_total| and the bus's rate go to 0 with h
    (the sampled wiring of issue 6 leaves 0.139 N·m·s and 6.6e-5 rad/s as h -> 0)."""
    stop = MEAN_TABLE_STOP[drive]
    rows = latch_coupling.table(drive, "mean-gauss-seidel", list(MOMENTUM_STEPS), stop)
    for k in range(1, len(rows)):
        for key in ("worst_h", "worst_p"):
            ratio = rows[k - 1][key] / rows[k][key]
            assert SECOND_ORDER_MIN_RATIO <= ratio <= SECOND_ORDER_MAX_RATIO, (key, MOMENTUM_STEPS[k], ratio)
    if drive == "spring":
        assert all(r["t_latch"] is not None for r in rows)
        at_10ms = rows[MOMENTUM_STEPS.index(0.01)]
        assert at_10ms["end_h"] <= AFTER_LATCH_H_MAX and at_10ms["after_h"] <= AFTER_LATCH_H_MAX
        for k in range(1, len(rows)):
            assert rows[k]["end_h"] < 0.5 * rows[k - 1]["end_h"] and rows[k]["omega_end"] < 0.5 * rows[k - 1]["omega_end"]


def run_or_diverge(*args, **kw):
    """run_coupled, or None if a non-finite value reached an FMU input (fmpy raises: diverged)."""
    from fmpy.fmi1 import FMICallException

    try:
        return ac.run_coupled(*args, **kw)
    except FMICallException:
        return None


def worst_alpha(res):
    return math.inf if res is None else float(np.nanmax(np.abs(ac.col(res, "bus", "alpha", 3))))


# A light bus (50 kg, inertia diag(20, 20, 15) kg·m² about its centre of mass, the hoop 1 m
# above it): the hoop's rigid inertia about the attachment point already at its start (60 kg,
# I_zz 29 kg·m² about OB_0 at theta = 10°) is above the bus's (15 kg·m² about z), so the plain
# wrench-wiring loop's gain is above 1 from the first step. 3 s at 10 ms.
LIGHT_BUS = {"mass": 50.0, "inertia[1]": 20.0, "inertia[2]": 20.0, "inertia[3]": 15.0}
LIGHT_STOP = 3.0
# The effector run's worst |H_total| against the largest relative angular momentum of the hoop
# (the momentum being exchanged), i.e. the O(h) coupling error over these 3 s. Measured at
# 10 ms: effector-jacobi 3.4e-3 (spring), 2.0e-2 (cycloidal: the profile starts from rest, so
# the exchanged momentum is small and the first steps' O(h) weighs more); effector-gauss-seidel
# 5.8e-5 and 6.6e-3. The bounds leave a factor of about 3 over the larger.
LIGHT_H_REL_TOL = {"spring": 1e-2, "cycloidal": 6e-2}


@pytest.mark.parametrize("drive", ["spring", "cycloidal"])
def test_wrench_wiring_jacobi_diverges_on_a_light_bus_and_the_effector_wiring_does_not(drive):
    """Plain wrench-wiring Jacobi (and Gauss-Seidel) coupling on the light bus: the base
    accelerations and the wrench feed each other with a gain above 1 and blow up within the 3 s
    (a NaN reaches an input, or |alpha| grows past 1 rad/s²). The effector wiring (the bus
    integrates the hoop's rigid inertia, the hoop's bias wrench is the rest) over the same run:
    finite, the out-of-plane channels at rounding level, total angular momentum conserved to the
    coupling's O(h)."""
    full = {s: worst_alpha(run_or_diverge(drive, h=0.01, stop=LIGHT_STOP, scheme=s, bus_params=LIGHT_BUS)) for s in ("jacobi", "gauss-seidel")}
    print(f"\n{drive} on a light bus, {LIGHT_STOP:g} s at 10 ms: max |bus alpha| wrench-wiring jacobi {full['jacobi']:.3e}, "
          f"gauss-seidel {full['gauss-seidel']:.3e} rad/s²")
    assert full["jacobi"] > 1.0 and full["gauss-seidel"] > 1.0  # rad/s²: diverged
    for scheme in ("effector-jacobi", "effector-gauss-seidel"):
        eff = ac.run_coupled(drive, h=0.01, stop=LIGHT_STOP, scheme=scheme, bus_params=LIGHT_BUS)
        alpha = ac.col(eff, "bus", "alpha", 3)
        _, h_tot = ac.total_momentum(eff)
        h_mech = np.linalg.norm(ac.col(eff, "hoop", "angularMomentum", 3), axis=1).max()
        rel = np.linalg.norm(h_tot, axis=1).max() / h_mech
        print(f"  {scheme}: max |bus alpha| {np.abs(alpha).max():.3e} rad/s² (out of plane {np.abs(alpha[:, [0, 2]]).max():.1e}), "
              f"max |H_total| / max |h_mech| {rel:.2e}")
        assert np.isfinite(alpha).all() and np.abs(alpha).max() < 1e-2  # the deployment's own
        assert np.abs(alpha[:, [0, 2]]).max() < 1e-12 * max(1.0, np.abs(alpha).max())  # rounding
        assert rel <= LIGHT_H_REL_TOL[drive]


def test_plain_explicit_coupling_diverges_past_the_added_mass_limit_and_the_default_scheme_does_not():
    """README's warning: with the default bus, plain Gauss-Seidel coupling of the spring
    deployment diverges once the hoop is past theta ~ 70° (the out-of-plane channels, started by
    rounding, grow by ~1.2 per step and end in a non-finite input); the default scheme (effector
    wiring, Gauss-Seidel) keeps them at rounding level over the same time."""
    worst = worst_alpha(run_or_diverge("spring", h=0.01, stop=44.0, scheme="gauss-seidel"))
    ok = ac.run_coupled("spring", h=0.01, stop=44.0)
    alpha = ac.col(ok, "bus", "alpha", 3)
    print(f"\nspring, 44 s at 10 ms: wrench-wiring Gauss-Seidel max |bus alpha| {worst:.3e}; {ac.DEFAULT_SCHEME} "
          f"{np.abs(alpha).max():.3e} rad/s² (out of plane: {np.abs(alpha[:, [0, 2]]).max():.1e})")
    assert worst > 1.0  # rad/s²: diverged (the deployment's own is ~1e-4)
    assert np.abs(alpha).max() < 1e-3 and np.abs(alpha[:, [0, 2]]).max() < 1e-9


# --- the same system as SSP and as a container ---------------------------------------------------

# The torque-driven (spring) system with the effector wiring over the whole deployment (it
# latches at 54.45 s; 12 000 steps at 10 ms): fmpy's SSP runner and fmucontainer do plain
# Jacobi / Gauss-Seidel, which the effector wiring makes stable.
SSP_STOP = 120.0
SSP_STEP = 0.01
# Compared: the hoop's angle, the bus's attitude and rate, the bias torque the bus receives
# (each group of components against the group's largest magnitude).
COMPARED = {
    "hoop.angle": ["hoop.angle"],
    "bus.quaternion": vec("bus.quaternion", 4),
    "bus.omega": vec("bus.omega", 3),
    "hoop.base.biasTorque": vec("hoop.base.biasTorque", 3),
}
# The same scheme and inputs in another host: fmucontainer reproduces the master bit for bit;
# simulate_ssp differs only by the rounding of its time sum (t += h, where the master takes k h),
# which moves the torque-driven hoop's communication points by up to ~1e-12 s over 12 000 steps.
# Measured over the 120 s: 7.8e-14 of the scale (angle), 1.8e-12 (attitude), 1.3e-11 (rate),
# 5.1e-11 (bias torque: its peak, 83 N·m in the last 10 ms before the latch, where it changes
# fastest). 5e-10 leaves a factor of 10 over the largest.
SAME_SCHEME_TOL = 5e-10


def compare_groups(label, got_of, runs):
    """Print, per group, the largest difference of `got_of(name)` (rows aligned with the
    master's rows 1..n) to each master run in `runs` ({label: result}); returns the relative
    differences {run label: worst over groups}."""
    worst = dict.fromkeys(runs, 0.0)
    print(f"\n{label}, {SSP_STOP:g} s at {SSP_STEP * 1e3:g} ms:  largest |difference| / scale")
    for group, names in COMPARED.items():
        cells = []
        for run_label, res in runs.items():
            n = len(got_of(names[0]))
            scale = max(np.abs(res[x][1 : n + 1]).max() for x in names)
            d = max(np.abs(got_of(x) - res[x][1 : n + 1]).max() for x in names) / scale
            worst[run_label] = max(worst[run_label], d)
            cells.append(f"vs {run_label} {d:9.2e}")
        print(f"  {group:22} " + "   ".join(cells))
    return worst


@pytest.fixture(scope="module")
def spring_runs():
    """The master's spring runs (mean wiring) in the variants the hosts below reproduce."""
    run = lambda scheme, first: ac.run_coupled("spring", h=SSP_STEP, stop=SSP_STOP, scheme=scheme, first_inputs=first)  # noqa: E731
    return {
        "jacobi, zero first inputs": run("mean-jacobi", "zero"),
        "jacobi, initialized": run("mean-jacobi", "initialized"),
        "gauss-seidel, initialized": run("mean-gauss-seidel", "initialized"),
    }


def test_ssp_run_by_simulate_ssp_matches_the_master_script(tmp_path, spring_runs):
    """fmpy's simulate_ssp steps all FMUs from the previous step's outputs (Jacobi) and starts
    every connected input at 0.0: the master's effector-Jacobi run with zero first inputs, to the
    rounding of its time sum. Against the master's Gauss-Seidel run it differs at O(h)."""
    from fmpy.ssp.simulation import simulate_ssp

    system = ac.coupled_system(hoop_fmu=fmu_file("DoubleHoopTruss"), bus_fmu=fmu_file("SpacecraftBus"))
    ssp = cosim_files.write_ssp(tmp_path / "attitude_coupling.ssp", system, SSP_STOP, SSP_STEP)
    r = simulate_ssp(str(ssp), stop_time=SSP_STOP, step_size=SSP_STEP, parameter_set=cosim_files.ssp_parameter_set(ssp))
    n = int(round(SSP_STOP / SSP_STEP))
    assert len(r) in (n, n + 1)  # fmpy's time sum may take one more step
    r = r[:n]  # row k is labelled t_k but holds the outputs at t_(k+1) = the master's row k + 1
    assert r["hoop.angle"][-1] == spring_runs["jacobi, zero first inputs"]["hoop.angle"][-1]  # latched at phi in both
    worst = compare_groups("simulate_ssp", lambda x: r[x], spring_runs)
    assert worst["jacobi, zero first inputs"] <= SAME_SCHEME_TOL
    assert worst["gauss-seidel, initialized"] > 1e3 * SAME_SCHEME_TOL  # the comparison tells schemes apart


@pytest.mark.parametrize("sequential", [False, True])
def test_container_fmu_matches_the_master_script(tmp_path, sequential, spring_runs):
    """fmucontainer's container of the same system, run by fmpy's simulate_fmu: its default mode
    is Jacobi, `sequential` Gauss-Seidel in the configuration's order (hoop, bus); it initializes
    the FMUs in that order with the links passed, so the bus starts with the hoop's outputs at
    t = 0 on its inputs."""
    import shutil

    for ident in ("DoubleHoopTruss", "SpacecraftBus"):
        shutil.copy(fmu_file(ident), tmp_path / f"{ident}.fmu")
    system = ac.coupled_system(hoop_fmu=tmp_path / "DoubleHoopTruss.fmu", bus_fmu=tmp_path / "SpacecraftBus.fmu")
    container = cosim_files.build_container(system, tmp_path / "coupled.fmu", SSP_STEP, sequential)
    outs = sorted({x for names in COMPARED.values() for x in names})
    r = simulate_fmu(str(container), stop_time=SSP_STOP, step_size=SSP_STEP, output_interval=SSP_STEP, output=outs)
    n = int(round(SSP_STOP / SSP_STEP))
    assert len(r) >= n + 1
    worst = compare_groups(f"container ({'sequential' if sequential else 'default, parallel'} mode)", lambda x: r[x][1 : n + 1], spring_runs)
    same = "gauss-seidel, initialized" if sequential else "jacobi, initialized"
    other = "jacobi, initialized" if sequential else "gauss-seidel, initialized"
    assert worst[same] <= SAME_SCHEME_TOL
    assert worst[other] > 1e3 * SAME_SCHEME_TOL


# --- the example ----------------------------------------------------------------------------------


def test_example_attitude_coupling_runs_and_writes_its_plots(tmp_path):
    script = ROOT / "examples" / "attitude_coupling.py"
    for drive in ("spring", "cycloidal"):
        r = subprocess.run([sys.executable, str(script), "--drive", drive, "--out", str(tmp_path)], capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stdout + r.stderr
        print(r.stdout)
        assert "peak interface torque" in r.stdout and "max |H_total|" in r.stdout
        for ext in ("csv", "png"):
            assert (tmp_path / f"attitude_coupling_{drive}.{ext}").stat().st_size > 1000
    assert (tmp_path / "attitude_coupling.ssp").exists()
