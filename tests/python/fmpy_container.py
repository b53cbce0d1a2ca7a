"""FMPy's container FMU (fmpy.container_fmu, FMPy 0.3.32) of the shipped system: the
components and connections read from the .ssd, the parameters our master's run set
(`parameters_set` of its run.json: the course's stones, the payload, ...) exposed as the
container's parameters with those start values, and the named variables as its outputs.
The container is then run with `fmpy.simulate_fmu`, and one JSON object is printed as the
last line of stdout, after `RESULT `:

    {"time_s": 15.0, "rows": 1501, "values": {"Tracker.jumps": 10, ...}, "csv": OUT.csv}

FMPy's container has one fixed internal step for every component (`fixedStepSize`); at each
of its steps it copies the connections' source values to their destinations and steps every
component (a state output reaches its destination before that destination steps from the
same time). 1/30 s is not a multiple of a 1 ms step, so the MPC is stepped every 1 ms like
the others and keeps its own 30 Hz clock (as under libcosim).

Usage: python fmpy_container.py SYSTEM.ssd RUN.json FMU_DIR STOP_TIME STEP OUT.csv VAR...
"""

import json
import os
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import fmpy
from fmpy import read_model_description
from fmpy.container_fmu import Configuration
from fmpy.container_fmu.cli import create_container_fmu
from fmpy.container_fmu.config import Component, Connection
from fmpy.model_description import CoSimulation, DefaultExperiment, ModelDescription, ModelVariable, Unknown

SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"


def patch_connection_types(fmu: Path) -> None:
    """FMPy 0.3.32 writes an FMI 2.0 connection's type as the FMI 2 name ("Real",
    "Integer"), which its own container binary refuses ("unknown variant `Real`"); its
    variables are mapped to "Float64" / "Int32" already. Rewrite the connections' types the
    same way inside the archive."""
    import zipfile

    names = {"Real": "Float64", "Integer": "Int32"}
    with zipfile.ZipFile(fmu) as z:
        entries = {i.filename: z.read(i.filename) for i in z.infolist()}
    config = json.loads(entries["resources/container.json"])
    for c in config["connections"]:
        c["variableType"] = names.get(c["variableType"], c["variableType"])
    entries["resources/container.json"] = json.dumps(config, indent=4).encode()
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in entries.items():
            z.writestr(name, data)


def main() -> int:
    if len(sys.argv) < 8:
        print(__doc__, file=sys.stderr)
        return 2
    ssd, run_json, fmu_dir, stop, step, out_csv = sys.argv[1:7]
    wanted = sys.argv[7:]
    stop, step = float(stop), float(step)
    root = ET.parse(ssd).getroot()
    components = {}
    for c in root.iter(SSD + "Component"):
        path = Path(fmu_dir) / os.path.basename(c.get("source"))
        md = read_model_description(str(path))
        components[c.get("name")] = (Component(name=c.get("name"), filename=path, modelDescription=md), md)

    def var(component, name):
        md = components[component][1]
        match = [v for v in md.modelVariables if v.name == name]
        if not match:
            raise SystemExit(f"{component}.{name}: no such variable")
        return match[0]

    connections = [
        Connection(
            startElement=components[c.get("startElement")][0],
            startConnectors=[var(c.get("startElement"), c.get("startConnector"))],
            endElement=components[c.get("endElement")][0],
            endConnectors=[var(c.get("endElement"), c.get("endConnector"))],
        )
        for c in root.iter(SSD + "Connection")
    ]

    container = ModelDescription(fmiVersion="2.0", modelName="A1JumpingContainer")
    container.guid = "{a1-jumping-container}"
    container.coSimulation = CoSimulation(modelIdentifier="container_fmu", fixedInternalStepSize=step)
    container.defaultExperiment = DefaultExperiment(startTime="0", stopTime=str(stop), stepSize=str(step))
    # The container's binary takes value reference 0 as the independent variable `time` and
    # numbers its mapped variables from 1 (FMPy's own examples start with it).
    container.modelVariables.append(
        ModelVariable(name="time", type="Real", causality="independent", variability="continuous")
    )
    mappings = {}
    start_values = {}

    def expose(name, causality, start=None):
        component, variable = name.split(".", 1)
        inner = var(component, variable)
        v = ModelVariable(name=name, type=inner.type, causality=causality,
                          variability=inner.variability if causality == "parameter" else None)
        if causality == "parameter":
            v.variability = "fixed" if inner.variability == "fixed" else "tunable"
            v.initial = "exact"
            v.start = start
        else:
            v.variability = inner.variability
        v.valueReference = len(container.modelVariables)
        container.modelVariables.append(v)
        mappings[v] = [(components[component][0], inner)]
        return v

    with open(run_json) as f:
        record = json.load(f)
    for p in record["parameters_set"]:
        value = p["value"]
        # The container reads start values as strings (FMI XML literals).
        literal = str(value).lower() if isinstance(value, bool) else repr(value) if isinstance(value, float) else str(value)
        v = expose(p["variable"], "parameter", literal)
        start_values[v.name] = value
    for name in wanted:
        v = expose(name, "output")
        container.outputs.append(Unknown(index=container.modelVariables.index(v) + 1, variable=v))

    config = Configuration(
        parallelDoStep=False,
        modelDescription=container,
        components=[c for c, _ in components.values()],
        connections=connections,
        variableMappings=mappings,
    )
    work = Path(tempfile.mkdtemp(prefix="a1-container-"))
    fmu = work / "A1JumpingContainer.fmu"
    (work / "unzip").mkdir()  # FMPy removes and recreates it
    create_container_fmu(config, work / "unzip", fmu)
    patch_connection_types(fmu)
    with __import__("contextlib").redirect_stdout(sys.stderr):
        res = fmpy.simulate_fmu(
            str(fmu),
            stop_time=stop,
            output_interval=step,
            output=wanted,
        )
    fmpy.util.write_csv(out_csv, res)
    last = {name: res[name][-1].item() for name in wanted}
    result = {"time_s": float(res["time"][-1]), "rows": len(res), "values": last, "csv": out_csv}
    print("RESULT " + json.dumps(result), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
