"""Torque-driven deployment of the double-hoop truss (DoubleHoopTruss.fmu, driveMode = 1) with fmpy.

Two deployments of the N = 12 hoop from 10 degrees at rest:

1. by a preloaded, damped torsion spring at the drive hinge (the FMU's drive model: parameters
   `spring_preload`, `spring_stiffness`, `spring_reference`, `damping`), latching at full
   deployment theta = phi (`stopMode` = 0): `deployed` turns true, `latchEnergy` is the kinetic
   energy the latch absorbs;
2. by a PD controller written here in Python, tracking the default cycloidal profile
   (10 deg -> 118 deg in 120 s): every communication step it reads the FMU's `angle` and
   `speed` and sets `torque_in = kp (theta_ref - theta) + kd (dtheta_ref - dtheta)`, held over
   the step.

Plots of angle, speed, torque and energy go to out/torque_deployment_{spring,pd}.png, the
time series to the matching .csv files. Run after `cargo xtask fmu`:

    .venv/bin/python examples/torque_deployment.py [--out DIR]

The test suite runs it (tests/python/test_torque.py), so it cannot rot.
"""

import argparse
import math
import shutil
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FMU = ROOT / "target" / "fmu" / "DoubleHoopTruss.fmu"

THETA0 = math.radians(10.0)
THETA1 = math.radians(118.0)
T_PROFILE = 120.0


def cycloidal(t):
    """The default scenario (SPEC §2): angle, rate (rad, rad/s) at time t."""
    if t >= T_PROFILE:
        return THETA1, 0.0
    w = 2 * math.pi / T_PROFILE
    span = THETA1 - THETA0
    return (
        THETA0 + span * (t / T_PROFILE - math.sin(w * t) / (2 * math.pi)),
        span / T_PROFILE * (1 - math.cos(w * t)),
    )


class Hoop:
    """One torque-driven instance of the FMU, stepped by hand."""

    OUTPUTS = ["angle", "speed", "torque", "kineticEnergy", "latchEnergy"]

    def __init__(self, md, unzipdir, params):
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="example")
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.setInteger([self.vr["driveMode"]], [1])
        self.fmu.setReal([self.vr[k] for k in params], list(params.values()))
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.t = 0.0

    def read(self):
        values = self.fmu.getReal([self.vr[k] for k in self.OUTPUTS])
        deployed = self.fmu.getBoolean([self.vr["deployed"]])[0]
        return dict(zip(self.OUTPUTS, values), deployed=deployed, time=self.t)

    def step(self, h, torque_in=None):
        if torque_in is not None:
            self.fmu.setReal([self.vr["torque_in"]], [torque_in])
        self.fmu.doStep(self.t, h)
        self.t += h

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def spring_deployment(md, unzipdir, h=0.1, stop=120.0):
    params = {
        "angle_start": THETA0,
        "speed_start": 0.0,
        "spring_preload": 0.4,
        "spring_stiffness": 0.05,
        "spring_reference": THETA0,
        "damping": 2.0,
    }
    hoop = Hoop(md, unzipdir, params)
    rows = [hoop.read()]
    for _ in range(int(round(stop / h))):
        hoop.step(h)
        rows.append(hoop.read())
    hoop.close()
    k, x0, p = params["spring_stiffness"], params["spring_reference"], params["spring_preload"]
    for r in rows:
        x = r["angle"] - x0
        r["springEnergy"] = -p * x + 0.5 * k * x * x  # the drive model's spring energy (J)
    return rows


def pd_deployment(md, unzipdir, kp=200.0, kd=500.0, h=0.1, stop=120.0):
    """kp (N·m/rad) and kd (N·m·s/rad) against a generalized inertia of about 120-380 kg·m²:
    natural period about 8 s, damping ratio above 1, and kd·h/m < 0.5, so holding the torque
    over a 0.1 s step does not destabilize the loop."""
    hoop = Hoop(md, unzipdir, {"angle_start": THETA0, "speed_start": 0.0})
    rows = [hoop.read()]
    work = 0.0
    rows[0]["work"] = 0.0
    for _ in range(int(round(stop / h))):
        now = rows[-1]
        ref, ref_rate = cycloidal(now["time"] + h / 2)
        u = kp * (ref - now["angle"]) + kd * (ref_rate - now["speed"])
        hoop.step(h, u)
        r = hoop.read()
        work += 0.5 * (now["speed"] + r["speed"]) * u * h  # power = torque * speed
        r["work"] = work
        r["reference"] = cycloidal(r["time"])[0]
        rows.append(r)
    rows[0]["reference"] = THETA0
    hoop.close()
    return rows


def write_csv(path, rows, columns):
    with open(path, "w") as f:
        f.write(",".join(columns) + "\n")
        for r in rows:
            f.write(",".join(repr(float(r[c])) for c in columns) + "\n")


def plot(path, rows, title, energy_series):
    t = np.array([r["time"] for r in rows])
    fig, ax = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    ax[0].plot(t, np.degrees([r["angle"] for r in rows]), label="theta")
    if "reference" in rows[0]:
        ax[0].plot(t, np.degrees([r["reference"] for r in rows]), "--", label="reference (cycloidal)")
    ax[0].axhline(120.0, color="grey", lw=0.5)
    ax[0].set_ylabel("angle (deg)")
    ax[0].legend()
    ax[1].plot(t, np.degrees([r["speed"] for r in rows]))
    ax[1].set_ylabel("speed (deg/s)")
    ax[2].plot(t, [r["torque"] for r in rows])
    ax[2].set_ylabel("applied torque (N·m)")
    for name, label in energy_series:
        ax[3].plot(t, [r[name] for r in rows], label=label)
    ax[3].set_ylabel("energy (J)")
    ax[3].set_xlabel("time (s)")
    ax[3].legend()
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "out"), help="output directory (default: out/)")
    args = parser.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if not FMU.exists():
        raise SystemExit(f"{FMU} missing: run `cargo xtask fmu` first")
    md = read_model_description(str(FMU))
    unzipdir = extract(str(FMU))
    try:
        run(md, unzipdir, out)
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)


def run(md, unzipdir, out):
    """The two deployments from the FMU unzipped in `unzipdir`, their CSVs and plots in `out`."""
    spring = spring_deployment(md, unzipdir)
    latched = [r for r in spring if r["deployed"]]
    if not latched:
        raise SystemExit("the spring deployment did not latch within 120 s")
    print(
        f"spring: latched at theta = {math.degrees(latched[0]['angle']):.6f} deg at t = {latched[0]['time']:.1f} s "
        f"(within the 0.1 s step ending there), kinetic energy absorbed by the latch {latched[0]['latchEnergy']:.4e} J"
    )
    write_csv(out / "torque_deployment_spring.csv", spring, ["time", "angle", "speed", "torque", "kineticEnergy", "springEnergy", "latchEnergy", "deployed"])
    plot(
        out / "torque_deployment_spring.png",
        spring,
        "DoubleHoopTruss: preloaded damped spring deployment, latching at phi",
        [("kineticEnergy", "kinetic"), ("springEnergy", "spring (drive model)"), ("latchEnergy", "absorbed by the latch")],
    )

    pd = pd_deployment(md, unzipdir)
    worst = max(abs(r["angle"] - r["reference"]) for r in pd)
    print(f"PD tracking: worst angle error {math.degrees(worst):.4f} deg, final angle {math.degrees(pd[-1]['angle']):.4f} deg")
    write_csv(out / "torque_deployment_pd.csv", pd, ["time", "reference", "angle", "speed", "torque", "kineticEnergy", "work"])
    plot(
        out / "torque_deployment_pd.png",
        pd,
        "DoubleHoopTruss: PD controller tracking the cycloidal profile",
        [("kineticEnergy", "kinetic"), ("work", "work of the controller")],
    )
    print(f"wrote {out}/torque_deployment_{{spring,pd}}.{{png,csv}}")


if __name__ == "__main__":
    main()
