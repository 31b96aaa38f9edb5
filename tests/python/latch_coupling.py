"""What the latch costs the coupled bus + hoop (spring deployment): the total angular momentum
before and after the latch at several communication steps, and its limit h -> 0.

The hoop's relative motion stops at the latch (theta = phi) within one step; the impulse that
stops it acts on the base, but the bus only sees the hoop's (bias) wrench sampled at the
communication points, so the impulse never reaches it and H_total jumps in the step that holds
the latch. The final approach before it (the chord rates grow like 1/sqrt(phi − theta), the
wrench changes within a step) adds an O(h) error. This script separates the two: H_total at the
last point before the latch (O(h), -> 0), the jump over the latch's step and H_total after it
(both -> the latch's share as h -> 0, Richardson-extrapolated from the two smallest steps,
assuming first order, which the printed differences show). rel = R h + r_O × R p is the part of
H_mech that the hoop's motion relative to the bus carries (about I's origin), what the latch
takes away.

usage: .venv/bin/python tests/python/latch_coupling.py [--scheme S] [--stop 56] [--steps 0.01,0.005,0.0025,0.00125]
"""

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import attitude_coupling as ac  # noqa: E402


def latch_rows(h, stop, scheme):
    res = ac.run_coupled("spring", h=h, stop=stop, scheme=scheme)
    th = res["hoop.angle"]
    k = int(np.nonzero(th >= th.max() - ac.LATCH_ANGLE_TOL)[0][0])  # the first latched row
    if th.max() <= ac.THETA1:
        raise SystemExit(f"h = {h}: not latched by t = {stop}")
    _, H = ac.total_momentum(res)
    R = ac.rotation(ac.col(res, "bus", "quaternion", 4))
    h_rel = np.einsum("nij,nj->ni", R, ac.col(res, "hoop", "angularMomentum", 3))
    p_rel = np.einsum("nij,nj->ni", R, ac.col(res, "hoop", "momentum", 3))
    # the part of H_mech that the hoop's motion relative to the bus carries (about I's origin)
    rel = h_rel + np.cross(ac.col(res, "bus", "attach.position", 3), p_rel)
    return {
        "t_latch": res["time"][k],
        "before": H[k - 1],
        "after": H[k],
        "end": H[-1],
        "omega_end": ac.col(res, "bus", "omega", 3)[-1],
        "h_rel": h_rel[k - 1],
        "p_rel": p_rel[k - 1],
        "rel": rel[k - 1],
        "early": np.linalg.norm(H[res["time"] < res["time"][k] - 1.0], axis=1).max(),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scheme", choices=list(ac.SCHEMES), default=ac.DEFAULT_SCHEME)
    parser.add_argument("--stop", type=float, default=56.0)
    parser.add_argument("--steps", default="0.01,0.005,0.0025,0.00125")
    args = parser.parse_args()
    steps = [float(x) for x in args.steps.split(",")]
    rows = [latch_rows(h, args.stop, args.scheme) for h in steps]
    print(f"spring deployment, {args.scheme}, to {args.stop:g} s; y components in I (x, z are at rounding level: "
          f"largest {max(abs(r[k][i]) for r in rows for k in ('before', 'after', 'end') for i in (0, 2)):.1e})")
    print(f"{'h (ms)':>7} {'t_latch':>9} {'max|H| ≥1 s before':>19} {'H_y before':>11} {'H_y after':>11} {'jump':>10} "
          f"{'H_y end':>11} {'bus ω_y end':>12} {'h_rel,y before':>15} {'|p_rel| before':>15} {'rel_y before':>13}")
    for h, r in zip(steps, rows):
        print(f"{h * 1e3:7.3g} {r['t_latch']:9.5f} {r['early']:19.3e} {r['before'][1]:11.4e} {r['after'][1]:11.4e} "
              f"{r['after'][1] - r['before'][1]:10.4e} {r['end'][1]:11.4e} {r['omega_end'][1]:12.4e} {r['h_rel'][1]:15.4e} "
              f"{np.linalg.norm(r['p_rel']):15.4e} {r['rel'][1]:13.4e}")
    a, b = rows[-2], rows[-1]
    ext = lambda key: 2 * b[key][1] - a[key][1]  # noqa: E731  first-order Richardson
    print(f"h -> 0 (Richardson, {steps[-2] * 1e3:g} and {steps[-1] * 1e3:g} ms): H_y before {ext('before'):.4e}, "
          f"after {ext('after'):.4e}, jump {ext('after') - ext('before'):.4e} N*m*s; bus omega_y after {ext('omega_end'):.3e} rad/s; "
          f"h_rel,y {ext('h_rel'):.4e} N*m*s, rel_y {ext('rel'):.4e} N*m*s")


if __name__ == "__main__":
    main()
