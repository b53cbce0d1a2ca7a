"""FMPy as the reference master for the conformance FMUs: `simulate_fmu` at a fixed step,
every output recorded at every step. Prints one JSON object on stdout:

    {"names": ["time", "counter", ...], "rows": [[0.0, 1, ...], ...]}

Reals are written with repr() (shortest round trip), so the Rust side compares them bit for
bit; Integers and Booleans as integers, Strings as strings.
Usage: python conformance.py FILE.fmu STEP STOP_TIME
"""

import json
import sys

import fmpy


def main() -> int:
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    filename, step, stop = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    md = fmpy.read_model_description(filename)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    res = fmpy.simulate_fmu(
        filename,
        fmi_type="CoSimulation",
        stop_time=stop,
        step_size=step,
        output_interval=step,
        output=outputs,
        validate=False,
    )
    names = list(res.dtype.names)

    def plain(v):
        if isinstance(v, bytes):
            return v.decode()
        if hasattr(v, "item"):
            v = v.item()
        if isinstance(v, bool):
            return int(v)
        return v

    rows = [[plain(r[n]) for n in names] for r in res]
    json.dump({"names": names, "rows": rows}, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
