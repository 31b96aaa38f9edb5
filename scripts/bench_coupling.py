"""Benchmark of the coupled bus + hoop deployment through fmpy (issue 6: 120 s at 10 ms steps in
under 5 s of wall time; see BENCHMARKS.md, section "Attitude coupling").

Three runs of the same co-simulation (examples/attitude_coupling.py, spring drive, its default
interface-Jacobian scheme):

1. `run_coupled` as the example runs it, untimed: the wall time of the whole run.
2. the same with time.perf_counter around every fmpy call (FMU2Slave.doStep/getReal/setReal):
   the time spent in those calls per (instance, call), the rest being the master's own Python.
3. the same loop with the FMI calls made on the ctypes functions fmpy loaded (fmi2DoStep,
   fmi2GetReal, fmi2SetReal; value-reference and value arrays allocated once), timed the same
   way: what the FMUs themselves take (plus one ctypes call each); the difference to (2) is
   fmpy's wrapper (array conversion, status check, list building).

usage: .venv/bin/python scripts/bench_coupling.py [--stop 120] [--step 0.01] [--repeat 3]
"""

import argparse
import ctypes
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "examples"))
import attitude_coupling as ac  # noqa: E402


def native_loop(h, stop, timers, scheme=ac.DEFAULT_SCHEME):
    """run_coupled's loop (spring, `scheme`), with the FMI calls made on the ctypes functions fmpy
    loaded (FMU2Slave._functions: no Python wrapper, no status check beyond ours) and arrays
    allocated once."""
    import numpy as np

    wiring, order = ac.SCHEMES[scheme]
    src_names, dst_names = ac.wiring_ports(wiring)
    hoop = ac.Slave(ac.HOOP_FMU, "hoop", {"driveMode": 1}, ac.SPRING)
    bus = ac.Slave(ac.BUS_FMU, "bus")

    def arrays(slave, names):
        refs = slave.refs(names)
        return (ctypes.c_uint * len(refs))(*refs), len(refs), (ctypes.c_double * len(refs))()

    h_out, b_out = arrays(hoop, ac.HOOP_OUT), arrays(bus, ac.BUS_OUT)
    h_in, b_in = arrays(hoop, ac.BASE_IN), arrays(bus, dst_names)
    hc, bc = hoop.fmu.component, bus.fmu.component
    get_h, get_b = hoop.fmu._functions["fmi2GetReal"], bus.fmu._functions["fmi2GetReal"]
    set_h, set_b = hoop.fmu._functions["fmi2SetReal"], bus.fmu._functions["fmi2SetReal"]
    step_h, step_b = hoop.fmu._functions["fmi2DoStep"], bus.fmu._functions["fmi2DoStep"]
    src = [ac.HOOP_OUT.index(x) for x in src_names]
    nm, nl = len(ac.BUS_MOTION), len(src)
    if order == "interface-jacobian":
        bp = {k: float(v) for k, v in bus.start.items() if v is not None}
        ij = ac.InterfaceJacobian(bp["mass"], ac.ac_inertia([bp[f"inertia[{i}]"] for i in range(1, 7)]), np.array([bp[f"attach[{i}]"] for i in (1, 2, 3)]))
        i_mass, i_com, i_inertia = ac.HOOP_OUT.index("mass"), ac.HOOP_OUT.index("com[1]"), ac.HOOP_OUT.index("inertia[1]")
        x_h, w_b = np.zeros(6), np.zeros(6)
    pc = time.perf_counter
    acc = dict.fromkeys(["hoop setReal", "hoop doStep", "hoop getReal", "bus setReal", "bus doStep", "bus getReal"], 0.0)
    get_h(hc, h_out[0], h_out[1], h_out[2])
    get_b(bc, b_out[0], b_out[1], b_out[2])
    yh, yb = h_out[2], b_out[2]
    n = int(round(stop / h))
    t_start = pc()
    for k in range(n):
        t = k * h
        if order == "interface-jacobian":
            lh, lb = list(yh), list(yb)
            x, w = ij.solve(lh[i_mass], lh[i_com : i_com + 3], ac.ac_inertia(lh[i_inertia : i_inertia + 6]), np.array([lh[j] for j in src]), x_h, np.array(lb[6:9] + lb[3:6]), w_b)
            x_h, w_b = x, w
            for j, v in enumerate([*lb[0:3], *x[3:], *x[:3]]):
                h_in[2][j] = v
            for j in range(nl):
                b_in[2][j] = w[j]
        else:
            for j in range(nm):
                h_in[2][j] = yb[j]
            if order == "jacobi":
                for j in range(nl):
                    b_in[2][j] = yh[src[j]]
        t0 = pc()
        ok = set_h(hc, h_in[0], h_in[1], h_in[2]) == 0
        t1 = pc()
        acc["hoop setReal"] += t1 - t0
        if order != "gauss-seidel":
            ok &= set_b(bc, b_in[0], b_in[1], b_in[2]) == 0
            acc["bus setReal"] += pc() - t1
        t0 = pc()
        ok &= step_h(hc, t, h, 1) == 0
        t1 = pc()
        ok &= get_h(hc, h_out[0], h_out[1], h_out[2]) == 0
        t2 = pc()
        acc["hoop doStep"] += t1 - t0
        acc["hoop getReal"] += t2 - t1
        if order == "gauss-seidel":
            for j in range(nl):
                b_in[2][j] = yh[src[j]]
            t0 = pc()
            ok &= set_b(bc, b_in[0], b_in[1], b_in[2]) == 0
            acc["bus setReal"] += pc() - t0
        t0 = pc()
        ok &= step_b(bc, t, h, 1) == 0
        t1 = pc()
        ok &= get_b(bc, b_out[0], b_out[1], b_out[2]) == 0
        t2 = pc()
        acc["bus doStep"] += t1 - t0
        acc["bus getReal"] += t2 - t1
        if not ok:
            raise RuntimeError(f"an FMI call failed at t = {t}")
    total = pc() - t_start
    angle = h_out[2][ac.HOOP_OUT.index("angle")]
    hoop.close()
    bus.close()
    timers.update(acc)
    return total, angle


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stop", type=float, default=120.0)
    parser.add_argument("--step", type=float, default=0.01)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--scheme", choices=list(ac.SCHEMES), default=ac.DEFAULT_SCHEME)
    args = parser.parse_args()
    n = int(round(args.stop / args.step))
    print(f"coupled bus + hoop (spring, {args.scheme}), {args.stop:g} s at {args.step * 1e3:g} ms = {n} steps; best of {args.repeat}")
    n_bus_in = len(ac.wiring_ports(ac.SCHEMES[args.scheme][0])[1])
    print(f"hoop: set {len(ac.BASE_IN)} + doStep + get {len(ac.HOOP_OUT)} Reals per step; bus: set {n_bus_in} + doStep + get {len(ac.BUS_OUT)}")

    best = min(_timed(lambda: ac.run_coupled("spring", h=args.step, stop=args.stop, scheme=args.scheme)) for _ in range(args.repeat))
    print(f"1. run_coupled (the example's loop): {best:.3f} s wall, {best / n * 1e6:.1f} us per step")

    runs = []
    for _ in range(args.repeat):
        timers = {}
        wall = _timed(lambda: ac.run_coupled("spring", h=args.step, stop=args.stop, scheme=args.scheme, timers=timers))
        runs.append((wall, timers))
    wall, timers = min(runs, key=lambda x: x[0])
    inside = sum(timers.values())
    print(f"2. the same with every fmpy call timed: {wall:.3f} s wall; in fmpy calls {inside:.3f} s, master's own Python {wall - inside:.3f} s")
    for key in sorted(timers):
        print(f"   {key[0]:5} {key[1]:8} {timers[key]:7.3f} s  {timers[key] / n * 1e6:7.1f} us per step")

    nat = []
    for _ in range(args.repeat):
        nt = {}
        total, angle = native_loop(args.step, args.stop, nt, args.scheme)
        nat.append((total, nt, angle))
    total, nt, angle = min(nat, key=lambda x: x[0])
    inside_n = sum(nt.values())
    print(f"3. raw ctypes calls, arrays allocated once: {total:.3f} s wall; in the FMUs {inside_n:.3f} s (final angle {angle:.9f} rad)")
    for key in sorted(nt):
        print(f"   {key:13} {nt[key]:7.3f} s  {nt[key] / n * 1e6:7.1f} us per step")
    print(f"split of run 2: FMUs {inside_n:.3f} s, fmpy wrappers {inside - inside_n:.3f} s, master Python {wall - inside:.3f} s")


def _timed(f):
    t0 = time.perf_counter()
    f()
    return time.perf_counter() - t0


if __name__ == "__main__":
    main()
