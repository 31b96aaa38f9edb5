"""The FMI benchmark loop through fmpy (see BENCHMARKS.md, section FMI):
set 3 inputs + fmi2DoStep + get every Real output and dof.

usage: .venv/bin/python scripts/bench_fmpy.py [TripleSLE|DoubleHoopTruss] [steps]
"""

import math
import sys
import time
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[1]


def main():
    ident = sys.argv[1] if len(sys.argv) > 1 else "TripleSLE"
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 20000
    # Periodic commands inside the drive range (as benches/fmi2_step.rs).
    base = {"TripleSLE": 0.8, "DoubleHoopTruss": 1.0}[ident]
    fmu_path = str(ROOT / "target" / "fmu" / f"{ident}.fmu")
    md = read_model_description(fmu_path)
    d = extract(fmu_path)
    by = {v.name: v for v in md.modelVariables}
    reals = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    dof = [by["dof"].valueReference]
    inputs = [by[x].valueReference for x in ("angle_in", "speed_in", "accel_in")]
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=ident)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal(inputs, [base, 0.5, 0.0])
    fmu.exitInitializationMode()
    h = 1e-3
    best = math.inf
    for _ in range(3):
        k0 = 0
        t0 = time.perf_counter()
        for k in range(n):
            t = k * h
            fmu.setReal(inputs, [base + 0.5 * math.sin(t), 0.5 * math.cos(t), -0.5 * math.sin(t)])
            fmu.doStep(t, (k + 1) * h - t)
            fmu.getReal(reals)
            fmu.getInteger(dof)
            k0 += 1
        dt = (time.perf_counter() - t0) / n
        best = min(best, dt)
        fmu.reset()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.setReal(inputs, [base, 0.5, 0.0])
        fmu.exitInitializationMode()
    fmu.freeInstance()
    print(f"fmpy {ident}: set 3 inputs + doStep + get {len(reals)} Real + 1 Integer outputs: {best * 1e6:.1f} us per step (best of 3 x {n})")


if __name__ == "__main__":
    main()
