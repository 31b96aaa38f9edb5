"""The example mechanism files made by examples/mechanisms/generate.py (issue 10 item 5).

The committed files must be what the script writes now with its defaults, and the script's
parameters must give files that `screwfmu mobility` reads with DOF 1 (the Rust tests,
tests/it/mechanism_file.rs and cli_file.rs, check the committed files in depth).
Run: `pytest tests/python -q -k mechanism_examples`.
"""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples" / "mechanisms"
GENERATE = EXAMPLES / "generate.py"

# (subcommand, committed file written by the subcommand with its defaults)
GENERATED = [
    ("mast", "lazy_tongs4.toml"),
    ("bennett", "bennett.toml"),
    ("ring", "hoberman_ring6.toml"),
]


def generate(*args):
    return subprocess.run(
        [sys.executable, str(GENERATE), *args], check=True, capture_output=True, text=True
    ).stdout


@pytest.mark.parametrize("kind,name", GENERATED)
def test_committed_examples_are_what_the_generator_writes(kind, name):
    committed = (EXAMPLES / name).read_text(encoding="utf-8")
    assert generate(kind) == committed, (
        f"examples/mechanisms/{name} is stale: regenerate it with "
        f"`python3 examples/mechanisms/generate.py {kind} --out examples/mechanisms/{name}`"
    )


def screwfmu():
    exe = ROOT / "target" / "debug" / "screwfmu"
    if not exe.exists():
        subprocess.run(["cargo", "build", "--quiet", "--bin", "screwfmu"], cwd=ROOT, check=True)
    return str(exe)


@pytest.mark.parametrize(
    "args",
    [
        ["mast", "--sles", "1"],
        ["mast", "--sles", "12", "--angle", "50", "--to", "120"],
        ["ring", "--units", "3", "--angle", "90", "--to", "100"],
        ["ring", "--units", "24"],
        ["bennett", "--alpha", "0.3", "--beta", "1.4", "--angle", "2.0"],
    ],
)
def test_generated_mechanisms_have_dof_1(tmp_path, args):
    path = tmp_path / "m.toml"
    path.write_text(generate(*args), encoding="utf-8")
    report = subprocess.run(
        [screwfmu(), "mobility", str(path)], check=True, capture_output=True, text=True
    ).stdout
    dof = next(line for line in report.splitlines() if line.startswith("DOF:"))
    assert dof.split(":", 1)[1].strip() == "1", report
    assert "motion and packaging:   possible" in report, report


def test_the_generator_refuses_nonsense():
    for args in (["mast", "--sles", "0"], ["ring", "--units", "2"], ["bennett", "--alpha", "0"]):
        r = subprocess.run([sys.executable, str(GENERATE), *args], capture_output=True, text=True)
        assert r.returncode != 0, args
        assert r.stderr.strip().count("\n") == 0, r.stderr
        assert "generate.py" in r.stderr, r.stderr
