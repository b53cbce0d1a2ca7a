"""FMPy as the reference for `orchestrator run X.fmu --input input.csv`: reads the input file
with FMPy's own reader (`fmpy.util.read_csv`, as `fmpy simulate --input-file` does), runs
`simulate_fmu` with it, and prints one JSON object on stdout:

    {"fmpy": "<version>", "time": [...], "outputs": {"name": [...]},
     "applied": {"input": [...]}}

`applied[u][k]` is the value FMPy's `Input` class sets for input (or tunable parameter) `u` before the step from
`time[k]` (`after_event=True`, as `simulateCS` calls it); with it the other side can check an
output with direct feedthrough, which FMPy records before it applies the inputs of that time.

Every float is written as the integer of its IEEE-754 bits, so the comparison is exact
whatever the JSON readers do with decimals.
Usage: python fmpy_input.py FILE.fmu INPUT.csv STOP_TIME STEP
"""

import contextlib
import json
import struct
import sys

import numpy as np

import fmpy
from fmpy.simulation import Input
from fmpy.util import read_csv


def bits(x) -> int:
    return struct.unpack("<q", struct.pack("<d", float(x)))[0]


def main() -> int:
    if len(sys.argv) != 5:
        print(__doc__, file=sys.stderr)
        return 2
    filename, csv, stop, step = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
    md = fmpy.read_model_description(filename)
    signals = read_csv(csv)
    outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type != "String"]
    # FMPy prints "Warning: missing input ..." on stdout, which carries the JSON.
    with contextlib.redirect_stdout(sys.stderr):
        res = fmpy.simulate_fmu(
            filename,
            fmi_type="CoSimulation",
            start_time=0.0,
            stop_time=stop,
            output_interval=step,
            input=signals,
            output=outputs,
        )
    t = signals[signals.dtype.names[0]]
    applied = {}
    for v in md.modelVariables:
        # FMPy's Input applies inputs and tunable parameters.
        if (v.causality != "input" and v.variability != "tunable") or v.name not in signals.dtype.names:
            continue
        discrete = not (v.type == "Real" and v.variability not in ("discrete", "tunable"))
        table = np.asarray(np.stack([signals[v.name]]), dtype=np.float64)
        applied[v.name] = [
            bits(Input.interpolate(time=x, t=t, table=table, discrete=discrete, after_event=True)[0][0])
            for x in res["time"]
        ]
    print(
        json.dumps(
            {
                "fmpy": fmpy.__version__,
                "time": [bits(x) for x in res["time"]],
                "outputs": {n: [bits(x) for x in res[n]] for n in outputs},
                "applied": applied,
            }
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
