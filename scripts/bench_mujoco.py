"""MuJoCo on the triple-SLE run of issue 12's benchmark, for comparison with our FMU.

The run: β0 = 0.3 rad at rest, 2 N·m on the drive joint A, gravity, 1 s at 1 ms steps, reading
the drive angle after every step. The model is built from `screwfmu describe sle3` (the mechanism
file of SPEC §5, assembled at β = 0.1): the 12 bodies nested along the breadth-first spanning tree
from hub0 (body frames world-aligned at the described configuration, origin at the centre of
mass, the file's inertia as `fullinertia`), a hinge for each tree joint, and each of the 4 cut
joints (H, P, Q, S) as two `connect` equality constraints at two points of its axis 0.1 m apart.
The hubs get a small rotational inertia (MuJoCo refuses a moving body without one); it does not
enter the exact motion, in which the hubs only translate. The start state β = 0.3 is set through
the tree joints' angles, each a constant multiple of β − 0.1 (bottom→top links turn at +β̇,
top→bottom links at −β̇, hubs not at all: the rate ratios of `sle3::SleRates`); the constraint
residual there is printed. Integrator RK4 at 1 ms, the constraints as stiff as MuJoCo allows
(`solref` time constant 2·timestep, `solimp` 0.9999), Newton solver to 1e-12.

Not part of the project's requirements: run it from a scratch venv with `pip install mujoco`:

    target/release/screwfmu describe sle3 --out /tmp/sle3.toml
    python scripts/bench_mujoco.py /tmp/sle3.toml --reference 0.8160624347...

`--reference`: β(1 s) of a tight run (ours at tolerance 1e-14: printed by
`cargo bench --bench fmi2_step -- "TripleSLE 2 N.m"`).
"""

import argparse
import time
import tomllib

import mujoco
import numpy as np

UP_LINKS = {"link6", "link8", "link11"}
DOWN_LINKS = {"link7", "link9", "link10"}
BETA_FILE = 0.1
AXIS_SPAN = 0.1
HUB_INERTIA = 1e-6


def rate(body):
    """Angular rate of a body about its side's axis per unit β̇."""
    return 1.0 if body in UP_LINKS else -1.0 if body in DOWN_LINKS else 0.0


def build(file):
    mech = tomllib.load(open(file, "rb"))
    bodies = {b["name"]: b for b in mech["body"]}
    joints = mech["joint"]
    root = mech["fixed"]
    # Breadth-first spanning tree from the fixed body, joints in file order.
    parent = {root: None}
    tree = []
    order = [root]
    for b in order:
        for j in joints:
            a, c = j["bodies"]
            other = c if a == b else a if c == b else None
            if other is not None and other not in parent:
                parent[other] = (b, j)
                tree.append(j["name"])
                order.append(other)
    cuts = [j for j in joints if j["name"] not in tree]
    children = {}
    for b in order[1:]:
        children.setdefault(parent[b][0], []).append(b)

    def fmt(v):
        return " ".join(repr(float(x)) for x in v)

    def body_xml(name, depth):
        b = bodies[name]
        com = np.array(b["com"])
        pad = "  " * depth
        p, j = parent[name]
        rel = com - np.array(bodies[p]["com"])
        ixx, iyy, izz, ixy, iyz, izx = b["inertia"]
        if name.startswith("hub"):
            ixx, iyy, izz = (x + HUB_INERTIA for x in (ixx, iyy, izz))
        # The file's products are the tensor's off-diagonal entries (the minus sign included),
        # as MuJoCo's fullinertia (order xx yy zz xy xz yz).
        full = [ixx, iyy, izz, ixy, izx, iyz]
        axis = np.array(j["axis"])
        # The hinge turns the child relative to the parent: flip the axis if the tree edge
        # runs against the joint's (first body, second body) order.
        sign = 1.0 if j["bodies"][1] == name else -1.0
        pt = np.array(j["point"]) - com
        out = [
            f'{pad}<body name="{name}" pos="{fmt(rel)}">',
            f'{pad}  <inertial pos="0 0 0" mass="{b["mass"]!r}" fullinertia="{fmt(full)}"/>',
            f'{pad}  <joint name="{j["name"]}" type="hinge" pos="{fmt(pt)}" axis="{fmt(sign * axis)}"/>',
        ]
        for c in children.get(name, []):
            out += body_xml(c, depth + 1)
        out.append(f"{pad}</body>")
        return out

    lines = [
        '<mujoco model="TripleSLE">',
        '  <compiler angle="radian" inertiafromgeom="false"/>',
        f'  <option timestep="0.001" integrator="RK4" gravity="{fmt(mech["gravity"])}" '
        'solver="Newton" tolerance="1e-12" iterations="100"/>',
        "  <worldbody>",
    ]
    # hub0 is the fixed body: it is the world (it has no joint).
    for c in children.get(root, []):
        lines += body_xml(c, 2)
    lines.append("  </worldbody>")
    lines.append("  <equality>")
    for j in cuts:
        a, c = j["bodies"]
        p0 = np.array(j["point"])
        ax = np.array(j["axis"])
        b1 = "world" if a == root else a
        com1 = np.array(bodies[a]["com"])
        for p in (p0, p0 + AXIS_SPAN * ax):
            lines.append(
                f'    <connect body1="{b1}" body2="{c}" anchor="{fmt(p - com1)}" '
                'solref="0.002 1" solimp="0.9999 0.9999 0.001"/>'
            )
    lines.append("  </equality>")
    lines.append("</mujoco>")
    xml = "\n".join(lines)
    drive = mech["drive"]["joint"]
    tree_joints = {name: parent[name] for name in order[1:]}
    return xml, drive, tree_joints


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("file")
    ap.add_argument("--reference", type=float, required=True)
    ap.add_argument("--beta0", type=float, default=0.3)
    ap.add_argument("--torque", type=float, default=2.0)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    xml, drive, tree_joints = build(args.file)
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    dbeta = args.beta0 - BETA_FILE
    qpos0 = np.zeros(model.nq)
    for child, (par, j) in tree_joints.items():
        adr = model.jnt_qposadr[model.joint(j["name"]).id]
        # The hinge's axis is the file's axis n times `sign` (see `build`).
        sign = 1.0 if j["bodies"][1] == child else -1.0
        qpos0[adr] = sign * (rate(child) - rate(par)) * dbeta
    dof_a = model.jnt_dofadr[model.joint(drive).id]
    qa = model.jnt_qposadr[model.joint(drive).id]

    def run():
        mujoco.mj_resetData(model, data)
        data.qpos[:] = qpos0
        data.qfrc_applied[dof_a] = args.torque
        beta = 0.0
        for _ in range(1000):
            mujoco.mj_step(model, data)
            beta = data.qpos[qa]
        return BETA_FILE + beta

    mujoco.mj_resetData(model, data)
    data.qpos[:] = qpos0
    mujoco.mj_forward(model, data)
    resid = np.abs(data.efc_pos[: data.nefc]).max() if data.nefc else 0.0
    print(f"mujoco {mujoco.__version__}: nq = {model.nq}, equality rows = {data.nefc}, "
          f"constraint residual at beta0 = {resid:.2e} m")
    best = float("inf")
    beta = run()
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        beta = run()
        best = min(best, time.perf_counter() - t0)
    print(f"MuJoCo RK4 1 ms, 1000 steps reading the angle: best of {args.repeat}: "
          f"{best * 1e3:.2f} ms ({best * 1e3:.2f} us per step); beta(1 s) = {beta!r}, "
          f"|beta - reference| = {abs(beta - args.reference):.2e} rad")
    # The same 1000 steps in one call (no Python between the steps): MuJoCo's own cost.
    best_n = float("inf")
    for _ in range(args.repeat):
        mujoco.mj_resetData(model, data)
        data.qpos[:] = qpos0
        data.qfrc_applied[dof_a] = args.torque
        t0 = time.perf_counter()
        mujoco.mj_step(model, data, nstep=1000)
        best_n = min(best_n, time.perf_counter() - t0)
    print(f"MuJoCo RK4 1 ms, the 1000 steps in one mj_step call: best of {args.repeat}: "
          f"{best_n * 1e3:.2f} ms; beta(1 s) = {BETA_FILE + data.qpos[qa]!r}")


if __name__ == "__main__":
    main()
