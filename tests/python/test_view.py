"""The 3D view in a real browser: headless Chromium (Debian's, installed by `cargo xtask test`)
loads each packaged FMU's documentation/index.html and the pages `screwfmu view` writes.

Each page loads with no console error or warning and no request outside itself; the canvas is
not blank; two times show different pictures; dragging and the wheel change the view; playing
advances the time; the poses the script decodes are the FMU's own outputs (its default
experiment through fmpy) within the page's quanta. Screenshots go to the test's temporary
directory, and to SCREWFMU_SCREENSHOTS=DIR when set (how docs/img/ is made: docs/view.md).
"""

import csv
import os
import subprocess
import time
import zipfile
from pathlib import Path

import pytest

from chromium import Chromium, available

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "tests" / "golden"
MECHANISMS = ["TripleSLE", "DoubleHoopTruss"]

# Share of the canvas that must differ from the white background: the mechanism covers several
# per cent of the view in every frame (a blank or background-only canvas has 0 plus the grid).
MIN_DRAWN = 0.01
# Share of the canvas that must change between two pictures (start and middle of the motion, or
# before and after a drag): the bars move by many pixels.
MIN_CHANGED = 0.002


@pytest.fixture(scope="module")
def browser():
    if not available():
        pytest.fail("chromium missing: `cargo xtask test` installs it (apt-get install chromium)")
    with Chromium(1000, 900) as b:
        yield b


def page_of(ident, tmp_path):
    fmu = ROOT / "target" / "fmu" / f"{ident}.fmu"
    if not fmu.exists():
        pytest.fail(f"{fmu} missing: run `cargo xtask fmu` first")
    with zipfile.ZipFile(fmu) as z:
        z.extract("documentation/index.html", tmp_path)
    return tmp_path / "documentation" / "index.html"


# The canvas as statistics computed in the page: pixels that are not background, and a copy of
# the pixels for a later comparison (kept in window.__snap[name]).
SNAP = """(() => {
  const c = document.getElementById('v3d-canvas');
  // Read through a copy, so that the page's own canvas is never read back (Chromium warns).
  const copy = document.createElement('canvas');
  copy.width = c.width;
  copy.height = c.height;
  const g = copy.getContext('2d', {willReadFrequently: true});
  g.drawImage(c, 0, 0);
  const d = g.getImageData(0, 0, c.width, c.height).data;
  let drawn = 0;
  for (let i = 0; i < d.length; i += 4) if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) drawn++;
  window.__snap = window.__snap || {};
  window.__snap[%r] = d;
  return {drawn: drawn / (d.length / 4), width: c.width, height: c.height};
})()"""

DIFF = """(() => {
  const a = window.__snap[%r], b = window.__snap[%r];
  let n = 0;
  for (let i = 0; i < a.length; i += 4)
    if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 30) n++;
  return n / (a.length / 4);
})()"""


def load_cleanly(b, path):
    b.open(path.as_uri())
    assert b.problems() == [], b.problems()
    assert b.requests() == [path.as_uri()], f"requests outside the page: {b.requests()}"


def check_view(b, name, shots):
    """The checks every 3D page passes; returns (t0, t1, keyframes)."""
    v = b.evaluate("[screwfmuView.t0, screwfmuView.t1, screwfmuView.keyframes, screwfmuView.rendered()]")
    t0, t1, nk, rendered = v
    assert t1 > t0 and nk >= 2 and rendered >= 1, v
    b.evaluate(f"screwfmuView.setTime({t0})")
    start = b.evaluate(SNAP % "start")
    assert start["width"] > 0 and start["height"] > 0
    assert start["drawn"] > MIN_DRAWN, f"blank canvas at t = {t0}: {start}"
    shots.save(f"{name}_start", b.screenshot("#v3d-canvas"))
    b.evaluate(f"screwfmuView.setTime({(t0 + t1) / 2})")
    mid = b.evaluate(SNAP % "mid")
    assert mid["drawn"] > MIN_DRAWN, mid
    changed = b.evaluate(DIFF % ("start", "mid"))
    assert changed > MIN_CHANGED, f"t = {t0} and t = {(t0 + t1) / 2} look the same ({changed})"
    shots.save(f"{name}_view", b.screenshot("#v3d-canvas"))
    # Dragging across the canvas turns the view; the wheel zooms.
    r = b.evaluate("(() => { const r = document.getElementById('v3d-canvas').getBoundingClientRect();"
                   " return [r.x + r.width / 2, r.y + r.height / 2]; })()")
    b.call("Input.dispatchMouseEvent", type="mousePressed", x=r[0], y=r[1], button="left", clickCount=1)
    b.call("Input.dispatchMouseEvent", type="mouseMoved", x=r[0] + 120, y=r[1] + 40, button="left", buttons=1)
    b.call("Input.dispatchMouseEvent", type="mouseReleased", x=r[0] + 120, y=r[1] + 40, button="left", clickCount=1)
    b.evaluate(SNAP % "turned")
    assert b.evaluate(DIFF % ("mid", "turned")) > MIN_CHANGED, "dragging did not turn the view"
    b.call("Input.dispatchMouseEvent", type="mouseWheel", x=r[0], y=r[1], deltaX=0, deltaY=-400)
    b.evaluate("new Promise(r => requestAnimationFrame(() => r(0)))")
    b.evaluate(SNAP % "zoomed")
    assert b.evaluate(DIFF % ("turned", "zoomed")) > MIN_CHANGED, "the wheel did not zoom"
    # Play advances the time; pause stops it.
    b.evaluate(f"screwfmuView.setTime({t0})")
    b.evaluate("document.getElementById('v3d-play').click()")
    assert b.evaluate("screwfmuView.playing()")
    time.sleep(0.5)
    assert b.evaluate("screwfmuView.time()") > t0, "playing did not advance the time"
    b.evaluate("document.getElementById('v3d-play').click()")
    assert not b.evaluate("screwfmuView.playing()")
    assert b.problems() == [], b.problems()
    return t0, t1, nk


class Shots:
    """Screenshots into the test's directory, and into SCREWFMU_SCREENSHOTS when set."""

    def __init__(self, tmp_path):
        self.dirs = [tmp_path]
        if os.environ.get("SCREWFMU_SCREENSHOTS"):
            self.dirs.append(Path(os.environ["SCREWFMU_SCREENSHOTS"]))

    def save(self, name, png):
        assert png.startswith(b"\x89PNG")
        for d in self.dirs:
            d.mkdir(parents=True, exist_ok=True)
            (d / f"{name}.png").write_bytes(png)


def fmu_poses(ident, bodies):
    """{time: [(position, quaternion) per body]} of the FMU's default experiment run by fmpy,
    driven by the default scenario of its golden run (tests/golden/<id>_default.csv)."""
    import numpy as np
    from fmpy import simulate_fmu

    with open(GOLDEN / f"{ident}_default.csv") as f:
        f.readline()
        rows = csv.reader(f)
        header = next(rows)
        data = np.array([[float(x) for x in r] for r in rows])
    cols = ["time", "angle_in", "speed_in", "accel_in"]
    signal = np.zeros(len(data), dtype=[(c, np.float64) for c in cols])
    for c in cols:
        signal[c] = data[:, header.index(c)]
    pos = [[f"body.{b}.position[{i}]" for i in (1, 2, 3)] for b in bodies]
    ori = [[f"body.{b}.orientation[{i}]" for i in (1, 2, 3, 4)] for b in bodies]
    fmu = ROOT / "target" / "fmu" / f"{ident}.fmu"
    result = simulate_fmu(str(fmu), fmi_type="CoSimulation", input=signal, output=[n for b in pos + ori for n in b])
    return {
        float(row["time"]): [([float(row[n]) for n in p], [float(row[n]) for n in o]) for p, o in zip(pos, ori)]
        for row in result
    }


@pytest.mark.parametrize("ident", MECHANISMS + ["Bennett"])  # Bennett: a mechanism file's FMU
def test_the_fmu_page_shows_the_mechanism_moving_in_3d(browser, ident, tmp_path):
    path = page_of(ident, tmp_path)
    load_cleanly(browser, path)
    check_view(browser, ident, Shots(tmp_path))
    # The page still describes the model.
    text = browser.evaluate("document.body.innerText")
    for heading in ("Parameters", "Inputs and drive outputs", "Body outputs", "Platforms", "linux64"):
        assert heading in text, heading


@pytest.mark.parametrize("ident", MECHANISMS)
def test_the_page_decodes_the_fmu_outputs_at_its_keyframes(browser, ident, tmp_path):
    path = page_of(ident, tmp_path)
    load_cleanly(browser, path)
    nk = browser.evaluate("screwfmuView.keyframes")
    pq = browser.evaluate("SCREWFMU_VIEW.pq")
    rq = browser.evaluate("SCREWFMU_VIEW.rq")
    bodies = browser.evaluate("SCREWFMU_VIEW.names")
    fmu = fmu_poses(ident, bodies)
    for k in range(nk):
        t = browser.evaluate(f"screwfmuView.keyframeTime({k})")
        want = fmu[t]
        got = browser.evaluate(f"Array.from({{length: {len(bodies)}}}, (_, b) => screwfmuView.pose({k}, b))")
        for b, pose, (p, q) in zip(bodies, got, want):
            assert max(abs(x - y) for x, y in zip(pose[:3], p)) <= pq, (t, b, pose, p)
            # The page keeps the quaternions on one hemisphere; the FMU's have w >= 0.
            assert min(max(abs(s * x - y) for x, y in zip(pose[3:], q)) for s in (1, -1)) <= rq, (t, b)


def test_the_bus_page_has_no_3d_view_and_loads_cleanly(browser, tmp_path):
    path = page_of("SpacecraftBus", tmp_path)
    load_cleanly(browser, path)
    assert browser.evaluate("document.getElementById('v3d-canvas') === null")
    assert "Platforms" in browser.evaluate("document.body.innerText")


def screwfmu_bin():
    """The CLI, built (debug, incremental: quick when up to date) so that it is never stale."""
    subprocess.run(["cargo", "build", "-q", "--bin", "screwfmu"], cwd=ROOT, check=True, timeout=1800)
    return str(ROOT / "target" / "debug" / "screwfmu")


@pytest.mark.parametrize("args", [["sle3"], ["hoop", "--n", "6"]])
def test_the_cli_page_shows_the_mechanism_moving_in_3d(browser, args, tmp_path):
    out = tmp_path / "view.html"
    r = subprocess.run([screwfmu_bin(), "view", *args, "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    load_cleanly(browser, out)
    check_view(browser, f"cli_{'_'.join(args)}", Shots(tmp_path))


def test_the_cli_page_of_a_deploy_csv_follows_its_angles(browser, tmp_path):
    exe = screwfmu_bin()
    r = subprocess.run([exe, "deploy", "sle3", "--out", str(tmp_path), "--dt", "0.05"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    out = tmp_path / "view.html"
    csv_path = tmp_path / "sle3_trajectory.csv"
    r = subprocess.run([exe, "view", "sle3", "--csv", str(csv_path), "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    load_cleanly(browser, out)
    t0, t1, _ = check_view(browser, "cli_csv", Shots(tmp_path))
    assert (t0, t1) == (0, 2)


def test_the_cli_page_of_a_mechanism_file_shows_it_moving_in_3d(browser, tmp_path):
    out = tmp_path / "bennett.html"
    example = ROOT / "examples" / "mechanisms" / "bennett.toml"
    r = subprocess.run([screwfmu_bin(), "view", str(example), "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    load_cleanly(browser, out)
    t0, t1, _ = check_view(browser, "cli_bennett", Shots(tmp_path))
    assert (t0, t1) == (0, 5)  # the file's [scenario] duration
    assert "DOF 1" in browser.evaluate("document.body.innerText")
