"""How FMPy's container FMU (fmpy.container_fmu, FMPy 0.3.32) exchanges values: two FirstOrder
FMUs, A.x -> B.u (x is a state output, no feedthrough), A.u = 1, at a 0.1 s step. Prints one
JSON object: the container's A.x and B.x at each communication point, and B.x recomputed
in Python for B's input at t being A.x(t) ("fresh") and A.x(t - h) ("late"), with FirstOrder's
own formula x(t+h) = k u + (x - k u) exp(-h/T) (k = T = 1).

Usage: python fmpy_container_exchange.py FIRSTORDER.fmu
"""

import contextlib
import json
import math
import shutil
import sys
import tempfile
from pathlib import Path

import fmpy
from fmpy import read_model_description
from fmpy.container_fmu import Configuration
from fmpy.container_fmu.cli import create_container_fmu
from fmpy.container_fmu.config import Component, Connection
from fmpy.model_description import CoSimulation, ModelDescription, ModelVariable, Unknown

from fmpy_container import patch_connection_types

H = 0.1


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    work = Path(tempfile.mkdtemp(prefix="a1-exchange-"))
    fo = Path(sys.argv[1])
    # The container extracts each FMU under its file's stem: B needs a file of its own.
    fo_b = work / "FirstOrderB.fmu"
    shutil.copy(fo, fo_b)
    md = read_model_description(str(fo))
    a = Component(name="A", filename=fo, modelDescription=md)
    b = Component(name="B", filename=fo_b, modelDescription=md)
    v = {x.name: x for x in md.modelVariables}
    c = ModelDescription(fmiVersion="2.0", modelName="Exchange")
    c.guid = "{exchange}"
    c.coSimulation = CoSimulation(modelIdentifier="container_fmu", fixedInternalStepSize=H)
    c.modelVariables.append(ModelVariable(name="time", type="Real", causality="independent", variability="continuous"))
    mappings = {}
    for name, comp, inner, causality in [("Au", a, "u", "input"), ("Ax", a, "x", "output"), ("Bx", b, "x", "output")]:
        m = ModelVariable(name=name, type="Real", causality=causality, variability="continuous")
        if causality == "input":
            m.start = "1.0"
        m.valueReference = len(c.modelVariables)
        c.modelVariables.append(m)
        mappings[m] = [(comp, v[inner])]
        if causality == "output":
            c.outputs.append(Unknown(index=len(c.modelVariables), variable=m))
    config = Configuration(
        parallelDoStep=False,
        modelDescription=c,
        components=[a, b],
        connections=[Connection(startElement=a, startConnectors=[v["x"]], endElement=b, endConnectors=[v["u"]])],
        variableMappings=mappings,
    )
    (work / "unzip").mkdir()
    fmu = work / "Exchange.fmu"
    create_container_fmu(config, work / "unzip", fmu)
    patch_connection_types(fmu)
    with contextlib.redirect_stdout(sys.stderr):
        res = fmpy.simulate_fmu(str(fmu), stop_time=0.5, output_interval=H, output=["Ax", "Bx"])
    step = lambda x, u: u + (x - u) * math.exp(-H)  # noqa: E731
    fresh, late = [0.0], [0.0]
    ax, prev, bf, bl = 0.0, 0.0, 0.0, 0.0
    for _ in range(len(res) - 1):
        bf, bl, prev = step(bf, ax), step(bl, prev), ax
        ax = step(ax, 1.0)
        fresh.append(bf)
        late.append(bl)
    print(json.dumps({
        "time": [float(t) for t in res["time"]],
        "Ax": [float(x) for x in res["Ax"]],
        "Bx": [float(x) for x in res["Bx"]],
        "fresh": fresh,
        "late": late,
    }))
    return 0


if __name__ == "__main__":
    sys.exit(main())
