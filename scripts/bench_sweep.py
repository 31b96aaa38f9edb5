"""The sweep benchmark (BENCHMARKS.md, section "Design sweep on Dask"): the same design points of
examples/sweep.py run serially in this process, on a LocalCluster of 1 worker and of 2 workers;
points per second of the sweep itself (the cluster's start-up timed apart), the CPU time the
sweep took (this process serially, the worker processes' on the clusters: on a machine shared with
other work the wall time measures the neighbours, the CPU time much less), and a check that all
three give the same table bit for bit.

usage: .venv/bin/python scripts/bench_sweep.py [--points 8] [--step 0.02] [--stop 120]
"""

import argparse
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "examples"))

import attitude_coupling as ac  # noqa: E402
import sweep  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=8, help="Monte Carlo points (seed 0), default 8")
    parser.add_argument("--step", type=float, default=0.02)
    parser.add_argument("--stop", type=float, default=120.0)
    args = parser.parse_args()
    from dask.distributed import Client

    fmus = {"DoubleHoopTruss": ac.HOOP_FMU, "SpacecraftBus": ac.BUS_FMU}
    points = sweep.monte_carlo(args.points, 0)
    config = {"step": args.step, "stop": args.stop}
    print(f"{len(points)} points, h = {args.step} s, {args.stop} s each; load average {os.getloadavg()[0]:.1f} at the start")
    t0, c0 = time.perf_counter(), time.process_time()
    reference = sweep.run_serial(points, fmus, config)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    print(
        f"serial (this process, one instance pair, fmi2Reset between points): {wall:.1f} s, {len(points) / wall:.3f} points/s; "
        f"CPU {cpu:.1f} s, {cpu / len(points):.2f} s per point"
    )
    for n in (1, 2):
        t0 = time.perf_counter()
        cluster = sweep.local_cluster(n)
        with Client(cluster) as client:
            up = time.perf_counter() - t0
            c0 = client.run(time.process_time)
            t1 = time.perf_counter()
            rows = sweep.run_dask(points, fmus, config, client, n_partitions=4 * n, progress=False)
            wall = time.perf_counter() - t1
            c1 = client.run(time.process_time)
            cpu = sum(c1[w] - c0[w] for w in c0)
        cluster.close()
        same = [[sweep.fmt(r[c]) for c in sweep.COLUMNS] for r in rows] == [[sweep.fmt(r[c]) for c in sweep.COLUMNS] for r in reference]
        print(
            f"LocalCluster, {n} worker(s), {4 * n} partitions: start-up {up:.1f} s, sweep {wall:.1f} s, "
            f"{len(points) / wall:.3f} points/s; workers' CPU {cpu:.1f} s, {cpu / len(points):.2f} s per point; "
            f"table {'identical to' if same else 'DIFFERENT from'} the serial one"
        )
    print(f"load average {os.getloadavg()[0]:.1f} at the end")


if __name__ == "__main__":
    main()
