"""The coupled bus + hoop's total momentum over the whole spring deployment (latch included) and
the cycloidal one, at four communication steps, for one or more coupling schemes: the worst
|H_total| and |P_total| over the run with the observed orders, |H_total| just before and after the
latch and at the end, and the bus's rate at the end.

After the latch bus + hoop is one rigid body whose momenta should be 0 (free-floating, at rest at
t = 0), so the bus's rate after it should be 0: with the mean wiring (issue 12) it converges
there; with the sampled one (issue 6) it tends to 6.6e-5 rad/s, because the latch's impulse never
reaches the bus.

usage: .venv/bin/python scripts/latch_coupling.py [--drive spring|cycloidal] [--schemes S1,S2]
       [--stop 56] [--steps 0.04,0.02,0.01,0.005]
"""

import argparse
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "examples"))
import attitude_coupling as ac  # noqa: E402


def momentum_rows(drive, h, stop, scheme):
    """The figures of one run (see the module docs)."""
    res = ac.run_coupled(drive, h=h, stop=stop, scheme=scheme)
    p_tot, h_tot = ac.total_momentum(res)
    hn, pn = np.linalg.norm(h_tot, axis=1), np.linalg.norm(p_tot, axis=1)
    th = res["hoop.angle"]
    row = {
        "worst_h": hn.max(),
        "worst_p": pn.max(),
        "end_h": hn[-1],
        "omega_end": np.linalg.norm(ac.col(res, "bus", "omega", 3)[-1]),
        "h_mech": np.linalg.norm(ac.col(res, "hoop", "angularMomentum", 3), axis=1).max(),
        "t_latch": None,
    }
    if drive == "spring" and th.max() > ac.THETA1:
        k = int(np.nonzero(th >= th.max() - ac.LATCH_ANGLE_TOL)[0][0])  # the first latched row
        row.update(t_latch=res["time"][k], before_h=hn[k - 1], after_h=hn[k])
    return row


def table(drive, scheme, steps, stop):
    rows = [momentum_rows(drive, h, stop, scheme) for h in steps]
    print(f"\n{drive}, {scheme}, {stop:g} s (free-floating, g = 0): largest |H_total| (N·m·s) and |P_total| (N·s) over the run")
    head = f"{'h (ms)':>7} {'max|H|':>10} {'order':>6} {'max|P|':>10} {'order':>6} {'|H| end':>10} {'bus |ω| end':>12}"
    if drive == "spring":
        head += f" {'t_latch':>8} {'|H| before':>11} {'|H| after':>10}"
    print(head)
    for k, (h, r) in enumerate(zip(steps, rows)):
        oh = f"{math.log2(rows[k - 1]['worst_h'] / r['worst_h']):6.2f}" if k else " " * 6
        op = f"{math.log2(rows[k - 1]['worst_p'] / r['worst_p']):6.2f}" if k else " " * 6
        line = f"{h * 1e3:7.3g} {r['worst_h']:10.3e} {oh} {r['worst_p']:10.3e} {op} {r['end_h']:10.3e} {r['omega_end']:12.3e}"
        if r["t_latch"] is not None:
            line += f" {r['t_latch']:8.2f} {r['before_h']:11.3e} {r['after_h']:10.3e}"
        print(line)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--drive", choices=["spring", "cycloidal"], default="spring")
    parser.add_argument("--schemes", default="mean-gauss-seidel,effector-gauss-seidel")
    parser.add_argument("--stop", type=float, default=None, help="default: 56 s (spring), 120 s (cycloidal)")
    parser.add_argument("--steps", default="0.04,0.02,0.01,0.005")
    args = parser.parse_args()
    stop = args.stop or (56.0 if args.drive == "spring" else 120.0)
    steps = [float(x) for x in args.steps.split(",")]
    for scheme in args.schemes.split(","):
        table(args.drive, scheme, steps, stop)


if __name__ == "__main__":
    main()
