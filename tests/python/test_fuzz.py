"""The call-sequence fuzzer (tests/fuzz/fmi2fuzz.py, issue 14) on every packaged FMU.

Each FMU in target/fmu/ (whatever `cargo xtask fmu` packaged, FMUs built from mechanism files
included) gets SCREWFMU_FUZZ_SEQUENCES sequences (default 200) in each mode, from a fixed
seed: 0 crashes, 0 hangs, 0 writes outside the output arrays, every error of a live instance
logged, the witness instance untouched. Every sequence that ever failed is kept in
tests/fuzz/regressions/ and replayed here. The figures of the run are written to
target/fuzz/figures.json; the long run is scripts/fuzz_fmus.py (docs/robustness.md).
"""

import json
import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "fuzz"))
import fmi2fuzz  # noqa: E402

FMUS = sorted((ROOT / "target" / "fmu").glob("*.fmu"))
REGRESSIONS = sorted((ROOT / "tests" / "fuzz" / "regressions").glob("*.json"))
SEQUENCES = int(os.environ.get("SCREWFMU_FUZZ_SEQUENCES", "200"))
SEED = 14
# A sequence is at most ~60 calls (a few hoop steps); 20 s is a hang on any machine.
TIMEOUT = 20.0
FIGURES = ROOT / "target" / "fuzz" / "figures.json"


@pytest.fixture(scope="module")
def loaded(tmp_path_factory):
    if not FMUS:
        pytest.fail("no FMU in target/fmu: run `cargo xtask fmu` first")
    return fmi2fuzz.load(FMUS, tmp_path_factory.mktemp("fuzz"))


@pytest.fixture(scope="module")
def figures():
    collected = []
    yield collected
    FIGURES.parent.mkdir(parents=True, exist_ok=True)
    FIGURES.write_text(json.dumps(collected, indent=1) + "\n")


@pytest.mark.parametrize("mode", ["values", "pointers"])
@pytest.mark.parametrize("k", range(len(FMUS)), ids=[p.stem for p in FMUS])
def test_no_call_sequence_crashes_hangs_or_writes_outside(loaded, figures, k, mode):
    fig = fmi2fuzz.campaign(fmi2fuzz.fmu_order(loaded, k), mode, SEQUENCES, SEED, TIMEOUT)
    figures.append(fig)
    assert fig["sequences"] == SEQUENCES
    assert fig["calls"] > 10 * SEQUENCES, "the sequences made hardly any calls"
    statuses = fig["statuses"]
    assert statuses.get("OK", 0) > 0 and statuses.get("Error", 0) > 0, statuses
    assert not fig["failures"], fig["failures"][:5]


def test_every_crash_found_so_far_stays_fixed(loaded):
    by_id = {f.id: f for f in loaded}
    replayed = 0
    for path in REGRESSIONS:
        r = fmi2fuzz.replay(by_id, path, TIMEOUT)
        if r is None:
            continue  # made on FMUs that are not packaged here
        replayed += 1
        assert r == ("pass", ""), f"{path.name}: {r}"
    assert replayed > 0, "no regression sequence could be replayed"
