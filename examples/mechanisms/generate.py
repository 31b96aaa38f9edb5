#!/usr/bin/env python3
"""Writes screwfmu mechanism files (SPEC §5) from a few parameters, so that a big mechanism need
not be typed joint by joint. Python 3 standard library only.

    python3 examples/mechanisms/generate.py mast    [--sles 4] [--half-length 0.5] ... > mast.toml
    python3 examples/mechanisms/generate.py ring    [--units 6] [--radius 1.0] ...     > ring.toml
    python3 examples/mechanisms/generate.py bennett [--a 1.0] [--alpha 0.5] ...        > bennett.toml

`mast`: a planar lazy-tongs mast of N scissor-like elements (SLEs) stacked along z, in the x-z
plane, joint axes +y. SLE i (1..N) has bars a<i> and b<i> of length 2l crossing at their
middles at the pivot P<i> on the z axis; the top of a<i> is pinned to the bottom of b<i+1> (joint
R<i>, right, +x) and the top of b<i> to the bottom of a<i+1> (joint L<i>, left). The fixed body
is a1 (a lazy tongs with revolute joints only has no symmetric base, so the mast's axis turns by
half the drive angle as it extends); the world origin is P1. The drive is P1 (b1 relative to a1);
its angle q = 2 psi is the angle between the bars across the horizontal (psi: a bar's angle
above the horizontal): 0 folded flat, pi fully extended (both ends singular).
Bars are slender uniform rods (no inertia about their own axis).

`ring`: a planar ring of N angulated scissor units (Hoberman's angulated elements, "polar
SLEs"), in the x-y plane, joint axes -z. Unit i is two congruent kinked bars p<i>, q<i> (two arms
of length r, included angle pi - 2 pi / N) pinned at their kinks (H<i>); the ends of neighbouring
units are pinned together (O<i> outer, I<i> inner) so that H<i>, O<i>, H<i+1>, I<i> is a rhombus
of side r, and the ring deploys radially, every unit keeping its angle 2 pi / N (You and
Pellegrino, Int. J. Solids Structures 34(15), 1997). The fixed body is p0, the drive H0 (q0
relative to p0) with q = pi - (the rhombi's angle at the pivots): 0 collapsed, pi flat rhombi.
The planar Gruebler-Kutzbach count is -3; the ring's geometry gives DOF 1.

`bennett`: Bennett's spatial 4R linkage with link lengths a, b and twists alpha, beta,
a / sin(alpha) = b / sin(beta); links ground (J3-J0), crank (J0-J1), coupler (J1-J2), rocker
(J2-J3), with Denavit-Hartenberg frames; drive A = J0 with angle theta1 (the crank angle);
closed-form relation tan(theta1/2) tan(theta2/2) = sin((beta+alpha)/2) / sin((beta-alpha)/2).

Every number is written with repr(), the shortest decimal that reads back to the same double
(a TOML float). Run with --help for every option.
"""

import argparse
import math
import sys


def fmt(x):
    """A TOML float that reads back to the same double (never -0.0)."""
    x = float(x)
    if x == 0.0:
        x = 0.0
    return repr(x)


def vec(v):
    return "[" + ", ".join(fmt(x) for x in v) + "]"


def rod_inertia(mass, length, d):
    """Central inertia of a slender uniform rod along unit vector d, world axes:
    m L^2 / 12 (E - d d^T), as [I_xx, I_yy, I_zz, I_xy, I_yz, I_zx] (tensor elements)."""
    k = mass * length * length / 12.0
    dx, dy, dz = d
    return [k * (1 - dx * dx), k * (1 - dy * dy), k * (1 - dz * dz),
            -k * dx * dy, -k * dy * dz, -k * dz * dx]


class File:
    """Collects a mechanism file's parts and writes them in SPEC §5's layout."""

    def __init__(self, name, fixed, gravity, comment):
        self.name, self.fixed, self.gravity, self.comment = name, fixed, gravity, comment
        self.bodies, self.joints = [], []
        self.drive = None
        self.scenario = None

    def body(self, name, mass=None, com=None, inertia=None):
        self.bodies.append((name, mass, com, inertia))

    def joint(self, name, first, second, point, axis):
        self.joints.append((name, first, second, point, axis))

    def text(self):
        out = ["# " + line if line else "#" for line in self.comment]
        out.append("#")
        out.append("# Written by examples/mechanisms/generate.py. Bodies and joints are numbered from 0 in")
        out.append("# file order. Units: SI (m, kg, s, rad); world frame = the file's frame, fixed to the")
        out.append("# fixed body. inertia = [I_xx, I_yy, I_zz, I_xy, I_yz, I_zx] about the centre of mass.")
        out.append("")
        out.append('name = "%s"' % self.name)
        out.append('fixed = "%s"' % self.fixed)
        out.append("gravity = %s" % vec(self.gravity))
        joint, angle, lo, hi = self.drive
        out += ["", "[drive]", 'joint = "%s"' % joint, "angle = %s" % fmt(angle),
                "min = %s" % fmt(lo), "max = %s" % fmt(hi)]
        to, duration = self.scenario
        out += ["", "[scenario]", "to = %s" % fmt(to), "duration = %s" % fmt(duration)]
        for k, (name, mass, com, inertia) in enumerate(self.bodies):
            out += ["", "[[body]] # %d" % k, 'name = "%s"' % name]
            if mass is not None:
                out += ["mass = %s" % fmt(mass), "com = %s" % vec(com),
                        "inertia = %s" % vec(inertia)]
        for k, (name, first, second, point, axis) in enumerate(self.joints):
            out += ["", "[[joint]] # %d" % k, 'name = "%s"' % name,
                    'bodies = ["%s", "%s"]' % (first, second),
                    "point = %s" % vec(point), "axis = %s" % vec(axis)]
        return "\n".join(out) + "\n"


def mast(o):
    n, l, m = o.sles, o.half_length, o.mass
    q0, q1 = math.radians(o.angle), math.radians(o.to)
    psi = q0 / 2
    c, s = math.cos(psi), math.sin(psi)
    f = File(o.name, "a1", [0.0, 0.0, -o.g], [
        "%s: a planar lazy-tongs mast of %d scissor-like elements, bars %s m long (%s kg), stacked"
        % (o.name, n, fmt(2 * l), fmt(m)),
        "along z in the x-z plane (joint axes +y), assembled at q = %s deg (bars %s deg above the"
        % (fmt(o.angle), fmt(o.angle / 2)),
        "horizontal). Bodies a1, b1, a2, b2, ...: SLE i's bars; a1 is fixed. Joints: P<i> the pivot",
        "of SLE i (P1 drives: b1 relative to a1, q = the angle between the bars across the",
        "horizontal, 0 folded flat, pi extended), R<i> (right) and L<i> (left) join SLE i to i+1.",
        "A lazy tongs with revolute joints only has no symmetric base: as it extends, its axis",
        "turns by half the drive angle about P1.",
    ])
    da, db = (c, 0.0, s), (-c, 0.0, s)
    for i in range(1, n + 1):
        centre = (0.0, 0.0, (i - 1) * 2 * l * s)
        for bar, d in (("a", da), ("b", db)):
            if i == 1 and bar == "a":
                f.body("a1")
            else:
                f.body("%s%d" % (bar, i), m, centre, rod_inertia(m, 2 * l, d))
    for i in range(1, n + 1):
        centre = (0.0, 0.0, (i - 1) * 2 * l * s)
        f.joint("P%d" % i, "a%d" % i, "b%d" % i, centre, (0.0, 1.0, 0.0))
        if i < n:
            right = (l * c, 0.0, centre[2] + l * s)
            left = (-l * c, 0.0, centre[2] + l * s)
            f.joint("R%d" % i, "a%d" % i, "b%d" % (i + 1), right, (0.0, 1.0, 0.0))
            f.joint("L%d" % i, "b%d" % i, "a%d" % (i + 1), left, (0.0, 1.0, 0.0))
    f.drive = ("P1", q0, 0.0, math.pi)
    f.scenario = (q1, o.duration)
    return f


def kinked_bar(mass, hinge, ends):
    """Centre of mass and central inertia (world axes) of a bar of two uniform slender arms of
    equal mass from `hinge` to each of `ends`."""
    arms = []
    for e in ends:
        d = [e[k] - hinge[k] for k in range(3)]
        length = math.sqrt(sum(x * x for x in d))
        arms.append(([(hinge[k] + e[k]) / 2 for k in range(3)], length, [x / length for x in d]))
    com = [sum(a[0][k] for a in arms) / len(arms) for k in range(3)]
    total = [0.0] * 6
    for mid, length, d in arms:
        m = mass / len(arms)
        own = rod_inertia(m, length, d)
        s = [mid[k] - com[k] for k in range(3)]
        ss = sum(x * x for x in s)
        shift = [m * (ss - s[0] * s[0]), m * (ss - s[1] * s[1]), m * (ss - s[2] * s[2]),
                 -m * s[0] * s[1], -m * s[1] * s[2], -m * s[2] * s[0]]
        total = [total[k] + own[k] + shift[k] for k in range(6)]
    return com, total


def ring(o):
    n, r, m = o.units, o.arm, o.mass
    q0, q1 = math.radians(o.angle), math.radians(o.to)
    beta = (math.pi - q0) / 2             # a rhombus' half angle at a pivot, against its chord
    chord = 2 * r * math.cos(beta)        # between neighbouring pivots
    rho = chord / (2 * math.sin(math.pi / n))
    h = r * math.sin(beta)                # from a chord's middle to its rhombus' O and I
    f = File(o.name, "p0", [0.0, 0.0, 0.0], [
        "%s: a planar ring of %d angulated scissor units (Hoberman's angulated elements), arms %s m,"
        % (o.name, n, fmt(r)),
        "bars %s kg, in the x-y plane (joint axes -z), assembled at drive angle q = %s deg."
        % (fmt(m), fmt(o.angle)),
        "Unit i has two kinked bars p<i>, q<i> (arms of equal length, kink angle 180 - 360/N deg)",
        "pinned at their kinks by H<i>, on a circle of radius %s m around (%s, 0, 0) as assembled;"
        % (fmt(rho), fmt(-rho)),
        "O<i> (outer) and I<i> (inner) join unit i to unit i+1, so that H<i>, O<i>, H<i+1>, I<i> is a",
        "rhombus of side %s m. p0 is fixed; H0 drives (q0 relative to p0): q = 180 deg - the rhombi's"
        % fmt(r),
        "angle at the pivots, 0 collapsed, 180 deg flat rhombi (both ends singular); the ring",
        "deploys radially as q grows, every unit keeping its 360/N deg. The planar Grubler-Kutzbach",
        "count is -3, the screw rank gives DOF 1 (overconstrained, like the double hoop).",
    ])
    # Pivot 0 at the origin, the ring's centre at (-rho, 0, 0).
    centre = (-rho, 0.0, 0.0)

    def at(radius, azimuth):
        return (centre[0] + radius * math.cos(azimuth), centre[1] + radius * math.sin(azimuth), 0.0)

    hinge = [at(rho, 2 * math.pi * i / n) for i in range(n)]
    mid_r = rho * math.cos(math.pi / n)   # distance of a chord's middle from the centre
    outer = [at(mid_r + h, 2 * math.pi * (i + 0.5) / n) for i in range(n)]
    inner = [at(mid_r - h, 2 * math.pi * (i + 0.5) / n) for i in range(n)]
    for i in range(n):
        prev = (i - 1) % n
        for bar, ends in (("p", (outer[i], inner[prev])), ("q", (inner[i], outer[prev]))):
            if bar == "p" and i == 0:
                f.body("p0")
            else:
                com, inertia = kinked_bar(m, hinge[i], ends)
                f.body("%s%d" % (bar, i), m, com, inertia)
    axis = (0.0, 0.0, -1.0)
    for i in range(n):
        nxt = (i + 1) % n
        f.joint("H%d" % i, "p%d" % i, "q%d" % i, hinge[i], axis)
        f.joint("O%d" % i, "p%d" % i, "q%d" % nxt, outer[i], axis)
        f.joint("I%d" % i, "q%d" % i, "p%d" % nxt, inner[i], axis)
    f.drive = ("H0", q0, 0.0, math.pi)
    f.scenario = (q1, o.duration)
    return f


def dh(theta, a, alpha):
    """Standard Denavit-Hartenberg Rot_z(theta) Trans_x(a) Rot_x(alpha) as (R, p)."""
    ct, st, ca, sa = math.cos(theta), math.sin(theta), math.cos(alpha), math.sin(alpha)
    r = [[ct, -st * ca, st * sa], [st, ct * ca, -ct * sa], [0.0, sa, ca]]
    return r, [a * ct, a * st, 0.0]


def compose(t1, t2):
    (r1, p1), (r2, p2) = t1, t2
    r = [[sum(r1[i][k] * r2[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    p = [p1[i] + sum(r1[i][k] * p2[k] for k in range(3)) for i in range(3)]
    return r, p


def bennett(o):
    a, alpha, beta = o.a, o.alpha, o.beta
    b = a * math.sin(beta) / math.sin(alpha)
    k = math.sin((beta + alpha) / 2) / math.sin((beta - alpha) / 2)
    t1 = o.angle
    t2 = 2 * math.atan(k / math.tan(t1 / 2))
    links = [(t1, a, alpha), (t2, b, beta), (-t1, a, alpha), (-t2, b, beta)]
    frames = [([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], [0.0, 0.0, 0.0])]
    for link in links:
        frames.append(compose(frames[-1], dh(*link)))
    names = ["ground", "crank", "coupler", "rocker"]
    f = File(o.name, "ground", [0.0, 0.0, -o.g], [
        "%s: Bennett's spatial 4R linkage, a = %s m, alpha = %s rad, b = a sin(beta)/sin(alpha) = %s m,"
        % (o.name, fmt(a), fmt(alpha), fmt(b)),
        "beta = %s rad, assembled at crank angle theta1 = %s rad (theta2 = %s rad)."
        % (fmt(beta), fmt(t1), fmt(t2)),
        "Links: ground (J3-J0), crank (J0-J1), coupler (J1-J2), rocker (J2-J3), slender rods of",
        "%s kg/m along the common normals; joints A = J0 (ground -> crank, the drive, its angle is"
        % fmt(o.density),
        "theta1), B = J1, C = J2, D = J3. Closed form (Bennett 1903):",
        "tan(theta1/2) tan(theta2/2) = sin((beta+alpha)/2) / sin((beta-alpha)/2), theta3 = -theta1,",
        "theta4 = -theta2, with theta2 the rotation of the coupler relative to the crank about B.",
    ])
    f.body("ground")
    for k in range(1, 4):
        # Link k runs along the common normal from joint k-1's point to joint k's.
        p0, p1 = frames[k - 1][1], frames[k][1]
        d = [p1[i] - p0[i] for i in range(3)]
        length = math.sqrt(sum(x * x for x in d))
        unit = [x / length for x in d]
        mass = o.density * length
        com = [(p0[i] + p1[i]) / 2 for i in range(3)]
        f.body(names[k], mass, com, rod_inertia(mass, length, unit))
    for k, name in enumerate("ABCD"):
        r, p = frames[k]
        axis = [r[0][2], r[1][2], r[2][2]]
        f.joint(name, names[k], names[(k + 1) % 4], p, axis)
    f.drive = ("A", t1, o.min, o.max)
    f.scenario = (o.to, o.duration)
    return f


def check(o):
    """What is wrong with the options, or None."""
    if o.kind == "mast" and o.sles < 1:
        return "--sles must be at least 1"
    if o.kind == "ring" and o.units < 3:
        return "--units must be at least 3"
    if o.kind == "bennett":
        if not (0 < o.alpha < math.pi and 0 < o.beta < math.pi and o.alpha != o.beta):
            return "--alpha and --beta must be different twists in (0, pi)"
        if not (0 < o.min < o.angle < o.max < 2 * math.pi and o.min <= o.to <= o.max):
            return "need 0 < --min < --angle < --max < 2 pi and --to in [--min, --max]"
    elif not (0 < o.angle < 180 and 0 < o.to <= 180):
        return "--angle must be in (0, 180) deg and --to in (0, 180]"
    for name in ("half_length", "mass", "arm", "a", "density", "duration"):
        if getattr(o, name, 1.0) <= 0:
            return "--%s must be > 0" % name.replace("_", "-")
    return None


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="kind", required=True)
    m = sub.add_parser("mast", help="a planar lazy-tongs mast of N SLEs")
    m.add_argument("--name", help="modelIdentifier (default LazyTongs<SLES>)")
    m.add_argument("--sles", type=int, default=4, help="number of SLEs (>= 1; default 4)")
    m.add_argument("--half-length", type=float, default=0.5, help="half bar length l, m (0.5)")
    m.add_argument("--mass", type=float, default=0.5, help="mass of a bar, kg (0.5)")
    m.add_argument("--angle", type=float, default=30.0, help="drive angle assembled at, deg (30)")
    m.add_argument("--to", type=float, default=150.0, help="scenario's final angle, deg (150)")
    m.add_argument("--duration", type=float, default=10.0, help="scenario's duration, s (10)")
    m.add_argument("--g", type=float, default=9.8, help="gravity along -z, m/s^2 (9.8)")
    r = sub.add_parser("ring", help="a planar ring of N angulated (polar) scissor units")
    r.add_argument("--name", help="modelIdentifier (default HobermanRing<UNITS>)")
    r.add_argument("--units", type=int, default=6, help="number of units N (>= 3; default 6)")
    r.add_argument("--arm", type=float, default=0.5, help="arm length of a kinked bar, m (0.5)")
    r.add_argument("--mass", type=float, default=0.3, help="mass of a kinked bar, kg (0.3)")
    r.add_argument("--angle", type=float, default=60.0, help="drive angle assembled at, deg (60)")
    r.add_argument("--to", type=float, default=150.0, help="scenario's final angle, deg (150)")
    r.add_argument("--duration", type=float, default=10.0, help="scenario's duration, s (10)")
    b = sub.add_parser("bennett", help="Bennett's spatial 4R linkage")
    b.add_argument("--name", default="Bennett")
    b.add_argument("--a", type=float, default=1.0, help="crank and rocker length, m (1)")
    b.add_argument("--alpha", type=float, default=0.5, help="their twist, rad (0.5)")
    b.add_argument("--beta", type=float, default=1.1, help="coupler and ground twist, rad (1.1)")
    b.add_argument("--density", type=float, default=0.5, help="rods' linear density, kg/m (0.5)")
    b.add_argument("--angle", type=float, default=0.7, help="crank angle assembled at, rad (0.7)")
    b.add_argument("--min", type=float, default=0.2, help="smallest crank angle, rad (0.2)")
    b.add_argument("--max", type=float, default=2.9, help="largest crank angle, rad (2.9)")
    b.add_argument("--to", type=float, default=2.2, help="scenario's final angle, rad (2.2)")
    b.add_argument("--duration", type=float, default=5.0, help="scenario's duration, s (5)")
    b.add_argument("--g", type=float, default=9.8, help="gravity along -z, m/s^2 (9.8)")
    for p in (m, r, b):
        p.add_argument("--out", help="file to write (default: stdout)")
    o = ap.parse_args(argv)
    if o.kind == "mast" and o.name is None:
        o.name = "LazyTongs%d" % o.sles
    if o.kind == "ring" and o.name is None:
        o.name = "HobermanRing%d" % o.units
    problem = check(o)
    if problem:
        ap.exit(2, "generate.py %s: %s\n" % (o.kind, problem))
    f = {"mast": mast, "ring": ring, "bennett": bennett}[o.kind](o)
    text = f.text()
    if o.out:
        with open(o.out, "w", encoding="utf-8") as out:
            out.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main(sys.argv[1:])
