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
