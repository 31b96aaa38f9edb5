"""SpacecraftBus.fmu through fmpy (an independent FMI 2.0 importer).

Run after `cargo xtask fmu` (the xtask test does it first): `pytest tests/python -q -k bus`.
The analytic answers: a constant torque tau about the principal axis x of a bus at rest gives
omega_x = tau / I_xx * t and a rotation angle tau / (2 I_xx) * t^2 about x; RK4 is exact for the
first, and its error on the second (~ (omega h)^5 per 1 ms substep) is far below rounding.
"""

import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
IDENT = "SpacecraftBus"
# RK4 exact for omega (constant right-hand side), only the rounding of a thousand substeps.
EXACT_TOL = 1e-12
# The rotation angle: RK4's error far below rounding; 1e-12 rad.
ANGLE_TOL = 1e-12


@pytest.fixture(scope="module")
def fmu_path():
    path = ROOT / "target" / "fmu" / f"{IDENT}.fmu"
    if not path.exists():
        pytest.fail(f"{path} missing: run `cargo xtask fmu` first")
    return str(path)


@pytest.fixture(scope="module")
def md(fmu_path):
    return read_model_description(fmu_path)


@pytest.fixture(scope="module")
def unzipdir(fmu_path, tmp_path_factory):
    return extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp(IDENT)))


def test_validate_fmu_reports_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_fmutool_check(fmu_path):
    tool = Path(sys.executable).parent / "fmutool"
    r = subprocess.run([str(tool), "-input", fmu_path, "-check"], capture_output=True, text=True, timeout=120)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "compliant with FMI-2.0" in out and "No semantic error" in out, out


def test_zip_holds_the_committed_description(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = z.namelist()
        assert names == sorted(names)
        # the win64 DLL is there when the Windows toolchain is (tests/windows checks it)
        assert set(names) - {f"binaries/win64/{IDENT}.dll"} == {
            "modelDescription.xml",
            f"binaries/linux64/{IDENT}.so",
            "documentation/index.html",
            "model.png",
            "resources/model.toml",
        }
        assert z.read("resources/model.toml").decode().endswith(f'model = "{IDENT}"\n')
        assert z.read("modelDescription.xml").decode() == (ROOT / "modelDescription" / f"{IDENT}.xml").read_text()


def test_the_contract_variables(md):
    v = {x.name: x for x in md.modelVariables}
    assert float(v["mass"].start) == 1000.0
    assert [float(v[f"inertia[{i}]"].start) for i in range(1, 7)] == [800.0, 900.0, 600.0, 0.0, 0.0, 0.0]
    assert [float(v[f"attach[{i}]"].start) for i in range(1, 4)] == [0.0, 0.0, 1.0]
    for g, unit in [("force", "N"), ("torque", "N.m")]:
        for i in range(1, 4):
            assert v[f"{g}[{i}]"].causality == "input" and v[f"{g}[{i}]"].unit == unit
    for name, unit in [("omega", "rad/s"), ("alpha", "rad/s2"), ("accel", "m/s2"), ("attach.velocity", "m/s")]:
        assert v[f"{name}[1]"].causality == "output" and v[f"{name}[1]"].unit == unit
    assert v["quaternion[4]"].causality == "output"
    assert v["kineticEnergy"].unit == "J"
    assert md.coSimulation.modelIdentifier == IDENT


def test_default_experiment_stays_at_rest(fmu_path, md):
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    r = simulate_fmu(fmu_path, fmi_type="CoSimulation", output=outputs)
    assert r["time"][0] == 0.0 and abs(r["time"][-1] - 10.0) < 1e-12
    assert len(r) == 1001
    for name in outputs:
        want = 1.0 if name in ("quaternion[1]", "attach.position[3]") else 0.0
        assert np.all(r[name] == want), name


def test_a_torque_step_matches_the_analytic_answer(fmu_path):
    tau, ixx = 10.0, 800.0
    # A step at t_on between two output points: fmpy makes t_on a communication point of its
    # own (a repeated time is a discontinuity) and sets the value after it there, so the
    # torque acts from t_on, held over each step.
    t_on = 1.005
    sig = np.zeros(4, dtype=[("time", np.float64), ("torque[1]", np.float64)])
    sig["time"] = [0.0, 1.005, 1.005, 10.0]
    sig["torque[1]"] = [0.0, 0.0, tau, tau]
    r = simulate_fmu(
        fmu_path,
        fmi_type="CoSimulation",
        input=sig,
        stop_time=3.0,
        output_interval=0.01,
        output=["omega[1]", "omega[2]", "omega[3]", "alpha[1]", "quaternion[1]", "quaternion[2]"],
    )
    time = r["time"]
    a = tau / ixx
    on = np.clip(time - t_on, 0.0, None)
    assert np.allclose(r["omega[1]"], a * on, rtol=0, atol=EXACT_TOL), np.max(np.abs(r["omega[1]"] - a * on))
    assert np.all(r["omega[2]"] == 0.0) and np.all(r["omega[3]"] == 0.0)
    # alpha at t is under the input held over the step that ended at t.
    after = time > t_on + 1e-9
    assert np.allclose(r["alpha[1]"][after], a, rtol=1e-15, atol=0)
    assert np.all(r["alpha[1]"][~after] == 0.0)
    theta = 2.0 * np.arctan2(r["quaternion[2]"], r["quaternion[1]"])
    assert np.allclose(theta, 0.5 * a * on**2, rtol=0, atol=ANGLE_TOL), np.max(np.abs(theta - 0.5 * a * on**2))
    assert theta[-1] > 0.02  # not vacuous: 0.5 * 0.0125 * 1.99^2 = 0.0248 rad at 3 s


def test_fmu_state_and_reset_through_fmpy(md, unzipdir):
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output"]

    def run(fmu, k0, n):
        res = []
        for k in range(k0, k0 + n):
            fmu.setReal([vr["torque[2]"], vr["force[1]"]], [np.sin(0.1 * k), 3.0])
            fmu.doStep(k * 0.01, 0.01)
            res.extend(fmu.getReal(outs))
        return np.array(res)

    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=IDENT, instanceName="state")
    fmu.instantiate()
    fmu.setReal([vr["omega_start[3]"]], [0.2])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    run(fmu, 0, 30)
    state = fmu.getFMUstate()
    blob = fmu.serializeFMUstate(state)
    expected = run(fmu, 30, 30)
    fmu.setFMUstate(state)
    assert np.array_equal(run(fmu, 30, 30), expected)
    fmu.freeFMUstate(state)
    fmu.reset()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    assert fmu.getReal([vr["omega[3]"]]) == [0.0]
    fmu.freeInstance()
    fresh = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=IDENT, instanceName="fresh")
    fresh.instantiate()
    st = fresh.deSerializeFMUstate(blob)
    fresh.setFMUstate(st)
    fresh.freeFMUstate(st)
    assert np.array_equal(run(fresh, 30, 30), expected)
    fresh.freeInstance()


def test_a_nan_input_is_an_error_and_changes_nothing(md, unzipdir):
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=IDENT, instanceName="nan")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.setReal([vr["torque[1]"]], [1.0])
    fmu.doStep(0.0, 0.1)
    before = fmu.getReal([vr["omega[1]"], vr["torque[1]"]])
    for x in [float("nan"), float("inf")]:
        with pytest.raises(Exception) as e:
            fmu.setReal([vr["torque[1]"]], [x])
        assert getattr(e.value, "status", None) == 3
    assert fmu.getReal([vr["omega[1]"], vr["torque[1]"]]) == before
    fmu.doStep(0.1, 0.1)
    fmu.terminate()
    fmu.freeInstance()


# ---------------------------------------------------------------------------------------------
# The rigid load of load.mass, load.com, load.inertia (the bus integrates it with itself).

# One 6x6 Cholesky solve against the single body's 3x3 inverse: ~kappa * eps with the condition
# number kappa ~ 4.5 of bus + load about the attachment point (tests/it/bus.rs), ~1e-15; 1e-14.
LOAD_ROUNDING_TOL = 1e-14


def _tensor(e):
    xx, yy, zz, xy, yz, zx = e
    return np.array([[xx, xy, zx], [xy, yy, yz], [zx, yz, zz]])


def _elements(i):
    return [i[0, 0], i[1, 1], i[2, 2], i[0, 1], i[1, 2], i[2, 0]]


def _shift(m, c):
    return m * (np.dot(c, c) * np.eye(3) - np.outer(c, c))


# The bus: products of inertia, an off-axis attachment point; the load: 300 kg, centre of mass
# (0.4, 0.3, 2.5) m from the attachment point, inertia about its centre of mass with products.
BUS = {"mass": 750.0, "inertia": [700.0, 950.0, 620.0, 15.0, -9.0, 6.0], "attach": [0.2, -0.1, 1.1]}
LOAD_M, LOAD_C = 300.0, np.array([0.4, 0.3, 2.5])
LOAD_I = _tensor([400.0, 350.0, 500.0, -20.0, 30.0, 10.0]) + _shift(LOAD_M, LOAD_C)


def _combined():
    """The bus and the load as one rigid bus (parallel axes through the combined centre of mass)."""
    m_b, r = BUS["mass"], -np.array(BUS["attach"])
    m = m_b + LOAD_M
    c = (m_b * r + LOAD_M * LOAD_C) / m
    i = (_tensor(BUS["inertia"]) + _shift(m_b, r - c)
         + (LOAD_I - _shift(LOAD_M, LOAD_C)) + _shift(LOAD_M, LOAD_C - c))
    return {"mass": m, "inertia": _elements(i), "attach": list(-c)}


def _slave(md, unzipdir, name, params, reals):
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=IDENT, instanceName=name)
    fmu.instantiate()
    values = {"mass": params["mass"]}
    for g, n in [("inertia", 6), ("attach", 3)]:
        values.update({f"{g}[{k + 1}]": params[g][k] for k in range(n)})
    values.update(reals)
    fmu.setReal([vr[k] for k in values], [float(x) for x in values.values()])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu, vr


def test_the_load_inputs_are_declared(md):
    v = {x.name: x for x in md.modelVariables}
    names = ["load.mass"] + [f"load.com[{i}]" for i in range(1, 4)] + [f"load.inertia[{i}]" for i in range(1, 7)]
    for n in names:
        assert v[n].causality == "input" and v[n].variability == "continuous" and float(v[n].start) == 0.0, n
    assert v["load.mass"].unit == "kg" and float(v["load.mass"].min) == 0.0
    assert v["load.com[1]"].unit == "m" and v["load.inertia[6]"].unit == "kg.m2"


def test_a_rigid_load_moves_like_one_body_through_fmpy(md, unzipdir):
    """At rest: alpha, accel of bus + load = those of the one combined bus (to rounding). Tumbling,
    with the load's bias wrench fed at each communication point: the error against the combined
    bus at t = 1 s is first order in h (halves from 10 ms to 5 ms)."""
    ext_f, ext_t = np.array([10.0, -20.0, 5.0]), np.array([1.0, 2.0, -3.0])
    load = {"load.mass": LOAD_M}
    load.update({f"load.com[{k + 1}]": LOAD_C[k] for k in range(3)})
    load.update({f"load.inertia[{k + 1}]": x for k, x in enumerate(_elements(LOAD_I))})
    wrench = {f"force[{k + 1}]": ext_f[k] for k in range(3)}
    wrench.update({f"torque[{k + 1}]": ext_t[k] for k in range(3)})
    acc = [f"{g}[{k}]" for g in ("alpha", "accel") for k in range(1, 4)]
    b, vr = _slave(md, unzipdir, "loaded", BUS, {**load, **wrench})
    one, _ = _slave(md, unzipdir, "one", _combined(), wrench)
    x, x1 = np.array(b.getReal([vr[n] for n in acc])), np.array(one.getReal([vr[n] for n in acc]))
    for s in (slice(0, 3), slice(3, 6)):
        assert np.linalg.norm(x[s] - x1[s]) <= LOAD_ROUNDING_TOL * np.linalg.norm(x1[s]), (x, x1)
    # Not vacuous: the bus alone answers differently.
    bare, _ = _slave(md, unzipdir, "bare", BUS, wrench)
    assert np.linalg.norm(np.array(bare.getReal([vr[n] for n in acc[:3]])) - x1[:3]) > 0.1 * np.linalg.norm(x1[:3])
    for f in (b, one, bare):
        f.terminate()
        f.freeInstance()

    w0 = {f"omega_start[{k + 1}]": x for k, x in enumerate([0.2, -0.1, 0.3])}
    omega = [vr[f"omega[{k}]"] for k in range(1, 4)]
    errors = []
    for n in (100, 200):
        h = 1.0 / n
        b, _ = _slave(md, unzipdir, "loaded", BUS, {**load, **w0})
        one, _ = _slave(md, unzipdir, "one", _combined(), {**wrench, **w0})
        for k in range(n):
            w = np.array(b.getReal(omega))
            bias_f = -LOAD_M * np.cross(w, np.cross(w, LOAD_C))
            bias_t = -np.cross(w, LOAD_I @ w)
            u = list(ext_f + bias_f) + list(ext_t + bias_t)
            b.setReal([vr[f"{g}[{i}]"] for g in ("force", "torque") for i in range(1, 4)], u)
            b.doStep(k * h, h)
            one.doStep(k * h, h)
        w, w1 = np.array(b.getReal(omega)), np.array(one.getReal(omega))
        errors.append(np.linalg.norm(w - w1) / np.linalg.norm(w1))
        for f in (b, one):
            f.terminate()
            f.freeInstance()
    # First order: ratio 2 within +-15 % (the O(h^2) remainder); tests/it/fmi2_bus.rs has the table.
    assert 1.7 <= errors[0] / errors[1] <= 2.3, errors
    assert errors[1] < 1e-4, errors
