"""Runs each FMU's default experiment through fmpy (called by `cargo xtask run`).

usage: run_fmus.py --out DIR FMU [FMU ...]

For every FMU, the input signal is read from DIR/<modelIdentifier>_inputs.csv (written by the
xtask from the Rust default scenario); the results go to DIR/<modelIdentifier>.csv and a plot to
DIR/<modelIdentifier>.svg and .png.
"""

import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.util import write_csv  # noqa: E402


def read_inputs(path):
    with open(path) as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = np.array([[float(x) for x in r] for r in reader])
    sig = np.zeros(len(rows), dtype=[(h, np.float64) for h in header])
    for j, h in enumerate(header):
        sig[h] = rows[:, j]
    return sig


def complete_inputs(sig, md):
    """The signal with every other input of the model held at its start value (the default
    scenarios drive only some inputs; fmpy warns about each one it is not given)."""
    extra = [v for v in md.modelVariables if v.causality == "input" and v.name not in sig.dtype.names]
    if not extra:
        return sig
    full = np.zeros(len(sig), dtype=sig.dtype.descr + [(v.name, np.float64) for v in extra])
    for name in sig.dtype.names:
        full[name] = sig[name]
    for v in extra:
        full[v.name] = float(v.start) if v.start is not None else 0.0
    return full


def plot_bus(res, sig, ident, out):
    """The spacecraft bus: inputs, angular velocity, attachment point."""
    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    t = res["time"]
    for name in ("torque[1]", "force[2]"):
        axes[0].step(sig["time"], sig[name], where="post", label=name)
    axes[0].set_ylabel("N m, N")
    for i in (1, 2, 3):
        axes[1].plot(t, res[f"omega[{i}]"], label=f"omega[{i}]")
    axes[1].set_ylabel("rad/s (B)")
    for i in (1, 2, 3):
        axes[2].plot(t, res[f"attach.position[{i}]"], label=f"attach.position[{i}]")
    axes[2].set_ylabel("m (I)")
    axes[2].set_xlabel("time (s)")
    for a in axes:
        a.grid(True)
        a.legend()
    fig.suptitle(f"{ident}: torque and force steps through fmpy")
    fig.tight_layout()
    for ext in ("svg", "png"):
        fig.savefig(os.path.join(out, f"{ident}.{ext}"))
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("fmus", nargs="+")
    args = ap.parse_args()
    for fmu in args.fmus:
        md = read_model_description(fmu)
        ident = md.coSimulation.modelIdentifier
        sig = complete_inputs(read_inputs(os.path.join(args.out, f"{ident}_inputs.csv")), md)
        outputs = [v.name for v in md.modelVariables if v.causality == "output"]
        res = simulate_fmu(fmu, fmi_type="CoSimulation", input=sig, output=outputs)
        csv_path = os.path.join(args.out, f"{ident}.csv")
        write_csv(csv_path, res)
        t = res["time"]
        if "angle" not in outputs:
            plot_bus(res, sig, ident, args.out)
            print(f"run_fmus: {ident}: {len(res)} points -> {csv_path} (+ .svg, .png)")
            continue
        fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
        axes[0].plot(t, res["angle"], label="angle (FMU output)")
        axes[0].plot(sig["time"], sig["angle_in"], "--", label="angle_in (command)")
        axes[0].set_ylabel("rad")
        axes[1].plot(t, res["torque"], color="tab:red", label="torque")
        axes[1].set_ylabel("N m")
        axes[2].plot(t, res["kineticEnergy"], label="kinetic")
        axes[2].plot(t, res["potentialEnergy"], label="potential")
        axes[2].set_ylabel("J")
        axes[2].set_xlabel("time (s)")
        for a in axes:
            a.grid(True)
            a.legend()
        fig.suptitle(f"{ident}: default experiment through fmpy")
        fig.tight_layout()
        for ext in ("svg", "png"):
            fig.savefig(os.path.join(args.out, f"{ident}.{ext}"))
        plt.close(fig)
        print(f"run_fmus: {ident}: {len(res)} points -> {csv_path} (+ .svg, .png)")


if __name__ == "__main__":
    main()
