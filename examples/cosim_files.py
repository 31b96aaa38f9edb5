"""Write a co-simulation system of FMUs as an SSP file (for fmpy.ssp.simulation.simulate_ssp) and
as an fmucontainer JSON description (fmu-manipulation-toolbox 2.0), from one Python description.

A system is a `System`: named components (instance name -> FMU file), their parameters
(start values set before initialization), and connections (output -> input, scalar variables).

Quirks of fmpy 0.3.32's SSP runner that this module works around or states (checked by
tests/python/test_coupling.py):

- `simulate_ssp` reads the SSD's parameter bindings but does not apply them: it applies only the
  `parameter_set` argument, with names `<component>.<variable>`. `ssp_parameter_set` reads the
  binding written here back in that form.
- An input connector without a connection is silently wired to the previous input's source (a
  stale loop variable in `fmpy.ssp.ssd.get_connections`), or raises NameError if it is the first:
  so `write_ssp` declares an input connector only for a connected input (each input connected
  at most once: `System.check`); the FMU's other inputs are not connectors and keep their start
  values (the torque-driven hoop's angle_in, speed_in, accel_in, torque_in here).
- Every connector starts at 0.0 and connections are applied after each step (Jacobi: all FMUs step
  from the previous step's outputs), so the first step sees 0.0 on every connected input, not the
  source's start or initial value. A motion-driven mechanism (angle_in > 0 required) cannot be
  run that way; the torque-driven one (which ignores angle_in) and zero-at-rest coupling ports can.
- The result row labelled t holds the outputs at t + h (after the step from t), and the time is
  summed (t += h), so it drifts from k h by rounding.

fmucontainer 2.0 reads an SSP's connections but not its parameter bindings, so the container is
built from a JSON description (with `start` values) instead. Its default mode is Jacobi (bit for
bit the master's Jacobi loop), `sequential` is Gauss-Seidel in the order of the `fmu` list; it
initializes the FMUs in that order and passes the links during initialization (so a later FMU
starts with the earlier ones' initial outputs as inputs); it exposes every linked output as a
local variable named `<instance>.<variable>` (the FMU name's stem), so such an output must not
be exposed again under that name.
"""

import json
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

SSD_NS = {
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}


@dataclass
class System:
    """A co-simulation system: components, parameters, connections, outputs to record."""

    name: str
    # instance name -> FMU file (a path)
    components: dict
    # (instance, variable) -> value (int for Integer parameters, float for Real)
    parameters: dict = field(default_factory=dict)
    # ((from instance, output), (to instance, input))
    connections: list = field(default_factory=list)
    # (instance, output) recorded besides the connected ones
    outputs: list = field(default_factory=list)
    # the order the container steps them in sequential mode (Gauss-Seidel); default: as given
    order: list = None

    def check(self):
        seen = set()
        for (src, out), (dst, inp) in self.connections:
            for inst in (src, dst):
                if inst not in self.components:
                    raise ValueError(f"connection names an unknown component {inst!r}")
            if (dst, inp) in seen:
                raise ValueError(f"input {dst}.{inp} is connected twice")
            seen.add((dst, inp))

    def connectors(self, inst):
        """(name, kind) of the connectors of one component: every connected input and output,
        the recorded outputs, and the parameters."""
        ins = [inp for _, (dst, inp) in self.connections if dst == inst]
        outs = []
        for (src, out), _ in self.connections:
            if src == inst and out not in outs:
                outs.append(out)
        for src, out in self.outputs:
            if src == inst and out not in outs:
                outs.append(out)
        pars = [var for (i, var) in self.parameters if i == inst]
        return [(n, "input") for n in ins] + [(n, "output") for n in outs] + [(n, "parameter") for n in pars]


def _value_xml(value):
    if isinstance(value, bool):
        return f'<ssv:Boolean value="{str(value).lower()}"/>'
    if isinstance(value, int):
        return f'<ssv:Integer value="{value}"/>'
    return f'<ssv:Real value="{float(value)!r}"/>'


def ssd_text(system, stop_time, step_size):
    """SystemStructure.ssd (SSP 1.0) of the system; FMUs under resources/."""
    system.check()
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<ssd:SystemStructureDescription "
        + " ".join(f'xmlns:{k}="{v}"' for k, v in SSD_NS.items())
        + f' name={quoteattr(system.name)} version="1.0" generationTool="screwfmu examples/cosim_files.py">',
        f"  <ssd:System name={quoteattr(system.name)}>",
    ]
    if system.parameters:
        lines += [
            "    <ssd:ParameterBindings>",
            "      <ssd:ParameterBinding>",
            "        <ssd:ParameterValues>",
            '          <ssv:ParameterSet version="1.0" name="parameters">',
            "            <ssv:Parameters>",
        ]
        for (inst, var), value in system.parameters.items():
            lines.append(f"              <ssv:Parameter name={quoteattr(inst + '.' + var)}>{_value_xml(value)}</ssv:Parameter>")
        lines += [
            "            </ssv:Parameters>",
            "          </ssv:ParameterSet>",
            "        </ssd:ParameterValues>",
            "      </ssd:ParameterBinding>",
            "    </ssd:ParameterBindings>",
        ]
    lines.append("    <ssd:Elements>")
    for inst, fmu in system.components.items():
        lines.append(
            f"      <ssd:Component name={quoteattr(inst)} source={quoteattr('resources/' + Path(fmu).name)} type=\"application/x-fmu-sharedlibrary\">"
        )
        lines.append("        <ssd:Connectors>")
        for name, kind in system.connectors(inst):
            lines.append(f"          <ssd:Connector name={quoteattr(name)} kind=\"{kind}\"/>")
        lines.append("        </ssd:Connectors>")
        lines.append("      </ssd:Component>")
    lines.append("    </ssd:Elements>")
    lines.append("    <ssd:Connections>")
    for (src, out), (dst, inp) in system.connections:
        lines.append(
            f"      <ssd:Connection startElement={quoteattr(src)} startConnector={quoteattr(out)} "
            f"endElement={quoteattr(dst)} endConnector={quoteattr(inp)}/>"
        )
    lines.append("    </ssd:Connections>")
    lines.append("  </ssd:System>")
    lines.append(f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{float(stop_time)!r}"/>')
    lines.append("</ssd:SystemStructureDescription>")
    del step_size  # SSP 1.0 has no place for the master's step; simulate_ssp takes it as an argument
    return "\n".join(lines) + "\n"


def write_ssp(path, system, stop_time, step_size):
    """The .ssp archive: SystemStructure.ssd + resources/<each FMU>."""
    text = ssd_text(system, stop_time, step_size)
    path = Path(path)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", text)
        for fmu in sorted({str(f) for f in system.components.values()}):
            z.write(fmu, "resources/" + Path(fmu).name)
    return path


def ssp_parameter_set(ssp_path):
    """The SSD's system-level parameter binding as the ParameterSet simulate_ssp applies."""
    from fmpy.ssp.ssd import read_ssd  # validates the SSD against the SSP 1.0 schema

    ssd = read_ssd(str(ssp_path))
    sets = [pv for b in ssd.system.parameterBindings for pv in b.parameterValues]
    if len(sets) != 1:
        raise ValueError(f"{ssp_path}: expected one parameter set, found {len(sets)}")
    return sets[0]


def container_json(system, container_name, step_size, sequential, mt=False, fmu_dir="."):
    """fmucontainer's JSON description. FMU instances are named `<instance>.fmu` and mapped to
    their files by `path` (relative to fmu_dir, where fmucontainer is run with -fmu-directory).
    Recorded outputs are exposed as `<instance>.<variable>` (linked ones are locals of that name);
    no inputs are exposed (every input is connected)."""
    system.check()
    order = system.order or list(system.components)
    data = {
        "name": container_name,
        "step_size": step_size,
        "mt": mt,
        "sequential": sequential,
        "auto_link": False,
        "auto_input": False,
        "auto_output": False,
        "fmu": [f"{inst}.fmu" for inst in order],
        "path": {f"{inst}.fmu": str(Path(system.components[inst]).resolve().relative_to(Path(fmu_dir).resolve())) for inst in order},
        "link": [[f"{s}.fmu", o, f"{d}.fmu", i] for (s, o), (d, i) in system.connections],
        "output": [],
        "start": [[f"{inst}.fmu", var, str(value)] for (inst, var), value in system.parameters.items()],
    }
    # fmucontainer exposes every linked output as a local variable named `<instance>.<variable>`
    # (the FMU name's stem): exposing it as an output too would duplicate the name.
    linked = {so for so, _ in system.connections}
    outs = []
    for so in system.outputs:
        if so not in linked and so not in outs:
            outs.append(so)
    data["output"] = [[f"{s}.fmu", o, f"{s}.{o}"] for s, o in outs]
    return data


def build_container(system, out_fmu, step_size, sequential, mt=False, fmucontainer=None):
    """Run fmucontainer on the JSON description; the FMUs must all be in one directory, where the
    JSON is written and the container is built. Returns the container's path."""
    import subprocess
    import sys

    if fmucontainer is None:  # the console script installed next to this interpreter (.venv/bin)
        fmucontainer = str(Path(sys.executable).parent / "fmucontainer")
    out_fmu = Path(out_fmu).resolve()
    fmu_dir = out_fmu.parent
    for f in system.components.values():
        if Path(f).resolve().parent != fmu_dir.resolve():
            raise ValueError(f"{f} is not in {fmu_dir}: copy the FMUs next to the container first")
    desc = fmu_dir / (out_fmu.stem + ".json")
    data = container_json(system, out_fmu.name, step_size, sequential, mt, fmu_dir=fmu_dir)
    data["path"] = {k: Path(v).name for k, v in data["path"].items()}
    desc.write_text(json.dumps(data, indent=2))
    proc = subprocess.run(
        [fmucontainer, "-fmu-directory", str(fmu_dir), "-container", desc.name],
        capture_output=True,
        text=True,
        cwd=fmu_dir,
    )
    if proc.returncode != 0 or not out_fmu.exists():
        raise RuntimeError(f"fmucontainer failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}")
    return out_fmu
