"""The FMUs' win64 binaries under Wine with Windows fmpy, against the golden runs and against the
linux64 binaries of the same FMUs (issue 11; docs/windows.md).

`cargo xtask test` prepares Wine (a fresh prefix in target/windows/prefix), Windows CPython and
the pinned Windows wheels of tests/windows/requirements.txt, and runs this module with
SCREWFMU_WINE (the wine64 program), WINEPREFIX and SCREWFMU_WIN_PYTHON (python.exe) set;
without them it is skipped (the xtask says so). tests/windows/worker.py does the FMU runs, once
with this Python on the linux64 binaries, once with Windows CPython on the win64 binaries; the
tests compare what the two runs wrote.
"""

import json
import math
import os
import subprocess
import sys
import time
import tomllib
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
WORKER = Path(__file__).resolve().parent / "worker.py"
GOLDEN = ROOT / "tests" / "golden"
MECHANISMS = ["TripleSLE", "DoubleHoopTruss"]
ALL = MECHANISMS + ["SpacecraftBus"]
TASKS = ["platform", "validate", "golden", "bus", "torque", "state", "bad", "threads", "couple", "files"]
EXAMPLES = sorted((ROOT / "examples" / "mechanisms").glob("*.toml"))


def name_of(example):
    with open(example, "rb") as f:
        return tomllib.load(f)["name"]


# The FMUs of the example mechanism files (cargo xtask test packages every one).
FILES = [name_of(e) for e in EXAMPLES]

# The golden runs' tolerance (tests/python/test_fmu.py, tests/golden/README.md): SPEC's check
# values support 1e-9, and another libm may change the last bits of sin/cos.
GOLDEN_TOL = 1e-9
# Linux and Windows run the same Rust code, so their results differ only where a libm function
# (sin, cos, atan2, ...: glibc's on Linux, the MinGW CRT's on Windows) rounds differently in the
# last bit, carried on by the computation: relative to 1 + |x|, measured at most 1.4e-13 over the
# runs here (docs/windows.md) outside the hoop's approach to its singular latch; 7x margin.
CROSS_TOL = 1e-12
# Near theta = phi the hoop's chord rates grow like 1/sqrt(phi - theta) and the torque-driven
# integrator's adaptive steps (error control at 1e-10) may be taken differently after a last-bit
# difference: through the latch the results agree to the integrator's tolerance times that growth
# (measured 1.2e-9, the coupled run's base torque 0.3 s before the latch).
SINGULAR_TOL = 1e-8
# The coupled run feeds the bus's motion back into the torque-driven hoop at every 10 ms step for
# 12 000 steps: a last-bit difference (1e-15 at t = 2.6 s) grows about e-fold every 5 s, to
# 2.2e-11 in the base reactions at theta = 0.8 phi (49 s); bounded by the integrator's error
# control, 1e-10, which any difference in its step choice would reach.
COUPLED_TOL = 1e-10
# The latch's energy and impulse are extrapolated within 1e-3 of the travel in sigma from phi and
# are good to about 1e-6 (docs/torque-driven.md); the two platforms' agree to 1.8e-8 (0.49 J).
LATCH_TOL = 1e-6
LATCH_OUTPUTS = ("latchEnergy", "latchImpulse")

WINE = os.environ.get("SCREWFMU_WINE")
WIN_PYTHON = os.environ.get("SCREWFMU_WIN_PYTHON")
pytestmark = pytest.mark.skipif(
    not (WINE and WIN_PYTHON and os.environ.get("WINEPREFIX")),
    reason="the Windows leg needs SCREWFMU_WINE, SCREWFMU_WIN_PYTHON, WINEPREFIX (cargo xtask test sets them)",
)


def winpath(p):
    """A Linux path as Wine's Z: drive sees it."""
    return "Z:" + str(Path(p).resolve()).replace("/", "\\")


def run(cmd, what, env=None):
    t0 = time.monotonic()
    # no stdin: Windows CPython under Wine fails to start on a closed one
    r = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=1800, env=env)
    out = r.stdout + r.stderr
    assert r.returncode == 0, f"{what} failed ({r.returncode}):\n{out[-4000:]}"
    print(f"{what}: {time.monotonic() - t0:.1f} s")
    return out


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """(Linux, Windows, Linux restoring Windows' states) output folders of worker.py."""
    for ident in ALL + FILES:
        assert (FMU_DIR / f"{ident}.fmu").exists(), "run `cargo xtask test-windows` first (it packages every FMU)"
    base = tmp_path_factory.mktemp("windows-leg")
    lin, win, back = base / "linux", base / "windows", base / "linux-peer"
    run([sys.executable, str(WORKER), "--fmus", str(FMU_DIR), "--out", str(lin), *TASKS], "worker on linux64")
    env = dict(os.environ, WINEDEBUG="-all")
    args = ["--fmus", winpath(FMU_DIR), "--out", winpath(win), "--peer", winpath(lin), *TASKS]
    run([WINE, WIN_PYTHON, winpath(WORKER), *args], "worker on win64 (Wine)", env)
    run([sys.executable, str(WORKER), "--fmus", str(FMU_DIR), "--out", str(back), "--peer", str(win), "state"], "worker on linux64, Windows' states")
    return lin, win, back


def load(d, name):
    return np.load(d / f"{name}.npy")


def meta(d, task):
    return json.loads((d / f"{task}.json").read_text())


def rel(a, b):
    return np.abs(a - b) / (1.0 + np.abs(b))


def cross_check(label, win, lin, cols, tol=CROSS_TOL):
    """Windows against Linux, column by column: how many are identical to the bit, the largest
    difference (printed; at most `tol`, LATCH_TOL for the latch's energy and impulse)."""
    assert win.shape == lin.shape, (label, win.shape, lin.shape)
    same = [c for j, c in enumerate(cols) if np.array_equal(win[:, j].view(np.uint64), lin[:, j].view(np.uint64))]
    err = rel(win, lin)
    latch = [j for j, c in enumerate(cols) if c in LATCH_OUTPUTS]
    worst_latch = float(err[:, latch].max()) if latch else 0.0
    err[:, latch] = 0.0
    j = int(np.unravel_index(np.argmax(err), err.shape)[1])
    worst = float(err.max())
    more = f", latch outputs {worst_latch:.2e}" if worst_latch else ""
    print(f"{label}: {len(same)} of {len(cols)} outputs bit-identical on win64 and linux64; largest difference {worst:.2e} ({cols[j]}){more}")
    assert worst <= tol, f"{label}: {cols[j]} differs by {worst:.2e} between win64 and linux64"
    assert worst_latch <= LATCH_TOL, f"{label}: a latch output differs by {worst_latch:.2e}"
    return same, worst


def test_fmpy_runs_the_win64_binary_and_every_fmu_declares_both_platforms(runs):
    lin, win, _ = runs
    w, li = meta(win, "platform"), meta(lin, "platform")
    print(f"Windows: Python {w['python'].split()[0]}, numpy {w['numpy']}; Linux: numpy {li['numpy']}")
    assert (w["platform"], li["platform"]) == ("win64", "linux64")
    for ident in ALL:
        assert {"win64", "linux64"} <= set(w["supported"][ident]), (ident, w["supported"][ident])
        with zipfile.ZipFile(FMU_DIR / f"{ident}.fmu") as z:
            names = z.namelist()
        assert f"binaries/win64/{ident}.dll" in names and f"binaries/linux64/{ident}.so" in names, names


# The bound for an FMU with both binaries, zipped.
FMU_MAX_BYTES = 2 * 1024 * 1024


def test_one_dll_in_every_fmu_64_bit_without_time_stamp_and_each_fmu_at_most_2_mb():
    """The same DLL in every FMU, the mechanism files' included (it reads resources/model.toml or
    resources/mechanism.toml), an x86-64 PE whose COFF header
    has no link time stamp (so the same sources give the same bytes)."""
    dlls = set()
    for ident in ALL + FILES:
        fmu = FMU_DIR / f"{ident}.fmu"
        with zipfile.ZipFile(fmu) as z:
            dll = z.read(f"binaries/win64/{ident}.dll")
        pe = int.from_bytes(dll[0x3C:0x40], "little")
        assert dll[:2] == b"MZ" and dll[pe : pe + 4] == b"PE\0\0"
        assert int.from_bytes(dll[pe + 4 : pe + 6], "little") == 0x8664  # IMAGE_FILE_MACHINE_AMD64
        assert int.from_bytes(dll[pe + 8 : pe + 12], "little") == 0  # TimeDateStamp
        dlls.add(dll)
        size = fmu.stat().st_size
        print(f"{ident}.fmu: {size} bytes zipped, its DLL {len(dll)} bytes")
        assert size <= FMU_MAX_BYTES, f"{fmu}: {size} bytes"
    assert len(dlls) == 1


def test_validate_fmu_on_windows_reports_no_problem(runs):
    lin, win, _ = runs
    assert meta(win, "validate") == {i: [] for i in ALL}
    assert meta(lin, "validate") == {i: [] for i in ALL}


def read_golden(ident):
    with open(GOLDEN / f"{ident}_default.csv") as f:
        f.readline()
        header = f.readline().strip().split(",")
        rows = np.array([[float(x) for x in line.split(",")] for line in f])
    return header, rows


@pytest.mark.parametrize("ident", MECHANISMS)
def test_default_experiment_on_windows_matches_the_golden_run_and_linux(runs, ident):
    lin, win, _ = runs
    cols = meta(win, "golden")[ident]
    w, li = load(win, f"golden_{ident}"), load(lin, f"golden_{ident}")
    header, rows = read_golden(ident)
    want = rows[:, [header.index(c) for c in cols]]
    assert w.shape == want.shape
    err = rel(w, want)
    i, j = np.unravel_index(np.argmax(err), err.shape)
    print(f"{ident} on win64: {len(cols) - 1} outputs x {len(rows)} points, largest difference from the golden run {err.max():.2e}")
    assert err.max() <= GOLDEN_TOL, f"{cols[j]} at t = {want[i, 0]}: {w[i, j]} vs {want[i, j]}"
    cross_check(f"{ident} default experiment", w, li, cols)


def test_the_bus_is_bit_identical_on_windows(runs):
    """The bus's arithmetic is +, −, ×, / and sqrt only (RK4, Cholesky, quaternion normalization):
    IEEE 754 rounds them the same on both platforms, so every value must be the same bits."""
    lin, win, _ = runs
    w, li = load(win, "bus"), load(lin, "bus")
    cols = meta(win, "bus")
    same, _ = cross_check("SpacecraftBus default experiment", w, li, cols)
    assert len(same) == len(cols)
    assert np.abs(w[:, cols.index("omega[1]")]).max() > 0.01  # the torque step moved it


def test_torque_driven_mode_on_windows_equals_linux_and_the_hoop_latches(runs):
    lin, win, _ = runs
    for ident, cols in meta(win, "torque").items():
        w, li = load(win, f"torque_{ident}"), load(lin, f"torque_{ident}")
        cross_check(f"{ident} torque-driven", w, li, cols)
        assert np.ptp(w[:, cols.index("angle")]) > 0.1, ident  # it moved
    w = load(win, "torque_DoubleHoopTruss")
    cols = meta(win, "torque")["DoubleHoopTruss"]
    assert w[-1, cols.index("deployed")] == 1.0 and w[-1, cols.index("events")] >= 1
    assert math.isclose(w[-1, cols.index("angle")], math.radians(120.0), rel_tol=1e-12)


@pytest.mark.parametrize("ident", ALL + ["TripleSLE_file"])
def test_fmu_states_on_windows_and_across_platforms(runs, ident):
    """On Windows, a state set back and a serialized state restored continue bit-identically; a
    state serialized on Linux is restored on Windows and the reverse: serialized again, it is the
    same bytes (the envelope is little-endian, floats bit-exact), and the run from it agrees
    with the run on the platform that took it."""
    lin, win, back = runs
    for side in (win, lin):
        r = meta(side, "state")[ident]
        assert r["set_back_identical"] and r["deserialized_identical"], (side.name, r)
    lin_blob, win_blob = (lin / f"state_{ident}.bin").read_bytes(), (win / f"state_{ident}.bin").read_bytes()
    assert (win / f"peer_state_{ident}.bin").read_bytes() == lin_blob
    assert (back / f"peer_state_{ident}.bin").read_bytes() == win_blob
    cols = meta(lin, "state")[ident]["outputs"]
    # the hoop's case runs torque-driven through its latch at theta = phi
    tol = SINGULAR_TOL if ident == "DoubleHoopTruss" else CROSS_TOL
    cross_check(f"{ident}: Linux's state continued on Windows", load(win, f"peer_{ident}"), load(lin, f"state_{ident}"), cols, tol)
    cross_check(f"{ident}: Windows' state continued on Linux", load(back, f"peer_{ident}"), load(win, f"state_{ident}"), cols, tol)
    print(f"{ident}: serialized state {len(lin_blob)} bytes, {'the same' if lin_blob == win_blob else 'different'} bytes on both platforms")


# label -> (what the FMU must answer: 3 = fmi2Error, a part of the logged message)
BAD = {
    "doStep before init": "fmi2DoStep: not allowed in state Instantiated",
    "angle_in = nan": "angle_in = NaN is not finite",
    "angle_in = inf": "angle_in = inf is not finite",
    "angle_in = -inf": "angle_in = -inf is not finite",
    "step with angle_in = 2.0": "outside the admissible range",
    "step with angle_in = -0.5": "angle_in = -0.5 rad",
    "wrong tc": "currentCommunicationPoint = 0.5 is not the FMU's time 0",
    "h = nan": "communicationStepSize = NaN must be finite and > 0",
    "h = -0.01": "communicationStepSize = -0.01 must be finite and > 0",
    "fixed parameter after init": "l is a fixed parameter",
    "unknown value reference": "no variable has value reference",
    "wrong state: exitInitializationMode": "fmi2ExitInitializationMode: not allowed in state StepComplete",
    "truncated FMU state": "",
    "another FMU's state": "",
}


def test_bad_input_on_windows_is_the_same_error_with_the_same_message(runs):
    lin, win, _ = runs
    w, li = meta(win, "bad"), meta(lin, "bad")
    for label, text in BAD.items():
        status, messages = w[label]
        assert status == 3 and messages, (label, w[label])
        assert any(text in m[2] for m in messages), (label, messages)
    assert w["valid step afterwards"][0] == 0
    # the binary read the triple-SLE's resources/model.toml through the file: URI fmpy gives on
    # Windows (file:///Z:/...%20%C3%BC/resources): it expects that model's GUID alone
    own = read_model_description(str(FMU_DIR / "TripleSLE.fmu")).guid
    for label in ("wrong GUID", "another built-in model's GUID"):
        refused, messages = w[label]
        assert refused and any(f"(expected {own})" in m[2] for m in messages), (label, messages)
    assert w == li


def test_eight_threads_on_windows_equal_sequential_runs(runs):
    lin, win, _ = runs
    assert meta(win, "threads") == {"identical": True}


def test_hoop_on_the_bus_coupled_on_windows_equals_linux(runs):
    """examples/attitude_coupling.py's master with both FMUs' win64 binaries against the same with
    the linux64 binaries: the whole spring deployment (12 000 steps of each FMU)."""
    lin, win, _ = runs
    cols = meta(win, "couple")
    w, li = load(win, "couple"), load(lin, "couple")
    approach = np.flatnonzero(w[:, cols.index("hoop.angle")] >= 0.8 * math.radians(120.0))[0]
    print(f"the hoop passes 0.8 phi at t = {w[approach, cols.index('time')]:.2f} s")
    cross_check("hoop on the bus (coupled), up to theta = 0.8 phi", w[:approach], li[:approach], cols, COUPLED_TOL)
    cross_check("hoop on the bus (coupled, 120 s)", w, li, cols, SINGULAR_TOL)
    angle = w[:, cols.index("hoop.angle")]
    assert math.isclose(angle[-1], math.radians(120.0), rel_tol=1e-9)  # deployed and latched
    h = np.linalg.norm(w[:, [cols.index(f"H_total[{i}]") for i in (1, 2, 3)]], axis=1)
    h_lin = np.linalg.norm(li[:, [cols.index(f"H_total[{i}]") for i in (1, 2, 3)]], axis=1)
    print(f"|H_total| on win64: max {h.max():.3e} N m s, on linux64 {h_lin.max():.3e}")
    assert abs(h.max() - h_lin.max()) <= 1e-9 * (1 + h_lin.max())


@pytest.mark.parametrize("ident", FILES)
def test_mechanism_file_fmus_on_windows_validate_declare_both_platforms_and_run_as_on_linux(runs, ident):
    """The FMUs of examples/mechanisms/*.toml: the win64 binary reads the file from the FMU's
    resources/, passes validate_fmu (descriptions of at most VALIDATE_MAX_VARIABLES, worker.py)
    and runs the file's default experiment as the linux64 binary does."""
    lin, win, _ = runs
    w = meta(win, "files")[ident]
    assert {"win64", "linux64"} <= set(w["supported"]), w["supported"]
    assert w["validate"] in ([], None), w["validate"]
    assert meta(lin, "files")[ident]["validate"] in ([], None)
    with zipfile.ZipFile(FMU_DIR / f"{ident}.fmu") as z:
        names = z.namelist()
    assert {f"binaries/win64/{ident}.dll", f"binaries/linux64/{ident}.so", "resources/mechanism.toml"} <= set(names)
    cols = w["outputs"]
    ww, li = load(win, f"file_{ident}"), load(lin, f"file_{ident}")
    assert np.all(np.isfinite(ww))
    assert np.ptp(ww[:, cols.index("angle")]) > 0.1  # it followed the file's scenario
    cross_check(f"{ident} (mechanism file) default experiment", ww, li, cols)


def test_mechanism_file_fmus_are_validated_on_windows(runs):
    _, win, _ = runs
    files = meta(win, "files")
    validated = [i for i in FILES if files[i]["validate"] == []]
    print(f"validate_fmu on Windows: {validated}")
    assert len(validated) >= len(FILES) - 1, validated


def test_the_sle3_file_fmu_on_windows_matches_the_built_ins_golden_run(runs):
    """examples/mechanisms/sle3.toml describes the built-in triple-SLE: under the golden run's
    inputs its FMU's drive outputs (angle to potential energy) match the built-in's golden CSV."""
    lin, win, _ = runs
    g = meta(win, "files")["golden"]
    cols = g["outputs"]
    w = load(win, "file_golden")
    header, rows = read_golden("TripleSLE")
    want = rows[:, [header.index(c) for c in cols]]
    assert w.shape == want.shape
    err = rel(w, want)
    print(f"{g['fmu']} on win64 against TripleSLE's golden run: largest difference {err.max():.2e}")
    assert err.max() <= GOLDEN_TOL
    cross_check(f"{g['fmu']} under the golden inputs", w, load(lin, "file_golden"), cols)
