"""The A1 jumping loop (plant, tracker, MPC) under FMPy as a single-rate third-party master:
every FMU stepped every STEP seconds, values passed along the SSP system's connections in
dependency order, as any fixed-step FMI 2.0 master would. Nothing of our own master is used:
the FMUs are loaded by FMPy, the wiring is read from the .ssd with the standard library, and
the parameters are the ones a run of our master applied (its run.json `parameters_set`).

Writes the plant's outputs every DECIMATION steps to OUT.csv (header `time`, `Plant.<name>`;
floats with repr(), so the Rust side compares them bit for bit with our master's results.csv).

Usage: python fmpy_closed_loop.py SYSTEM.ssd RUN.json FMU_DIR STOP_TIME STEP DECIMATION OUT.csv
(STEP as a fraction, e.g. 1/1000: communication points are k * STEP correctly rounded, as our
master computes them.)
"""

import csv
import json
import os
import sys
import xml.etree.ElementTree as ET
from fractions import Fraction

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"


def read_system(path):
    root = ET.parse(path).getroot()
    components = {
        c.get("name"): os.path.basename(c.get("source"))
        for c in root.iter(SSD + "Component")
    }
    connections = [
        (c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
        for c in root.iter(SSD + "Connection")
    ]
    return components, connections


class Component:
    def __init__(self, name, fmu_path):
        self.name = name
        self.md = read_model_description(fmu_path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.dir = extract(fmu_path)
        self.slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )

    def get(self, names):
        """Values of `names` by type, one call per type."""
        out = {}
        for kind, getter in (("Real", self.slave.getReal), ("Integer", self.slave.getInteger),
                             ("Enumeration", self.slave.getInteger), ("Boolean", self.slave.getBoolean)):
            sel = [n for n in names if self.vars[n].type == kind]
            if sel:
                for n, x in zip(sel, getter([self.vars[n].valueReference for n in sel])):
                    out[n] = x
        return out

    def set(self, values):
        for kind, setter in (("Real", self.slave.setReal), ("Integer", self.slave.setInteger),
                             ("Enumeration", self.slave.setInteger), ("Boolean", self.slave.setBoolean)):
            sel = [(n, x) for n, x in values.items() if self.vars[n].type == kind]
            if sel:
                setter([self.vars[n].valueReference for n, _ in sel], [x for _, x in sel])


def main():
    if len(sys.argv) != 8:
        print(__doc__, file=sys.stderr)
        return 2
    ssd, run_json, fmu_dir, stop, step, decimation, out_csv = sys.argv[1:]
    step = Fraction(step)
    steps = int(Fraction(stop) / step)
    decimation = int(decimation)
    files, connections = read_system(ssd)
    comps = {name: Component(name, os.path.join(fmu_dir, f)) for name, f in files.items()}

    # Outputs needed by a connection, and each one's inputs (its ModelStructure dependencies;
    # none listed means all inputs).
    needed = {name: sorted({sc for (se, sc, _, _) in connections if se == name}) for name in comps}
    inputs = {name: [(se, sc, ec) for (se, sc, ee, ec) in connections if ee == name] for name in comps}
    depends = {}
    for name, c in comps.items():
        all_inputs = [v.name for v in c.md.modelVariables if v.causality == "input"]
        for o in c.md.outputs:
            deps = o.dependencies
            depends[(name, o.variable.name)] = (
                all_inputs if deps is None else [d.name for d in deps if d.causality == "input"]
            )
    logged = sorted(
        v.name for v in comps["Plant"].md.modelVariables
        if v.causality == "output" and v.type in ("Real", "Integer", "Boolean")
    )

    for c in comps.values():
        c.slave.instantiate()
        c.slave.setupExperiment(startTime=0.0)
    with open(run_json) as f:
        record = json.load(f)
    for p in record["parameters_set"]:
        comp, name = p["variable"].split(".", 1)
        comps[comp].set({name: p["value"]})
    for c in comps.values():
        c.slave.enterInitializationMode()

    values = {}

    def exchange():
        """One communication point: every connection's value, each output read once, after
        the inputs it depends on are set (what a master ordering by feedthrough does)."""
        values.clear()
        set_inputs = {name: set() for name in comps}
        pending = [(name, o) for name in comps for o in needed[name]]
        while pending:
            progressed = False
            for name, o in list(pending):
                c = comps[name]
                wiring = {ec: (se, sc) for (se, sc, ec) in inputs[name]}
                deps = [i for i in depends[(name, o)] if i in wiring]
                if not all(wiring[i] in values for i in deps):
                    continue
                todo = {i: values[wiring[i]] for i in deps if i not in set_inputs[name]}
                c.set(todo)
                set_inputs[name].update(todo)
                values[(name, o)] = c.get([o])[o]
                pending.remove((name, o))
                progressed = True
            if not progressed:
                raise RuntimeError(f"algebraic loop among {pending}")
        # Inputs no output depends on (the plant's torques).
        for name, c in comps.items():
            c.set({ec: values[(se, sc)] for (se, sc, ec) in inputs[name] if ec not in set_inputs[name]})

    exchange()
    for c in comps.values():
        c.slave.exitInitializationMode()

    h = float(step)
    rows = []
    for k in range(steps + 1):
        t = float(k * step)
        exchange()
        if k % decimation == 0:
            plant = comps["Plant"].get(logged)
            rows.append([t] + [plant[n] for n in logged])
        if k == steps:
            break
        for c in comps.values():
            c.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    with open(out_csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time"] + ["Plant." + n for n in logged])
        for r in rows:
            w.writerow([repr(x) if isinstance(x, float) else int(x) for x in r])
    for c in comps.values():
        c.slave.terminate()
        c.slave.freeInstance()
    return 0


if __name__ == "__main__":
    sys.exit(main())
