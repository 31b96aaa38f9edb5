"""The FMU runs of the Windows leg (tests/windows/test_windows.py), one script for both sides:
test_windows.py runs it with the Linux venv's Python on the linux64 binaries and with Windows
CPython under Wine on the win64 binaries, then compares what the two wrote.

usage: worker.py --fmus DIR --out DIR [--peer DIR] TASK [TASK ...]

Every task writes into --out: arrays as .npy (float64, the values as the FMU returned them),
blobs as .bin, everything else into <task>.json. With --peer (the other side's --out), the
`state` task also restores the other side's serialized FMU states.

Needs only numpy and fmpy (the Windows side has no pytest); `sys.modules['_wmi'] = None` before
importing fmpy because Wine lacks a function CPython's `_wmi` uses (fmpy calls platform.system()).
"""

import argparse
import csv
import json
import math
import shutil
import sys
import threading
from pathlib import Path

sys.modules.setdefault("_wmi", None)

import numpy as np  # noqa: E402
from fmpy import extract, platform, read_model_description, simulate_fmu, supported_platforms  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "tests" / "golden"
MECHANISMS = ["TripleSLE", "DoubleHoopTruss"]
BUS = "SpacecraftBus"
GOLDEN_INPUTS = ("time", "angle_in", "speed_in", "accel_in")

# The hoop's preloaded damped spring of examples/torque_deployment.py: it deploys and latches.
HOOP_SPRING = {
    "angle_start": math.radians(10.0),
    "speed_start": 0.0,
    "spring_preload": 0.4,
    "spring_stiffness": 0.05,
    "spring_reference": math.radians(10.0),
    "damping": 2.0,
}
# The triple-SLE under a constant drive torque against a damped spring (stays in range).
SLE_TORQUE = {"angle_start": 0.3, "speed_start": 0.0, "damping": 5.0, "spring_stiffness": 40.0, "spring_reference": 0.6}
SLE_TORQUE_IN = -15.0


class Ctx:
    def __init__(self, fmus, out, peer):
        self.fmus, self.out, self.peer = Path(fmus), Path(out), Path(peer) if peer else None
        self.md = {}
        self.dirs = {}

    def fmu(self, ident):
        return str(self.fmus / f"{ident}.fmu")

    def model(self, ident):
        if ident not in self.md:
            self.md[ident] = read_model_description(self.fmu(ident))
        return self.md[ident]

    def unzipped(self, ident):
        if ident not in self.dirs:
            # a folder name with a space and a non-ASCII letter: fmpy passes its resources as a
            # percent-encoded file: URI (file:///C:/... on Windows), which the binary decodes
            d = self.out / "unzipped" / f"{ident} ü"
            shutil.rmtree(d, ignore_errors=True)
            d.mkdir(parents=True)
            self.dirs[ident] = extract(self.fmu(ident), unzipdir=str(d))
        return self.dirs[ident]

    def slave(self, ident, name, guid=None):
        md = self.model(ident)
        return FMU2Slave(
            guid=guid or md.guid, unzipDirectory=self.unzipped(ident), modelIdentifier=ident, instanceName=name
        )

    def vr(self, ident, names):
        by_name = {v.name: v.valueReference for v in self.model(ident).modelVariables}
        return [by_name[n] for n in names]

    def save(self, name, array):
        np.save(self.out / f"{name}.npy", np.asarray(array, dtype=np.float64))

    def dump(self, task, obj):
        (self.out / f"{task}.json").write_text(json.dumps(obj, indent=1))


def read_golden(ident):
    with open(GOLDEN / f"{ident}_default.csv") as f:
        f.readline()  # '# start_values:' (none in the default runs)
        reader = csv.reader(f)
        header = next(reader)
        rows = np.array([[float(x) for x in r] for r in reader])
    return header, rows


def real_outputs(md):
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


def task_platform(c):
    """Which binary fmpy runs here, and which platforms each FMU declares."""
    c.dump(
        "platform",
        {
            "platform": platform,
            "python": sys.version,
            "numpy": np.__version__,
            "supported": {i: sorted(supported_platforms(c.fmu(i))) for i in MECHANISMS + [BUS]},
        },
    )


def task_validate(c):
    c.dump("validate", {i: validate_fmu(c.fmu(i)) for i in MECHANISMS + [BUS]})


def task_golden(c):
    """Each mechanism's default experiment by simulate_fmu with the golden run's inputs: every Real
    output at every output point (columns in the golden file's order)."""
    cols = {}
    for ident in MECHANISMS:
        header, rows = read_golden(ident)
        outputs = [h for h in header if h not in GOLDEN_INPUTS]
        sig = np.zeros(len(rows), dtype=[(n, np.float64) for n in GOLDEN_INPUTS])
        for n in GOLDEN_INPUTS:
            sig[n] = rows[:, header.index(n)]
        res = simulate_fmu(c.fmu(ident), fmi_type="CoSimulation", input=sig, output=outputs)
        c.save(f"golden_{ident}", np.column_stack([res["time"]] + [res[n] for n in outputs]))
        cols[ident] = ["time"] + outputs
    c.dump("golden", cols)


def task_bus(c):
    """The bus's default experiment (0 … 10 s, 10 ms) under the main job's torque and force steps."""
    md = c.model(BUS)
    t = np.round(np.arange(0, 1001) * 0.01, 12)
    names = ["force[2]", "torque[1]"]
    sig = np.zeros(len(t), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    sig["time"] = t
    sig["torque[1]"] = np.where((t >= 1.0) & (t < 3.0), 10.0, 0.0)
    sig["force[2]"] = np.where((t >= 5.0) & (t < 6.0), 20.0, 0.0)
    outputs = real_outputs(md)
    res = simulate_fmu(c.fmu(BUS), fmi_type="CoSimulation", input=sig, output=outputs)
    c.save("bus", np.column_stack([res["time"]] + [res[n] for n in outputs]))
    c.dump("bus", ["time"] + outputs)


def task_torque(c):
    """Torque-driven mode: the triple-SLE under a constant torque against a damped spring (2 s),
    the hoop deployed by its spring until it latches (120 s)."""
    out = {}
    for ident, params, torque, stop, h in (
        ("TripleSLE", SLE_TORQUE, SLE_TORQUE_IN, 2.0, 0.01),
        ("DoubleHoopTruss", HOOP_SPRING, 0.0, 120.0, 0.1),
    ):
        names = ["angle", "speed", "torque", "kineticEnergy", "potentialEnergy", "deployed", "events"]
        res = simulate_fmu(
            c.fmu(ident),
            fmi_type="CoSimulation",
            stop_time=stop,
            output_interval=h,
            start_values={"driveMode": 1, "torque_in": torque, **params},
            output=names,
        )
        c.save(f"torque_{ident}", np.column_stack([res["time"]] + [res[n] for n in names]))
        out[ident] = ["time"] + names
    c.dump("torque", out)


# (FMU, integer and real start values, the steps before the state is taken, after it)
STATE_CASES = {
    "TripleSLE": ({}, {}, 50, 50),
    "DoubleHoopTruss": ({"driveMode": 1}, HOOP_SPRING, 400, 400),
    BUS: ({}, {"omega_start[1]": 0.01, "omega_start[3]": -0.02}, 50, 50),
    "TripleSLE_file": ({}, {}, 50, 50),
}
# The cases driven by SPEC §1's scenario.
SLE_STATE = ("TripleSLE", "TripleSLE_file")


def sle3_scenario(t):
    return [1.1 - math.cos(t), math.sin(t), math.cos(t)]


def state_steps(c, ident, fmu, k0, n, h=0.1):
    """n steps from t = k0 h; every Real output after each (the triple-SLE driven by SPEC §1's
    scenario at 10 ms steps, the bus under a constant torque)."""
    if ident in SLE_STATE:
        h = 0.01
        inputs = c.vr(ident, ["angle_in", "speed_in", "accel_in"])
    if ident == BUS:
        fmu.setReal(c.vr(ident, ["torque[2]"]), [3.0])
    outs = c.vr(ident, real_outputs(c.model(ident)))
    rows = []
    for k in range(k0, k0 + n):
        t = k * h
        if ident in SLE_STATE:
            fmu.setReal(inputs, sle3_scenario(t))
        fmu.doStep(t, (k + 1) * h - t)
        rows.append(fmu.getReal(outs))
    return np.array(rows)


def state_instance(c, ident, name):
    ints, reals, _, _ = STATE_CASES[ident]
    fmu = c.slave(ident, name)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    if ints:
        fmu.setInteger(c.vr(ident, list(ints)), list(ints.values()))
    if reals:
        fmu.setReal(c.vr(ident, list(reals)), list(reals.values()))
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu


def task_state(c):
    """FMU states: taken after k0 steps, serialized (written as state_<id>.bin), the next n steps
    recorded, the state set back and the same n steps again (must be identical), the blob restored
    into a fresh instance (identical again). With --peer: the other side's blob restored here,
    serialized again (peer_state_<id>.bin: must be the same bytes) and stepped on (peer_<id>)."""
    report = {}
    for ident, (_, _, k0, n) in STATE_CASES.items():
        fmu = state_instance(c, ident, "state")
        state_steps(c, ident, fmu, 0, k0)
        state = fmu.getFMUstate()
        blob = bytes(fmu.serializeFMUstate(state))
        (c.out / f"state_{ident}.bin").write_bytes(blob)
        first = state_steps(c, ident, fmu, k0, n)
        fmu.setFMUstate(state)
        again = state_steps(c, ident, fmu, k0, n)
        fmu.freeFMUstate(state)
        fmu.terminate()
        fmu.freeInstance()
        fresh = state_instance(c, ident, "fresh")
        st = fresh.deSerializeFMUstate(blob)
        fresh.setFMUstate(st)
        fresh.freeFMUstate(st)
        restored = state_steps(c, ident, fresh, k0, n)
        fresh.terminate()
        fresh.freeInstance()
        c.save(f"state_{ident}", first)
        report[ident] = {
            "outputs": real_outputs(c.model(ident)),
            "set_back_identical": bool(np.array_equal(first, again)),
            "deserialized_identical": bool(np.array_equal(first, restored)),
            "bytes": len(blob),
        }
        if c.peer is not None:
            peer_blob = (c.peer / f"state_{ident}.bin").read_bytes()
            other = state_instance(c, ident, "peer")
            st = other.deSerializeFMUstate(peer_blob)
            other.setFMUstate(st)
            (c.out / f"peer_state_{ident}.bin").write_bytes(bytes(other.serializeFMUstate(st)))
            other.freeFMUstate(st)
            c.save(f"peer_{ident}", state_steps(c, ident, other, k0, n))
            other.terminate()
            other.freeInstance()
    c.dump("state", report)


def task_bad(c):
    """Bad calls: the status each returns and the error messages logged, for comparison with the
    other side (same binary source: same answers, word for word)."""
    from ctypes import byref

    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2CoSimulation
    from fmpy.logging import addLoggerProxy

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
        except Exception as e:  # fmpy raises on a status above warning
            status = getattr(e, "status", -1)
        results[label] = [status, [m for m in log if m[0] >= 3]]

    ident = "TripleSLE"
    vr = lambda *names: c.vr(ident, list(names))  # noqa: E731
    fmu = c.slave(ident, "bad")
    fmu.instantiate(callbacks=cb)
    attempt("doStep before init", lambda: fmu.doStep(0.0, 0.01))
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    for x in [float("nan"), float("inf"), -float("inf")]:
        attempt(f"angle_in = {x}", lambda: fmu.setReal(vr("angle_in"), [x]))
    for x in [2.0, -0.5]:
        fmu.setReal(vr("angle_in"), [x])
        attempt(f"step with angle_in = {x}", lambda: fmu.doStep(0.0, 0.01))
    fmu.setReal(vr("angle_in"), [0.3])
    attempt("wrong tc", lambda: fmu.doStep(0.5, 0.01))
    attempt("h = nan", lambda: fmu.doStep(0.0, float("nan")))
    attempt("h = -0.01", lambda: fmu.doStep(0.0, -0.01))
    attempt("fixed parameter after init", lambda: fmu.setReal(vr("l"), [1.0]))
    attempt("unknown value reference", lambda: fmu.getReal([len(c.model(ident).modelVariables) + 7]))
    attempt("wrong state: exitInitializationMode", lambda: fmu.exitInitializationMode())
    attempt("truncated FMU state", lambda: fmu.deSerializeFMUstate(b"\x00" * 12))
    bus_blob = (c.out / f"state_{BUS}.bin").read_bytes()
    attempt("another FMU's state", lambda: fmu.deSerializeFMUstate(bus_blob))
    attempt("valid step afterwards", lambda: fmu.doStep(0.0, 0.01))
    fmu.freeInstance()
    for label, guid in (
        ("wrong GUID", "{00000000-0000-0000-0000-000000000000}"),
        # the bus's GUID with the triple-SLE's resources: refused only if the binary read the
        # FMU's resources/model.toml (through the percent-encoded URI of a folder named 'TripleSLE ü')
        ("another built-in model's GUID", c.model(BUS).guid),
    ):
        other = c.slave(ident, "guid", guid=guid)
        del log[:]
        uri = (Path(c.unzipped(ident)) / "resources").as_uri()
        inst = other.fmi2Instantiate(b"guid", fmi2CoSimulation, guid.encode(), uri.encode(), byref(cb), 0, 0)
        results[label] = [inst is None, [m for m in log if m[0] >= 3]]
    c.dump("bad", results)


def task_threads(c):
    """Eight triple-SLE instances stepped on eight threads equal eight sequential runs."""

    def run(name):
        fmu = state_instance(c, "TripleSLE", name)
        r = state_steps(c, "TripleSLE", fmu, 0, 150)
        fmu.terminate()
        fmu.freeInstance()
        return r

    sequential = [run(f"seq{k}") for k in range(8)]
    results = [None] * 8

    def work(k):
        results[k] = run(f"thr{k}")

    threads = [threading.Thread(target=work, args=(k,)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    c.dump("threads", {"identical": all(np.array_equal(a, b) for a, b in zip(results, sequential))})


def example_files():
    """The example mechanism files' FMUs (cargo xtask test packages every one): [(file, name)]."""
    import tomllib

    out = []
    for f in sorted((ROOT / "examples" / "mechanisms").glob("*.toml")):
        with open(f, "rb") as fh:
            out.append((f, tomllib.load(fh)))
    return out


def cycloid(q0, q1, big_t, t):
    """SPEC §5's rest-to-rest scenario of a mechanism file (tests/python/test_mechanism_fmus.py)."""
    tau = np.clip(t / big_t, 0.0, 1.0)
    d = q1 - q0
    q = q0 + d * (tau - np.sin(2 * np.pi * tau) / (2 * np.pi))
    moving = (t >= 0) & (t <= big_t)
    qd = np.where(moving, d / big_t * (1 - np.cos(2 * np.pi * tau)), 0.0)
    qdd = np.where(moving, d / big_t**2 * 2 * np.pi * np.sin(2 * np.pi * tau), 0.0)
    return q, qd, qdd


# The drive-level outputs of a mechanism file's FMU compared with the built-in's golden run (its
# body outputs are in the file's frames, tests/it/fmi2_file.rs compares those).
FILE_GOLDEN_OUTPUTS = ["angle", "speed", "accel", "torque", "kineticEnergy", "potentialEnergy"]


# validate_fmu's time grows faster than the number of variables (50 s on Linux for the 4 171
# outputs of hoop12.toml's FMU): larger descriptions are validated by tests/python alone (the same
# modelDescription.xml is in the FMU for both platforms).
VALIDATE_MAX_VARIABLES = 1000


def task_files(c):
    """The FMUs of the example mechanism files (resources/mechanism.toml read by the binary):
    validate_fmu, the platforms they declare, each one's default experiment under its file's
    scenario (every Real output), and sle3.toml's FMU under the golden run's inputs of the
    built-in triple-SLE."""
    report = {}
    for path, doc in example_files():
        ident = doc["name"]
        md = c.model(ident)
        de = md.defaultExperiment
        t = np.arange(0.0, float(de.stopTime) + 0.5 * float(de.stepSize), float(de.stepSize))
        drive, sc = doc["drive"], doc.get("scenario", {})
        q, qd, qdd = cycloid(drive["angle"], sc.get("to", drive["max"]), sc.get("duration", 10.0), t)
        sig = np.array(list(zip(t, q, qd, qdd)), dtype=[(n, np.float64) for n in GOLDEN_INPUTS])
        outputs = real_outputs(md)
        res = simulate_fmu(c.fmu(ident), fmi_type="CoSimulation", input=sig, output=outputs)
        c.save(f"file_{ident}", np.column_stack([res["time"]] + [res[n] for n in outputs]))
        report[ident] = {
            "file": path.name,
            "validate": validate_fmu(c.fmu(ident)) if len(md.modelVariables) <= VALIDATE_MAX_VARIABLES else None,
            "supported": sorted(supported_platforms(c.fmu(ident))),
            "outputs": ["time"] + outputs,
        }
        if path.name == "sle3.toml":
            header, rows = read_golden("TripleSLE")
            sig = np.zeros(len(rows), dtype=[(n, np.float64) for n in GOLDEN_INPUTS])
            for n in GOLDEN_INPUTS:
                sig[n] = rows[:, header.index(n)]
            h = rows[1, 0] - rows[0, 0]
            res = simulate_fmu(
                c.fmu(ident),
                fmi_type="CoSimulation",
                input=sig,
                start_time=rows[0, 0],
                stop_time=rows[-1, 0],
                step_size=h,
                output_interval=h,
                output=FILE_GOLDEN_OUTPUTS,
            )
            c.save("file_golden", np.column_stack([res["time"]] + [res[n] for n in FILE_GOLDEN_OUTPUTS]))
            report["golden"] = {"fmu": ident, "outputs": ["time"] + FILE_GOLDEN_OUTPUTS}
    c.dump("files", report)


COUPLING_STOP = 120.0


def task_couple(c):
    """examples/attitude_coupling.py's default run: the spring-deployed hoop on the bus, both FMUs'
    binaries of this side, effector wiring, Gauss-Seidel at 10 ms, over the whole deployment."""
    sys.path.insert(0, str(ROOT / "examples"))
    from attitude_coupling import run_coupled, total_momentum

    res = run_coupled(drive="spring", stop=COUPLING_STOP, hoop_fmu=Path(c.fmu("DoubleHoopTruss")), bus_fmu=Path(c.fmu(BUS)))
    p, h = total_momentum(res)
    names = sorted(res)
    c.save("couple", np.column_stack([res[n] for n in names] + [p, h]))
    c.dump("couple", names + [f"P_total[{i}]" for i in (1, 2, 3)] + [f"H_total[{i}]" for i in (1, 2, 3)])


TASKS = {f.__name__[5:]: f for f in (task_platform, task_validate, task_golden, task_bus, task_torque, task_state, task_bad, task_threads, task_couple, task_files)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fmus", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--peer")
    ap.add_argument("tasks", nargs="+", choices=sorted(TASKS))
    a = ap.parse_args()
    c = Ctx(a.fmus, a.out, a.peer)
    c.out.mkdir(parents=True, exist_ok=True)
    for t in a.tasks:
        TASKS[t](c)
        print(f"worker: {t} done", flush=True)


if __name__ == "__main__":
    main()
