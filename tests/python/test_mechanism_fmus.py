"""FMUs made from mechanism files (SPEC §5, issue 10) through fmpy: every example in
examples/mechanisms/ packaged by `cargo xtask test` (as `cargo xtask fmu --mechanism FILE`
does) passes both validators, runs its default experiment motion-driven, follows its scenario,
and conserves energy in free torque-driven motion.
"""

import subprocess
import sys
import tomllib
import zipfile
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = sorted((ROOT / "examples" / "mechanisms").glob("*.toml"))


def name_of(example):
    with open(example, "rb") as f:
        return tomllib.load(f)["name"]


def fmu_of(example):
    path = ROOT / "target" / "fmu" / f"{name_of(example)}.fmu"
    if not path.exists():
        pytest.fail(f"{path} missing: run `cargo xtask test` (it packages every example)")
    return str(path)


IDS = [e.stem for e in EXAMPLES]


def test_there_are_examples():
    assert len(EXAMPLES) >= 5, EXAMPLES


@pytest.mark.parametrize("example", EXAMPLES, ids=IDS)
def test_the_fmu_carries_the_file_verbatim(example):
    with zipfile.ZipFile(fmu_of(example)) as z:
        names = z.namelist()
        assert names == sorted(names)
        assert z.read("resources/mechanism.toml") == example.read_bytes()
        ident = name_of(example)
        assert f"binaries/linux64/{ident}.so" in names
        assert "modelDescription.xml" in names and "documentation/index.html" in names


@pytest.mark.parametrize("example", EXAMPLES, ids=IDS)
def test_validate_fmu_reports_no_problem(example):
    assert validate_fmu(fmu_of(example)) == []


@pytest.mark.parametrize("example", EXAMPLES, ids=IDS)
def test_fmutool_check(example):
    tool = Path(sys.executable).parent / "fmutool"
    r = subprocess.run([str(tool), "-input", fmu_of(example), "-check"], capture_output=True, text=True, timeout=120)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "compliant with FMI-2.0" in out and "No semantic error" in out, out


def cycloid(q0, q1, big_t, t):
    tau = np.clip(t / big_t, 0.0, 1.0)
    d = q1 - q0
    q = q0 + d * (tau - np.sin(2 * np.pi * tau) / (2 * np.pi))
    qd = np.where((t >= 0) & (t <= big_t), d / big_t * (1 - np.cos(2 * np.pi * tau)), 0.0)
    qdd = np.where((t >= 0) & (t <= big_t), d / big_t**2 * 2 * np.pi * np.sin(2 * np.pi * tau), 0.0)
    return q, qd, qdd


@pytest.mark.parametrize("example", EXAMPLES, ids=IDS)
def test_the_default_experiment_follows_the_files_scenario(example):
    with open(example, "rb") as f:
        doc = tomllib.load(f)
    fmu = fmu_of(example)
    md = read_model_description(fmu)
    de = md.defaultExperiment
    t = np.arange(0.0, float(de.stopTime) + 0.5 * float(de.stepSize), float(de.stepSize))
    drive = doc["drive"]
    sc = doc.get("scenario", {})
    q1, big_t = sc.get("to", drive["max"]), sc.get("duration", 10.0)
    q, qd, qdd = cycloid(drive["angle"], q1, big_t, t)
    sig = np.array(list(zip(t, q, qd, qdd)), dtype=[("time", float), ("angle_in", float), ("speed_in", float), ("accel_in", float)])
    res = simulate_fmu(fmu, fmi_type="CoSimulation", input=sig, output=["angle", "speed", "torque", "kineticEnergy", "potentialEnergy"])
    for name in res.dtype.names:
        assert np.all(np.isfinite(res[name])), name
    # The FMU carries the commanded motion over a step by its rate and acceleration: the angle
    # at a communication point errs by at most h³/6 |q'''| (SPEC §5's cycloid: |q'''| ≤
    # (2π)² |Δq| / T³).
    h = float(de.stepSize)
    jerk = (2 * np.pi) ** 2 * abs(q1 - drive["angle"]) / big_t**3
    qe, _, _ = cycloid(drive["angle"], q1, big_t, res["time"])
    assert np.max(np.abs(res["angle"] - qe)) <= h**3 / 6 * jerk * 1.01 + 1e-12


@pytest.mark.parametrize("example", EXAMPLES, ids=IDS)
def test_free_torque_driven_motion_conserves_energy(example):
    # No torque, no drive model: K + V stays constant until the first end-stop event (the
    # integrator's tolerance 1e-10 bounds the drift; 1e-7 of the energy scale leaves room for
    # its accumulation over the run). The stops are set 5 % inside the file's range: an example's
    # range may end at a singular configuration (the lazy tongs folded flat), which the motion
    # cannot pass.
    with open(example, "rb") as f:
        doc = tomllib.load(f)
    drive = doc["drive"]
    span = drive["max"] - drive["min"]
    fmu = fmu_of(example)
    res = simulate_fmu(
        fmu,
        fmi_type="CoSimulation",
        start_values={
            "driveMode": 1,
            "speed_start": 0.2 * span,
            "angle_min": drive["min"] + 0.05 * span,
            "angle_max": drive["max"] - 0.05 * span,
        },
        stop_time=1.0,
        output_interval=0.01,
        output=["angle", "speed", "kineticEnergy", "potentialEnergy", "events"],
    )
    e = res["kineticEnergy"] + res["potentialEnergy"]
    quiet = res["events"] == 0
    assert quiet.sum() > 10, "an end-stop event right at the start"
    scale = max(np.max(np.abs(res["kineticEnergy"])), np.max(np.abs(res["potentialEnergy"])), 1e-12)
    assert np.max(np.abs(e[quiet] - e[0])) <= 1e-7 * scale, np.max(np.abs(e[quiet] - e[0])) / scale
    assert np.ptp(res["angle"][quiet]) > 0.0


class _Text(HTMLParser):
    """The visible text of a page: everything outside <script> and <style>."""

    def __init__(self):
        super().__init__()
        self.parts, self.skip = [], 0

    def handle_starttag(self, tag, attrs):
        self.skip += tag in ("script", "style")

    def handle_endtag(self, tag):
        self.skip -= tag in ("script", "style")

    def handle_data(self, data):
        if not self.skip:
            self.parts.append(data)


def page_text(html):
    p = _Text()
    p.feed(html)
    return " ".join(" ".join(p.parts).split())


@pytest.mark.parametrize("example", EXAMPLES, ids=IDS)
def test_the_documentation_page_describes_the_files_mechanism(example):
    """documentation/index.html names every body and joint of the file, the drive, and gives
    the mobility by the screw rank (rank, DOF 1, redundant constraints), with the stepping rule
    of today's FMU (jerk, direct feedthrough), not the older held-acceleration claims."""
    with open(example, "rb") as f:
        spec = tomllib.load(f)
    with zipfile.ZipFile(fmu_of(example)) as z:
        html = z.read("documentation/index.html").decode()
    text = page_text(html)
    bodies = [b["name"] for b in spec["body"]]
    joints = [j["name"] for j in spec["joint"]]
    assert f"Bodies ({len(bodies)})" in text and f"Revolute joints ({len(joints)})" in text
    for b in bodies:
        fixed = " (fixed: the base)" if b == spec["fixed"] else ""
        assert f"<tr><td><code>{b}</code>{fixed}</td>" in html, b
    for j in spec["joint"]:
        drive = " (drive)" if j["name"] == spec["drive"]["joint"] else ""
        first, second = j["bodies"]
        row = f"<tr><td><code>{j['name']}</code>{drive}</td><td><code>{first}</code></td><td><code>{second}</code></td></tr>"
        assert row in html, j["name"]
    loops = len(joints) - len(bodies) + 1
    rank = len(joints) - 1  # DOF 1
    assert (
        f"{len(bodies)} bodies, {len(joints)} revolute joints, {loops} independent loop{'' if loops == 1 else 's'}; the screw constraint "
        f"matrix of the loops ({6 * loops} rows × {len(joints)} joints) has rank {rank}, so the DOF is "
        f"{len(joints)} − {rank} = 1 with {6 * loops - rank} redundant constraints"
    ) in text, text[:3000]
    assert "resources/mechanism.toml" in text
    assert "estimated from the previous step's inputs" in text and "direct feedthrough" in text
    for stale in ("Outputs change only", "O(h³)"):
        assert stale not in text, stale
