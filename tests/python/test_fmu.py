"""The packaged FMUs through fmpy (an independent FMI 2.0 importer).

Run after `cargo xtask fmu` (the xtask test does it first): `pytest tests/python -q`.
Reference values come from the Rust side: tests/golden/*.csv are written by the Rust test
fmi2_golden (UPDATE_EXPECT=1) and checked there too, so both sides are compared.
"""

import csv
import json
import math
import os
import subprocess
import sys
import threading
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "tests" / "golden"
# Every packaged FMU; each has tests/golden/<id>_default.csv from the Rust side.
MODEL_IDS = ["TripleSLE", "DoubleHoopTruss"]
FMU = ROOT / "target" / "fmu" / "TripleSLE.fmu"


def fmu_file(ident):
    path = ROOT / "target" / "fmu" / f"{ident}.fmu"
    if not path.exists():
        pytest.fail(f"{path} missing: run `cargo xtask fmu` first")
    return str(path)

# SPEC's check values support 1e-9; the FMU does the engine's arithmetic, so any difference
# beyond rounding would be a bug in the FMI layer or in fmpy's input handling.
TOL = 1e-9


def close(a, b, tol=TOL):
    return abs(a - b) <= tol * (1.0 + abs(b))


def read_golden(name):
    """(start_values, header, rows) of a golden CSV written by the Rust side."""
    with open(GOLDEN / name) as f:
        first = f.readline()
        assert first.startswith("# start_values:")
        start_values = {}
        for item in first.split(":", 1)[1].split():
            k, v = item.split("=")
            start_values[k] = float(v)
        reader = csv.reader(f)
        header = next(reader)
        rows = [[float(x) for x in r] for r in reader]
    return start_values, header, np.array(rows)


def input_signal(header, rows):
    """The inputs of a golden run as fmpy's input signal array."""
    cols = ["time", "angle_in", "speed_in", "accel_in"]
    dtype = [(c, np.float64) for c in cols + ["torque_in"]]
    sig = np.zeros(len(rows), dtype=dtype)
    for c in cols:
        sig[c] = rows[:, header.index(c)]
    return sig  # torque_in = 0: unused in driveMode = 0


@pytest.fixture(scope="session")
def fmu_path():
    if not FMU.exists():
        pytest.fail(f"{FMU} missing: run `cargo xtask fmu` first")
    return str(FMU)


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("TripleSLE")
    return extract(fmu_path, unzipdir=str(d))


@pytest.fixture(scope="session")
def md(fmu_path):
    return read_model_description(fmu_path)


@pytest.mark.parametrize("ident", MODEL_IDS)
def test_validate_fmu_reports_no_problem(ident):
    assert validate_fmu(fmu_file(ident)) == []


@pytest.mark.parametrize("ident", MODEL_IDS)
def test_zip_is_a_proper_fmu(ident):
    with zipfile.ZipFile(fmu_file(ident)) as z:
        names = z.namelist()
        assert names == sorted(names)
        # the win64 DLL is there when the Windows toolchain is (tests/windows checks it)
        assert set(names) - {f"binaries/win64/{ident}.dll"} == {
            "modelDescription.xml",
            f"binaries/linux64/{ident}.so",
            "documentation/index.html",
            "model.png",
            "resources/model.toml",
        }
        assert f'model = "{ident}"' in z.read("resources/model.toml").decode()
        assert all(i.date_time == (1980, 1, 1, 0, 0, 0) for i in z.infolist())
        assert z.read("modelDescription.xml").decode() == (ROOT / "modelDescription" / f"{ident}.xml").read_text()


@pytest.mark.parametrize("ident", MODEL_IDS)
def test_fmutool_check(ident):
    fmu_path = fmu_file(ident)
    tool = Path(sys.executable).parent / "fmutool"
    r = subprocess.run([str(tool), "-input", fmu_path, "-check"], capture_output=True, text=True, timeout=120)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "compliant with FMI-2.0" in out and "No semantic error" in out, out


def compare(result, header, rows):
    assert len(result) == len(rows)
    assert np.array_equal(result["time"], rows[:, 0]) or np.allclose(result["time"], rows[:, 0], rtol=0, atol=1e-12)
    worst = 0.0
    for j, name in enumerate(header):
        if name in ("time", "angle_in", "speed_in", "accel_in"):
            continue
        got = result[name]
        want = rows[:, j]
        err = np.abs(got - want) / (1.0 + np.abs(want))
        worst = max(worst, float(err.max()))
        bad = np.flatnonzero(err > TOL)
        assert bad.size == 0, f"{name} at t = {rows[bad[0], 0]}: {got[bad[0]]} vs {want[bad[0]]}"
    return worst


@pytest.mark.parametrize("ident", MODEL_IDS)
def test_default_experiment_matches_the_engine_at_every_point(ident):
    _, header, rows = read_golden(f"{ident}_default.csv")
    outputs = [h for h in header if h not in ("time", "angle_in", "speed_in", "accel_in")]
    result = simulate_fmu(fmu_file(ident), fmi_type="CoSimulation", input=input_signal(header, rows), output=outputs)
    compare(result, header, rows)


def test_triple_sle_check_values_within_the_scheme_error(fmu_path):
    _, header, rows = read_golden("TripleSLE_default.csv")
    result = simulate_fmu(fmu_path, fmi_type="CoSimulation", input=input_signal(header, rows))
    # SPEC's check values at t = 1 s: the angle is within the scheme's h^3/6 of beta(1); the
    # acceleration is the command held over the step (no jerk is given), so it lags cos(t) by
    # about h sin(1) = 0.0084 rad/s^2 and the torque by that times the generalized inertia
    # (about 23 kg m^2 here), 0.19 N m.
    k = int(np.argmin(np.abs(result["time"] - 1.0)))
    h = 0.01
    assert abs(result["angle"][k] - 0.5596976941) <= h**3 / 6 + 1e-10
    assert abs(result["accel"][k] - math.cos(1.0)) <= h * math.sin(1.0) * (1 + 1e-3)
    assert abs(result["torque"][k] - (-22.90293045)) < 0.25


@pytest.mark.parametrize("ident", MODEL_IDS)
def test_start_values_change_results_as_the_engine_says(ident):
    start_values, header, rows = read_golden(f"{ident}_variant.csv")
    if ident == "DoubleHoopTruss":
        # phi through its display unit: 125 deg.
        assert close(start_values["phi"], math.radians(125.0), 1e-15)
        start_values["phi"] = (125.0, "deg")
    outputs = [h for h in header if h not in ("time", "angle_in", "speed_in", "accel_in")]
    result = simulate_fmu(
        fmu_file(ident),
        fmi_type="CoSimulation",
        input=input_signal(header, rows),
        output=outputs,
        start_values=start_values,
    )
    compare(result, header, rows)
    _, dh, drows = read_golden(f"{ident}_default.csv")
    assert not np.allclose(result["torque"], drows[:, dh.index("torque")])


def test_display_units_in_start_values(fmu_path):
    common = dict(fmi_type="CoSimulation", stop_time=0.05, output=["angle", "torque", "body.link6.position[3]"])
    a = simulate_fmu(
        fmu_path,
        start_values={"angle_in": (30.0, "deg"), "speed_in": (0.0, "deg/s"), "accel_in": 0.0, "l": (1500.0, "mm")},
        **common,
    )
    b = simulate_fmu(
        fmu_path, start_values={"angle_in": math.radians(30.0), "speed_in": 0.0, "accel_in": 0.0, "l": 1.5}, **common
    )
    assert np.allclose(a["angle"], math.radians(30.0), rtol=1e-15, atol=0)
    for name in common["output"]:
        assert np.allclose(a[name], b[name], rtol=1e-14, atol=0), name
    # Link 6's centre is at the hinge, height l cos(beta).
    assert close(a["body.link6.position[3]"][0], 1.5 * math.cos(math.radians(30.0)), 1e-14)


def test_fmu_instance_reuse_with_reset(fmu_path, unzipdir, md):
    _, header, rows = read_golden("TripleSLE_default.csv")
    sig = input_signal(header, rows)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="TripleSLE", instanceName="reuse")
    fmu.instantiate()
    r1 = simulate_fmu(unzipdir, model_description=md, fmu_instance=fmu, input=sig, output=["torque", "angle"])
    fmu.reset()
    r2 = simulate_fmu(unzipdir, model_description=md, fmu_instance=fmu, input=sig, output=["torque", "angle"])
    fmu.freeInstance()
    assert np.array_equal(r1["torque"], r2["torque"]) and np.array_equal(r1["angle"], r2["angle"])
    assert close(r1["torque"][-1], rows[-1, header.index("torque")])


def scenario(t):
    return 1.1 - math.cos(t), math.sin(t), math.cos(t)


def vrs(md, *names):
    by_name = {v.name: v.valueReference for v in md.modelVariables}
    return [by_name[n] for n in names]


def stepper(md, unzipdir, name):
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="TripleSLE", instanceName=name)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu


def run_steps(fmu, md, k0, n, h=0.01):
    inputs = vrs(md, "angle_in", "speed_in", "accel_in")
    outs = vrs(md, "torque", "kineticEnergy", "body.link11.acceleration[1]")
    res = []
    for k in range(k0, k0 + n):
        t = k * h
        fmu.setReal(inputs, list(scenario(t)))
        fmu.doStep(t, (k + 1) * h - t)
        res.extend(fmu.getReal(outs))
    return np.array(res)


def test_saved_fmu_state_continues_bit_identically(md, unzipdir):
    fmu = stepper(md, unzipdir, "state")
    run_steps(fmu, md, 0, 50)
    state = fmu.getFMUstate()
    blob = fmu.serializeFMUstate(state)
    expected = run_steps(fmu, md, 50, 50)
    fmu.setFMUstate(state)
    assert np.array_equal(run_steps(fmu, md, 50, 50), expected)
    fmu.terminate()
    fmu.setFMUstate(state)  # after fmi2Terminate, as fmpy's own tests do
    assert np.array_equal(run_steps(fmu, md, 50, 50), expected)
    fmu.freeFMUstate(state)
    fmu.freeInstance()
    fresh = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="TripleSLE", instanceName="fresh")
    fresh.instantiate()
    st = fresh.deSerializeFMUstate(blob)
    fresh.setFMUstate(st)
    fresh.freeFMUstate(st)
    assert np.array_equal(run_steps(fresh, md, 50, 50), expected)
    fresh.freeInstance()


def test_simulate_fmu_continues_from_a_serialized_state(fmu_path, unzipdir, md):
    _, header, rows = read_golden("TripleSLE_default.csv")
    sig = input_signal(header, rows)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="TripleSLE", instanceName="sim-state")
    fmu.instantiate()
    # No stop time in the saved state: the FMU rejects steps beyond a declared stopTime.
    simulate_fmu(
        unzipdir, model_description=md, fmu_instance=fmu, input=sig, stop_time=1.0, terminate=False, set_stop_time=False
    )
    blob = fmu.serializeFMUstate(fmu.getFMUstate())
    fmu.freeInstance()
    r = simulate_fmu(fmu_path, fmu_state=blob, start_time=1.0, input=sig, output=["torque"])
    k = int(np.flatnonzero(np.isclose(rows[:, 0], 1.0))[0])
    assert np.allclose(r["torque"], rows[k:, header.index("torque")], rtol=TOL, atol=TOL)


BAD_INPUT_SCRIPT = r"""
import json, math, sys
from ctypes import byref
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2CoSimulation
from fmpy.logging import addLoggerProxy

unzipdir = sys.argv[1]
md = read_model_description(unzipdir)
vr = {v.name: v.valueReference for v in md.modelVariables}
log = []
def logger(env, name, status, category, message):
    log.append([status, category.decode(), message.decode()])
cb = fmi2CallbackFunctions()
cb.logger = fmi2CallbackLoggerTYPE(logger)
addLoggerProxy(byref(cb))

results = {}
def attempt(label, f):
    del log[:]
    try:
        f()
        status = 0
    except Exception as e:
        status = getattr(e, "status", -1)
    results[label] = [status, [m for m in log if m[0] >= 3]]

fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="TripleSLE", instanceName="bad")
fmu.instantiate(callbacks=cb)
attempt("doStep before init", lambda: fmu.doStep(0.0, 0.01))
fmu.setupExperiment(startTime=0.0)
fmu.enterInitializationMode()
fmu.exitInitializationMode()
for x in [float("nan"), float("inf"), -float("inf")]:
    attempt(f"angle_in = {x}", lambda: fmu.setReal([vr["angle_in"]], [x]))
for x in [2.0, -0.5]:
    fmu.setReal([vr["angle_in"]], [x])
    attempt(f"step with angle_in = {x}", lambda: fmu.doStep(0.0, 0.01))
fmu.setReal([vr["angle_in"]], [0.3])
attempt("wrong tc", lambda: fmu.doStep(0.5, 0.01))
attempt("h = 0", lambda: fmu.doStep(0.0, 0.0))
attempt("h < 0", lambda: fmu.doStep(0.0, -0.01))
attempt("h = nan", lambda: fmu.doStep(0.0, float("nan")))
attempt("tc = inf", lambda: fmu.doStep(float("inf"), 0.01))
attempt("h = 1e300", lambda: fmu.doStep(0.0, 1e300))
attempt("fixed parameter after init", lambda: fmu.setReal([vr["l"]], [1.0]))
attempt("missing value reference", lambda: fmu.getReal([len(md.modelVariables) + 7]))
attempt("wrong state: exitInitializationMode", lambda: fmu.exitInitializationMode())
attempt("valid step afterwards", lambda: fmu.doStep(0.0, 0.01))
attempt("reset", lambda: fmu.reset())
fmu.freeInstance()

bad = FMU2Slave(guid="{00000000-0000-0000-0000-000000000000}", unzipDirectory=unzipdir, modelIdentifier="TripleSLE")
del log[:]
c = bad.fmi2Instantiate(b"wrong-guid", fmi2CoSimulation, bad.guid.encode(), None, byref(cb), 0, 0)
results["wrong GUID"] = [c is None, [m for m in log if m[0] >= 3]]
print(json.dumps(results))
"""


def test_bad_input_is_an_error_with_a_message_never_a_crash(unzipdir):
    r = subprocess.run([sys.executable, "-c", BAD_INPUT_SCRIPT, unzipdir], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    res = json.loads(r.stdout.strip().splitlines()[-1])
    error = 3
    expect = {
        "doStep before init": "fmi2DoStep: not allowed in state Instantiated",
        "angle_in = nan": "angle_in = NaN is not finite",
        "angle_in = inf": "angle_in = inf is not finite",
        "angle_in = -inf": "angle_in = -inf is not finite",
        "step with angle_in = 2.0": "angle_in = 2 rad at t = 0 is outside the admissible range (0, 1.5707963267948966) rad",
        "step with angle_in = -0.5": "angle_in = -0.5 rad",
        "wrong tc": "currentCommunicationPoint = 0.5 is not the FMU's time 0",
        "h = 0": "communicationStepSize = 0 must be finite and > 0",
        "h < 0": "communicationStepSize = -0.01 must be finite and > 0",
        "h = nan": "communicationStepSize = NaN must be finite and > 0",
        "tc = inf": "currentCommunicationPoint = inf",
        "h = 1e300": "outside the admissible range",
        "fixed parameter after init": "l is a fixed parameter",
        "missing value reference": "no variable has value reference",
        "wrong state: exitInitializationMode": "fmi2ExitInitializationMode: not allowed in state StepComplete",
    }
    for label, text in expect.items():
        status, messages = res[label]
        assert status == error, (label, status, messages)
        assert any(text in m[2] for m in messages), (label, messages)
    assert res["valid step afterwards"][0] == 0
    assert res["reset"][0] == 0
    created_none, messages = res["wrong GUID"]
    assert created_none and any("does not match" in m[2] for m in messages), messages


def test_eight_instances_on_eight_threads_equal_sequential_results(md, unzipdir):
    sequential = []
    for k in range(8):
        fmu = stepper(md, unzipdir, f"seq{k}")
        sequential.append(run_steps(fmu, md, 0, 200))
        fmu.freeInstance()
    results = [None] * 8
    fmus = [stepper(md, unzipdir, f"thr{k}") for k in range(8)]

    def work(k):
        results[k] = run_steps(fmus[k], md, 0, 200)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for f in fmus:
        f.freeInstance()
    for a, b in zip(results, sequential):
        assert np.array_equal(a, b)


def rss_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS")


def open_fds():
    return len(os.listdir("/proc/self/fd"))


def test_repeated_runs_do_not_grow_memory_or_open_files(unzipdir, md):
    def once():
        simulate_fmu(unzipdir, model_description=md, stop_time=0.05, output=["torque"])

    for _ in range(200):
        once()
    rss0, fds0 = rss_kib(), open_fds()
    for _ in range(1800):
        once()
    rss1, fds1 = rss_kib(), open_fds()
    assert fds1 == fds0
    # 1800 runs leaking even one instance (~100 kB of tables and workspace) each would add
    # > 150 MB; 8 MB is the allocator's and Python's noise.
    assert rss1 - rss0 < 8 * 1024, (rss0, rss1)
