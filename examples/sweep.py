"""Design study on Dask: the double-hoop truss's spring deployment on the spacecraft bus, swept
over the drive model (spring preload x damping x Coulomb friction, or a Monte Carlo over them).

Each point is one coupled run of examples/attitude_coupling.py (`run_coupled`: the hoop
torque-driven by its preloaded damped spring from 10 deg at rest, latching at phi, on the free-
floating SpacecraftBus, its default wiring and scheme), and reports:

- `latch_time_s`: the first communication point at which the hoop is latched at phi (to the
  communication step), NaN if it did not latch before `--stop`;
- `latch_energy_J`: the kinetic energy the latch absorbs (the hoop's `latchEnergy`);
- `peak_interface_torque_Nm`: the largest |base.torque| on the bus over the run;
- `latch_attitude_change_deg`, `final_attitude_change_deg`: the rotation angle of the bus's
  attitude from its start at the latch and at `--stop` (the bus keeps a small rate after the
  latch: docs/coupling.md);
- `final_bus_rate_rad_s`, `events`, `deployed`, and `error`: empty, or why the point failed (a
  bad parameter is refused by the FMU: the point is reported, the sweep goes on).

It follows fmpy's parameter-variation pattern (fmpy/examples/parameter_variation.py): the points
are split into partitions, each partition is one task that instantiates each FMU once and calls
fmi2Reset between its points. The tasks run on a `dask.distributed` cluster: by default a
LocalCluster of processes (one single-threaded worker per core, no dashboard), or any running
cluster with `--scheduler tcp://HOST:PORT`. The FMU files are shipped to the workers with the
tasks (scattered once, written to a worker-local directory), and so are this module and the
example modules it uses (`Client.upload_file`): nothing is assumed on a shared disk.
`--serial` runs the same partition function in this process, without Dask (the reference the
test compares with, bit for bit).

Writes into `--out` (default out/sweep/): sweep.csv (one row per point, floats in shortest
round-trip form) and sweep.png (latch energy, peak interface torque and the bus's attitude change
at the latch against latch time: what a faster deployment costs). Run after `cargo xtask fmu`:

    .venv/bin/python examples/sweep.py                                # the default 4 x 3 x 2 grid
    .venv/bin/python examples/sweep.py --preload 0.4,0.8 --damping 2 --coulomb 0,0.1
    .venv/bin/python examples/sweep.py --monte-carlo 64 --seed 1
    .venv/bin/python examples/sweep.py --scheduler tcp://10.0.0.5:8786  # an existing cluster
"""

import argparse
import atexit
import ctypes
import hashlib
import importlib
import itertools
import math
import os
import shutil
import sys
import tempfile
import time
import zipfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import attitude_coupling as ac  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = Path(__file__).resolve().parent
# The modules a worker imports to run a partition (shipped with Client.upload_file).
MODULES = ["cosim_files.py", "attitude_coupling.py", "sweep.py"]

# The swept drive-model parameters: name -> (unit, default grid, Monte Carlo range). The other
# drive-model parameters are attitude_coupling.SPRING's.
AXES = {
    "spring_preload": ("N.m", [0.3, 0.4, 0.6, 0.8], (0.3, 1.0)),
    "damping": ("N.m.s/rad", [1.0, 2.0, 4.0], (0.5, 4.0)),
    "coulomb": ("N.m", [0.0, 0.1], (0.0, 0.15)),
}
# The figures of a point, in table order (module docs); `error` ends a row.
FIGURES = [
    "deployed",
    "latch_time_s",
    "latch_energy_J",
    "peak_interface_torque_Nm",
    "latch_attitude_change_deg",
    "final_attitude_change_deg",
    "final_bus_rate_rad_s",
    "events",
]
# The hoop's outputs read once, at the end of a point (the last end-stop event).
HOOP_FINAL_REALS = ["latchEnergy"]
# The hoop is latched once its angle is within this of phi (rad): the latched hoop sits at phi
# to rounding (sigma = sqrt(phi - theta) = 0), while one communication step before the latch it
# is at least ~1e-6 rad away.
LATCH_TOL = 1e-9


class LoggedSlave(ac.Slave):
    """attitude_coupling's Slave on one FMU instance that lives across the points of a partition
    (fmpy's pattern): `begin` resets and initializes it for a point, `close` ends the point
    (fmi2Terminate; the instance lives on), `free` ends the instance. The FMU's log messages are
    kept (in _LOG), so that a failed point can say why."""

    def __init__(self, fmu_path, name):
        from fmpy import read_model_description
        from fmpy.fmi2 import FMU2Slave

        md = read_model_description(str(fmu_path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.start = {v.name: v.start for v in md.modelVariables}
        self.unzipdir = unzip(fmu_path)
        # a name of its own: the FMU's log messages reach one logger per process (module docs)
        self.instance_name = f"{name}#{next(_INSTANCES)}"
        self.fmu = FMU2Slave(
            guid=md.guid, unzipDirectory=self.unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=self.instance_name
        )
        self.name = name
        self.timers = None
        self.fmu.instantiate(callbacks=logging_callbacks())

    def begin(self, integers=None, reals=None):
        _LOG.pop(self.instance_name, None)
        self.fmu.reset()
        self.fmu.setupExperiment(startTime=0.0)
        if integers:
            self.fmu.setInteger(self.refs(integers), list(integers.values()))
        if reals:
            self.fmu.setReal(self.refs(reals), [float(x) for x in reals.values()])
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def close(self):
        self.fmu.terminate()

    def free(self):
        # fmi2FreeInstance only: the shared library stays loaded for the process's next partition
        self.fmu.fmi2FreeInstance(self.fmu.component)
        _LOG.pop(self.instance_name, None)


# Per process: the FMUs' log messages by instance name, [(status, message)], and the callbacks
# that collect them. One set of callbacks: fmpy's native proxy, which formats the variadic message,
# keeps one Python logger per process, so the instance name tells whose message it is.
_LOG = {}
_CALLBACKS = []
_INSTANCES = itertools.count()


def logging_callbacks():
    """fmi2CallbackFunctions whose logger files (status, message) under the instance's name in
    _LOG (made once per process)."""
    if _CALLBACKS:
        return _CALLBACKS[0]
    from fmpy.fmi2 import (
        fmi2CallbackAllocateMemoryTYPE,
        fmi2CallbackFreeMemoryTYPE,
        fmi2CallbackFunctions,
        fmi2CallbackLoggerTYPE,
    )
    from fmpy.logging import addLoggerProxy

    def logger(component, instance, status, category, message):
        _LOG.setdefault(instance.decode("utf-8", "replace"), []).append((status, message.decode("utf-8", "replace")))

    libc = ctypes.CDLL(None)
    libc.calloc.restype, libc.calloc.argtypes = ctypes.c_void_p, [ctypes.c_size_t, ctypes.c_size_t]
    libc.free.argtypes = [ctypes.c_void_p]
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(libc.calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(libc.free)
    addLoggerProxy(ctypes.byref(cb))
    _CALLBACKS.append(cb)
    return cb


# Per process: FMU file -> its unzipped directory (each FMU is unzipped, and its binary loaded,
# once per worker process, however many partitions the process runs).
_UNZIPPED = {}


def unzip(fmu_path):
    key = str(fmu_path)
    if key not in _UNZIPPED:
        d = tempfile.mkdtemp(prefix="screwfmu-sweep-")
        atexit.register(shutil.rmtree, d, True)  # the process's copy, removed when it exits
        with zipfile.ZipFile(fmu_path) as z:
            z.extractall(d)
        _UNZIPPED[key] = d
    return _UNZIPPED[key]


def local_fmus(shipped):
    """The shipped FMUs {name: (sha256, bytes)} as files on this machine: written once per
    content into the temporary directory, so a worker needs no shared disk."""
    paths = {}
    for name, (digest, data) in shipped.items():
        d = Path(tempfile.gettempdir()) / f"screwfmu-sweep-{digest[:16]}"
        path = d / f"{name}.fmu"
        if not path.exists():
            d.mkdir(parents=True, exist_ok=True)
            tmp = d / f".{name}.{os.getpid()}.tmp"
            tmp.write_bytes(data)
            tmp.replace(path)
        paths[name] = path
    return paths


def ship(fmus):
    """{name: (sha256, bytes)} of FMU files {name: path}: what the tasks carry."""
    out = {}
    for name, path in fmus.items():
        data = Path(path).read_bytes()
        out[name] = (hashlib.sha256(data).hexdigest(), data)
    return out


class Pool:
    """The instances of one partition: `run_coupled`'s `make_slave`, which hands out this
    partition's instance of an FMU, reset and initialized for the point."""

    def __init__(self):
        self.slaves = {}

    def __call__(self, fmu_path, name, integers=None, reals=None, timers=None):
        key = str(fmu_path)
        if key not in self.slaves:
            self.slaves[key] = LoggedSlave(fmu_path, name)
        s = self.slaves[key]
        s.begin(integers, reals)
        return s

    def messages(self):
        """The FMUs' error and warning messages of the current point."""
        return [f"{s.name}: {m}" for s in self.slaves.values() for status, m in _LOG.get(s.instance_name, []) if status >= 1]

    def discard(self):
        """Frees every instance (after a failed point: the next point gets fresh ones)."""
        for s in self.slaves.values():
            try:
                s.free()
            except Exception:  # an instance an FMU declared fatal still frees; nothing else to do
                pass
        self.slaves.clear()


def run_point(point, pool, fmus, config):
    """One design point -> its table row (module docs)."""
    params = {k: point[k] for k in AXES}
    row = {"index": point["index"], **params}
    try:
        res = ac.run_coupled(
            "spring",
            h=config["step"],
            stop=config["stop"],
            hoop_params=params,
            hoop_fmu=fmus["DoubleHoopTruss"],
            bus_fmu=fmus["SpacecraftBus"],
            make_slave=pool,
        )
        hoop = pool.slaves[str(fmus["DoubleHoopTruss"])]
        final = dict(zip(HOOP_FINAL_REALS, hoop.get(hoop.refs(HOOP_FINAL_REALS))))
        deployed = bool(hoop.fmu.getBoolean(hoop.refs(["deployed"]))[0])
        events = int(hoop.fmu.getInteger(hoop.refs(["events"]))[0])
        phi = float(hoop.start["phi"])
        angle = res["hoop.angle"]
        latched = np.nonzero(angle >= phi - LATCH_TOL)[0]
        torque = np.linalg.norm(ac.col(res, "hoop", "base.torque", 3), axis=1)
        attitude = np.degrees(ac.attitude_angle(res))
        row.update(
            deployed=deployed,
            latch_time_s=float(res["time"][latched[0]]) if len(latched) else math.nan,
            latch_energy_J=float(final["latchEnergy"]) if deployed else math.nan,
            peak_interface_torque_Nm=float(torque.max()),
            latch_attitude_change_deg=float(attitude[latched[0]]) if len(latched) else math.nan,
            final_attitude_change_deg=float(attitude[-1]),
            final_bus_rate_rad_s=float(np.linalg.norm(ac.col(res, "bus", "omega", 3)[-1])),
            events=events,
            error="",
        )
    except Exception as e:  # a refused parameter, a failed step: reported in the row
        why = "; ".join(pool.messages()[-2:])
        row.update({f: math.nan for f in FIGURES}, deployed=False, events=-1)
        row["error"] = f"{type(e).__name__}: {e}" + (f" ({why})" if why else "")
        pool.discard()
    return row


def run_partition(points, shipped, config):
    """fmpy's pattern: one instance of each FMU for the partition, fmi2Reset between points."""
    fmus = local_fmus(shipped)
    pool = Pool()
    try:
        return [run_point(p, pool, fmus, config) for p in points]
    finally:
        pool.discard()


def grid(axes):
    """Full factorial design over {name: values}, in row-major order of AXES."""
    points = [{}]
    for name in AXES:
        points = [{**p, name: float(v)} for p in points for v in axes[name]]
    return [{"index": i, **p} for i, p in enumerate(points)]


def monte_carlo(n, seed):
    """n points drawn uniformly over AXES's ranges (numpy's default generator, `seed`)."""
    rng = np.random.default_rng(seed)
    cols = {name: rng.uniform(lo, hi, n) for name, (_, _, (lo, hi)) in AXES.items()}
    return [{"index": i, **{k: float(v[i]) for k, v in cols.items()}} for i in range(n)]


def partitions(points, n):
    """`points` in n contiguous chunks of near-equal size (none empty)."""
    n = max(1, min(n, len(points)))
    bounds = np.linspace(0, len(points), n + 1).round().astype(int)
    return [points[a:b] for a, b in zip(bounds[:-1], bounds[1:])]


def run_serial(points, fmus, config, n_partitions=1):
    """The sweep in this process, partition by partition (no Dask)."""
    shipped = ship(fmus)
    rows = []
    for part in partitions(points, n_partitions):
        rows += run_partition(part, shipped, config)
    return rows


def run_dask(points, fmus, config, client, n_partitions, progress=True):
    """The sweep on a dask.distributed `client`: one task per partition; the FMUs scattered to
    every worker once, the modules uploaded."""
    from dask.distributed import as_completed

    # saved into every worker's directory, which is on its sys.path (load=False: nothing is
    # imported or reloaded on upload, neither on the workers nor in a LocalCluster's scheduler,
    # which lives in this process)
    for m in MODULES:
        client.upload_file(str(EXAMPLES / m), load=False)
    [shipped] = client.scatter([ship(fmus)], broadcast=True, hash=False)
    parts = partitions(points, n_partitions)
    futures = [client.submit(run_partition, p, shipped, config, pure=False) for p in parts]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(points), unit="point", desc="sweep", file=sys.stderr)
    rows = []
    for f in as_completed(futures):
        part = f.result()
        rows += part
        if bar is not None:
            bar.update(len(part))
    if bar is not None:
        bar.close()
    return sorted(rows, key=lambda r: r["index"])


def local_cluster(n_workers):
    """A LocalCluster of processes, one single-threaded worker per core, no dashboard."""
    from dask.distributed import LocalCluster

    return LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True, dashboard_address=None)


COLUMNS = ["index", *AXES, *FIGURES, "error"]


def fmt(x):
    if isinstance(x, bool):
        return str(x).lower()
    if isinstance(x, float):
        return repr(x)
    if isinstance(x, str):
        return '"' + x.replace('"', '""') + '"' if any(c in x for c in ',"\n') else x
    return str(x)


def write_csv(path, rows):
    with open(path, "w") as f:
        f.write(",".join(COLUMNS) + "\n")
        for r in rows:
            f.write(",".join(fmt(r[c]) for c in COLUMNS) + "\n")


def plot(path, rows, title):
    """Latch energy, peak interface torque and final attitude change against latch time, one
    line per (damping, coulomb) over the preload (grid) or a scatter coloured by preload."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [r for r in rows if not r["error"] and r["deployed"]]
    ys = [
        ("latch_energy_J", "energy absorbed by the latch (J)"),
        ("peak_interface_torque_Nm", "peak interface torque on the bus (N·m)"),
        ("latch_attitude_change_deg", "bus attitude change at the latch (deg)"),
    ]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
    series = {}
    for r in ok:
        series.setdefault((r["damping"], r["coulomb"]), []).append(r)
    is_grid = all(len(s) > 1 for s in series.values()) and len(series) <= 12
    for ax, (key, label) in zip(axes, ys):
        if is_grid:
            for (d, c), s in sorted(series.items()):
                s = sorted(s, key=lambda r: r["spring_preload"])
                ax.plot([r["latch_time_s"] for r in s], [r[key] for r in s], "o-", ms=4, label=f"damping {d:g}, Coulomb {c:g}")
        else:
            sc = ax.scatter([r["latch_time_s"] for r in ok], [r[key] for r in ok], c=[r["spring_preload"] for r in ok], s=14, cmap="viridis")
        ax.set_xlabel("latch time (s)")
        ax.set_ylabel(label)
        ax.ticklabel_format(axis="y", useOffset=False)
        ax.grid(alpha=0.3)
    if is_grid:
        axes[0].legend(fontsize=7, title="preload rises along each line", title_fontsize=7)
    else:
        fig.colorbar(sc, ax=axes[-1], label="spring preload (N·m)")
    failed = len(rows) - len(ok)
    fig.suptitle(title + (f" ({failed} of {len(rows)} points failed or did not latch)" if failed else ""))
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def floats(text):
    return [float(x) for x in text.split(",") if x.strip()]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--preload", type=floats, default=AXES["spring_preload"][1], help="spring_preload values (N·m), comma-separated")
    parser.add_argument("--damping", type=floats, default=AXES["damping"][1], help="damping values (N·m·s/rad)")
    parser.add_argument("--coulomb", type=floats, default=AXES["coulomb"][1], help="coulomb values (N·m)")
    parser.add_argument("--monte-carlo", type=int, metavar="N", help="N random points over the ranges instead of the grid")
    parser.add_argument("--seed", type=int, default=0, help="Monte Carlo seed (default 0)")
    parser.add_argument("--step", type=float, default=0.02, help="communication step (s), default 0.02")
    parser.add_argument("--stop", type=float, default=120.0, help="stop time (s), default 120")
    parser.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="an existing dask.distributed scheduler (default: a LocalCluster)")
    parser.add_argument("--workers", type=int, default=os.cpu_count(), help="LocalCluster workers (default: the cores)")
    parser.add_argument("--partitions", type=int, help="tasks (default: 4 per worker, at most one per point)")
    parser.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--out", default=str(ROOT / "out" / "sweep"))
    args = parser.parse_args()
    fmus = {"DoubleHoopTruss": ac.HOOP_FMU, "SpacecraftBus": ac.BUS_FMU}
    for f in fmus.values():
        if not f.exists():
            raise SystemExit(f"{f} missing: run `cargo xtask fmu` first")
    if args.monte_carlo is not None:
        points = monte_carlo(args.monte_carlo, args.seed)
        design = f"Monte Carlo, {args.monte_carlo} points, seed {args.seed}"
    else:
        points = grid({"spring_preload": args.preload, "damping": args.damping, "coulomb": args.coulomb})
        design = f"grid {len(args.preload)} preloads x {len(args.damping)} dampings x {len(args.coulomb)} Coulomb frictions"
    config = {"step": args.step, "stop": args.stop}
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.serial:
        where = "serial"
        t0 = time.perf_counter()
        rows = run_serial(points, fmus, config)
        wall = time.perf_counter() - t0
    else:
        from dask.distributed import Client

        t_start = time.perf_counter()
        cluster = None if args.scheduler else local_cluster(args.workers)
        with Client(args.scheduler or cluster) as client:
            n_workers = len(client.scheduler_info()["workers"])
            where = f"{n_workers} Dask workers at {client.scheduler.address}"
            if cluster is not None:
                where += f" (LocalCluster started in {time.perf_counter() - t_start:.1f} s)"
            n_parts = args.partitions or 4 * max(1, n_workers)
            t0 = time.perf_counter()
            # the module `sweep`, not __main__: its tasks are pickled by reference to the module
            # the workers import from the uploaded file
            module = importlib.import_module("sweep")
            rows = module.run_dask(points, fmus, config, client, n_parts, progress=not args.no_progress)
            wall = time.perf_counter() - t0
        if cluster is not None:
            cluster.close()
    write_csv(out / "sweep.csv", rows)
    title = f"DoubleHoopTruss spring deployment on SpacecraftBus: {design}, h = {args.step * 1e3:g} ms"
    plot(out / "sweep.png", rows, title)
    failed = [r for r in rows if r["error"]]
    for r in failed:
        print(f"point {r['index']} failed: {r['error']}")
    latched = [r for r in rows if not r["error"] and r["deployed"]]
    print(f"{design}: {len(rows)} points ({len(latched)} latched, {len(failed)} failed) in {wall:.1f} s on {where}: {len(rows) / wall:.2f} points/s")
    if latched:
        fast = min(latched, key=lambda r: r["latch_time_s"])
        print(
            f"fastest latch: {fast['latch_time_s']:.2f} s (preload {fast['spring_preload']:g}, damping {fast['damping']:g}, Coulomb {fast['coulomb']:g}): "
            f"latch energy {fast['latch_energy_J']:.3e} J, peak interface torque {fast['peak_interface_torque_Nm']:.3g} N·m, "
            f"bus attitude change {fast['latch_attitude_change_deg']:.3f} deg at the latch ({fast['final_attitude_change_deg']:.3f} at the end)"
        )
    print(f"wrote {out}/sweep.{{csv,png}}")


if __name__ == "__main__":
    main()
