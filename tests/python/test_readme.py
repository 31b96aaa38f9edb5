"""The README's coupling snippet runs as written and is examples/attitude_coupling.py's default
scheme: the same final hoop angle and bus attitude, bit for bit.

Run after `cargo xtask fmu`: `pytest tests/python/test_readme.py -q`.
"""

import os
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))

import attitude_coupling as ac  # noqa: E402


def readme_snippet(heading):
    """The first ```python block after the README heading `## <heading>`."""
    text = (ROOT / "README.md").read_text()
    section = text.split(f"\n## {heading}\n", 1)[1]
    m = re.search(r"```python\n(.*?)```", section, re.S)
    assert m, f"no python block under '## {heading}'"
    return m.group(1)


def test_readme_coupling_snippet_is_the_default_scheme_bit_for_bit(capsys):
    code = readme_snippet("Coupling a mechanism with the bus")
    cwd = os.getcwd()
    os.chdir(ROOT)  # the snippet names the FMUs relative to the checkout
    try:
        ns = {}
        exec(compile(code, "README.md", "exec"), ns)
    finally:
        os.chdir(cwd)
    assert "hoop at" in capsys.readouterr().out
    res = ac.run_coupled("spring", h=0.01, stop=120.0)  # the default scheme, effector-gauss-seidel
    assert ns["angle"] == res["hoop.angle"][-1]
    assert ns["quaternion"] == [res[f"bus.quaternion[{i}]"][-1] for i in range(1, 5)]
    assert ns["angle"] > ac.THETA1  # it deployed past 118° (and latched at phi)


def test_readme_is_a_newcomers_page_of_at_most_150_lines():
    assert len((ROOT / "README.md").read_text().splitlines()) <= 150


def readme_block(heading, lang):
    text = (ROOT / "README.md").read_text()
    section = text.split(f"\n## {heading}\n", 1)[1].split("\n## ", 1)[0]
    m = re.search(rf"```{lang}\n(.*?)```", section, re.S)
    assert m, f"no {lang} block under '## {heading}'"
    return m.group(1)


def test_readme_mechanism_file_has_dof_1_and_packages_as_written(tmp_path):
    """The README's complete mechanism file: `screwfmu mobility` reports DOF 1 and
    `cargo xtask fmu --mechanism FILE --out PATH` packages it into an FMU that validates and
    runs its default experiment, with a page that names its bodies."""
    import subprocess
    import tomllib
    import zipfile

    from fmpy import simulate_fmu
    from fmpy.validation import validate_fmu

    toml = readme_block("Your own mechanism", "toml")
    commands = readme_block("Your own mechanism", "sh")
    assert "mobility fourbar.toml" in commands and "cargo xtask fmu --mechanism fourbar.toml" in commands
    path = tmp_path / "fourbar.toml"
    path.write_text(toml)
    name = tomllib.loads(toml)["name"]
    subprocess.run(["cargo", "build", "-q", "--bin", "screwfmu"], cwd=ROOT, check=True, timeout=1800)
    r = subprocess.run([str(ROOT / "target" / "debug" / "screwfmu"), "mobility", str(path)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    fields = dict(line.split(":", 1) for line in r.stdout.splitlines() if ":" in line)
    assert fields["DOF"].strip() == "1" and fields["rank"].strip() == "3", r.stdout
    fmu = tmp_path / f"{name}.fmu"
    r = subprocess.run(["cargo", "xtask", "fmu", "--mechanism", str(path), "--out", str(fmu)], cwd=ROOT, capture_output=True, text=True, timeout=1800)
    assert r.returncode == 0, r.stderr
    assert validate_fmu(str(fmu)) == []
    result = simulate_fmu(str(fmu), fmi_type="CoSimulation")  # the default experiment: the scenario
    assert result["time"][-1] > 0 and abs(result["angle"][0] - 1.2) < 1e-12
    with zipfile.ZipFile(fmu) as z:
        page = z.read("documentation/index.html").decode()
    assert all(f"<code>{b}</code>" in page for b in ("ground", "crank", "coupler", "rocker"))
