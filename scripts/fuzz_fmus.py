"""The long fuzzing run of docs/robustness.md (issue 14): the call-sequence fuzzer of
tests/fuzz/fmi2fuzz.py on every packaged FMU, both modes, many more sequences than the tests.

    cargo xtask fmu
    .venv/bin/python scripts/fuzz_fmus.py --sequences 2000 --seed 1   # per FMU and mode

Prints the figures (sequences, calls, statuses, crashes, hangs, other failures per FMU and
mode) as the Markdown table of docs/robustness.md; failing sequences are saved, minimized,
into --save (default target/fuzz/found/) to be added to tests/fuzz/regressions/ under a name
that says what they do. Exits non-zero on any failure. Other FMUs: pass their paths.
"""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "fuzz"))
import fmi2fuzz  # noqa: E402

if __name__ == "__main__":
    args = sys.argv[1:]
    if not any(a.endswith(".fmu") for a in args):
        args += [str(p) for p in sorted((ROOT / "target" / "fmu").glob("*.fmu"))]
    if "--save" not in args:
        args += ["--save", str(ROOT / "target" / "fuzz" / "found")]
    if "--sequences" not in args:
        args += ["--sequences", "2000"]
    sys.exit(fmi2fuzz.main(args))
