"""FMPy as the reference master for the conformance FMUs: `simulate_fmu` at a fixed step,
every output recorded at every step. Prints one JSON object on stdout:

    {"names": ["time", "counter", ...], "rows": [[0.0, 1, ...], ...]}

Reals are written with repr() (shortest round trip), so the Rust side compares them bit for
bit; Integers and Booleans as integers, Strings as strings.
Usage: python conformance.py FILE.fmu STEP STOP_TIME [NAME=VALUE ...]

Each NAME=VALUE is a start value (FMPy's `start_values`), typed by the variable's type in the
model description (Booleans as true/false or 1/0), as `orchestrator run --set NAME=VALUE`.
"""

import json
import sys

import fmpy
import fmpy.simulation


def plain(v):
    if isinstance(v, bytes):
        return v.decode()
    if hasattr(v, "item"):
        v = v.item()
    if isinstance(v, bool):
        return int(v)
    return v


def main() -> int:
    if len(sys.argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    filename, step, stop = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    md = fmpy.read_model_description(filename)
    types = {v.name: v.type for v in md.modelVariables}
    start_values = {}
    for arg in sys.argv[4:]:
        name, value = arg.split("=", 1)
        kind = types[name]
        if kind == "Real":
            start_values[name] = float(value)
        elif kind in ("Integer", "Enumeration"):
            start_values[name] = int(value)
        elif kind == "Boolean":
            start_values[name] = value in ("true", "1")
        else:
            start_values[name] = value
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    # FMPy's Recorder keeps Real, Integer and Boolean columns only: the String outputs are read
    # in the same sample() calls, so they line up row for row with the numbers.
    string_outputs = [
        v for v in md.modelVariables if v.causality == "output" and v.type == "String"
    ]
    string_rows = []

    class StringRecorder(fmpy.simulation.Recorder):
        def sample(self, time, force=False):
            super().sample(time, force)
            if string_outputs:
                values = self.fmu.getString([v.valueReference for v in string_outputs])
                string_rows.append([plain(v) for v in values])

    fmpy.simulation.Recorder = StringRecorder
    res = fmpy.simulate_fmu(
        filename,
        fmi_type="CoSimulation",
        stop_time=stop,
        step_size=step,
        output_interval=step,
        output=outputs,
        start_values=start_values,
        validate=False,
    )
    names = list(res.dtype.names)

    names += [v.name for v in string_outputs]
    rows = [[plain(r[n]) for n in res.dtype.names] for r in res]
    if string_outputs:
        assert len(string_rows) == len(rows), (len(string_rows), len(rows))
        rows = [r + t for r, t in zip(rows, string_rows)]
    json.dump({"names": names, "rows": rows}, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
