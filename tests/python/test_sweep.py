"""examples/sweep.py (issue 13): the design sweep on Dask gives, for every point, the same figures
bit for bit as the same points run serially in this process; a bad parameter is reported in its
row and does not stop the sweep; an existing cluster (a scheduler and a worker started as their
own processes on loopback, in a directory without the checkout) gets the FMUs with the tasks.

Run after `cargo xtask fmu`: `pytest tests/python/test_sweep.py -q`.
"""

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))

import attitude_coupling as ac  # noqa: E402
import sweep  # noqa: E402

FMUS = {"DoubleHoopTruss": ac.HOOP_FMU, "SpacecraftBus": ac.BUS_FMU}
# A coarse communication step and short runs (strong springs latch within 40 s): the test is
# about the sweep machinery, whose results must not depend on where or in which order a point
# runs, whatever the step.
CONFIG = {"step": 0.05, "stop": 40.0}
BAD = 5  # the point given a damping the FMU refuses
# How long the loopback cluster may take to come up (s): a bound on a wait, not a timing goal.
CLUSTER_UP_TIMEOUT = 120.0


def points16():
    pts = sweep.grid({"spring_preload": [1.0, 1.3, 1.6, 2.0], "damping": [1.0, 2.0], "coulomb": [0.0, 0.1]})
    assert len(pts) == 16
    pts[BAD]["damping"] = -1.0
    return pts


def table(rows):
    """The rows as the CSV writes them (floats in round-trip form, so NaN compares too)."""
    return [[sweep.fmt(r[c]) for c in sweep.COLUMNS] for r in rows]


@pytest.fixture(scope="module")
def fmus():
    for f in FMUS.values():
        if not f.exists():
            pytest.fail(f"{f} missing: run `cargo xtask fmu` first")
    return FMUS


@pytest.fixture(scope="module")
def serial(fmus):
    # one partition: one instance of each FMU for all 16 points, fmi2Reset between them
    return sweep.run_serial(points16(), fmus, CONFIG)


def test_a_bad_parameter_is_reported_in_its_row_and_the_sweep_goes_on(serial):
    assert [r["index"] for r in serial] == list(range(16))
    bad = serial[BAD]
    assert "damping = -1" in bad["error"] and "must be >= 0" in bad["error"], bad["error"]
    assert bad["deployed"] is False
    for r in serial:
        if r["index"] == BAD:
            continue
        assert r["error"] == "", r
        assert r["peak_interface_torque_Nm"] > 0 and r["final_attitude_change_deg"] > 0
        assert r["deployed"] and 0 < r["latch_time_s"] <= CONFIG["stop"] and r["latch_energy_J"] > 0, r
    # fmi2Reset restores everything: point 3 ran serially on instances reset after points 0-2,
    # here on fresh ones
    fresh = sweep.run_serial([points16()[3]], FMUS, CONFIG)
    assert table(fresh) == table([serial[3]])


def test_the_sweep_on_a_local_cluster_matches_the_serial_run_bit_for_bit(serial, fmus, tmp_path):
    cluster = sweep.local_cluster(2)
    try:
        from dask.distributed import Client

        with Client(cluster) as client:
            assert len(client.scheduler_info()["workers"]) == 2
            # 5 partitions over 2 workers: points run after others, on reset instances, in
            # another order than serially
            rows = sweep.run_dask(points16(), fmus, CONFIG, client, n_partitions=5, progress=False)
    finally:
        cluster.close()
    assert table(rows) == table(serial)
    sweep.write_csv(tmp_path / "dask.csv", rows)
    sweep.write_csv(tmp_path / "serial.csv", serial)
    assert (tmp_path / "dask.csv").read_bytes() == (tmp_path / "serial.csv").read_bytes()


def test_an_existing_cluster_gets_the_fmus_with_the_tasks(serial, fmus, tmp_path):
    """`--scheduler`: a scheduler and a worker started as processes of their own, in a temporary
    directory (no checkout on their path, their own TMPDIR), on loopback."""
    bin_dir = Path(sys.executable).parent
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    worker_tmp = tmp_path / "worker-tmp"
    worker_tmp.mkdir()
    scheduler_file = tmp_path / "scheduler.json"
    common = ["--scheduler-file", str(scheduler_file)]
    procs = []
    try:
        procs.append(
            subprocess.Popen(
                [str(bin_dir / "dask"), "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard", *common],
                cwd=tmp_path,
                env=env,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
        )
        deadline = time.monotonic() + CLUSTER_UP_TIMEOUT
        while not scheduler_file.exists() and time.monotonic() < deadline:
            time.sleep(0.2)
        assert scheduler_file.exists(), "the scheduler did not start"
        address = json.loads(scheduler_file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        procs.append(
            subprocess.Popen(
                [str(bin_dir / "dask"), "worker", "--nthreads", "1", "--no-dashboard", "--local-directory", str(tmp_path / "w"), *common],
                cwd=tmp_path,
                env={**env, "TMPDIR": str(worker_tmp)},
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
        )
        from dask.distributed import Client

        with Client(address, timeout=CLUSTER_UP_TIMEOUT) as client:
            client.wait_for_workers(1, timeout=CLUSTER_UP_TIMEOUT)
            worker_cwd = client.run(os.getcwd)
            assert list(worker_cwd.values()) == [str(tmp_path)]
        out = tmp_path / "out"
        r = subprocess.run(
            [
                sys.executable,
                str(ROOT / "examples" / "sweep.py"),
                "--scheduler",
                address,
                "--preload",
                "1.3,2.0",
                "--damping=-1,2",
                "--coulomb",
                "0.1",
                "--step",
                str(CONFIG["step"]),
                "--stop",
                str(CONFIG["stop"]),
                "--no-progress",
                "--out",
                str(out),
            ],
            capture_output=True,
            text=True,
            timeout=600,
        )
        assert r.returncode == 0, r.stdout + r.stderr
        assert "2 failed" in r.stdout and "point 0 failed" in r.stdout, r.stdout
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()
    # the worker wrote the shipped FMUs into its own temporary directory
    shipped = sorted(p.name for p in worker_tmp.glob("screwfmu-sweep-*/*.fmu"))
    assert shipped == ["DoubleHoopTruss.fmu", "SpacecraftBus.fmu"]
    lines = (out / "sweep.csv").read_text().splitlines()
    assert lines[0] == ",".join(sweep.COLUMNS)
    got = [line.split(",", 1)[1] for line in lines[1:]]
    # the same parameters in the serial run: (1.3, 2, 0.1) is serial point 7, (2.0, 2, 0.1) 15
    want = [",".join(row[1:]) for row in table([serial[7], serial[15]])]
    assert got[1] == want[0] and got[3] == want[1]
    assert "damping = -1: must be >= 0" in got[0] and "damping = -1: must be >= 0" in got[2]
    assert (out / "sweep.png").stat().st_size > 0
