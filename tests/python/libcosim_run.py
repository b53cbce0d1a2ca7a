"""libcosim (through libcosimpy) as a third-party master of the shipped SSP system, loaded as
shipped: `CosimExecution.from_ssp_file` with no step size, so the step sizes come from the
file's osp:StepSizeHint and osp:FixedStepAlgorithm. Runs until STOP_TIME and prints one JSON
object: the step count, the time reached, and the last values of the named variables.

    {"time_s": 2.0, "steps": 2000, "values": {"Plant.base_z": 0.27, ...}}

With RUN_JSON (our master's run record of a scenario), the parameters that run set
(`parameters_set`: the course's stones, the payload, ...) are given to libcosim as initial
values first, so libcosim runs that scenario.

The JSON is the last line of stdout, after `RESULT `, since libcosim may print too.
Usage: python libcosim_run.py SYSTEM_DIR STOP_TIME [--params RUN_JSON] COMPONENT.VAR...
"""

import json
import sys

from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver


def variable(execution, slaves, name):
    comp, var = name.split(".", 1)
    index = slaves[comp]
    match = [v for v in execution.slave_variables(index) if v.name.decode() == var]
    if not match:
        raise SystemExit(f"{name}: no such variable in libcosim's view of {comp}")
    return index, match[0]


def main() -> int:
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    system, stop = sys.argv[1], float(sys.argv[2])
    wanted = sys.argv[3:]
    params = None
    if wanted[:1] == ["--params"]:
        params, wanted = wanted[1], wanted[2:]
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(ssp_path=system)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    slaves = {s.name.decode(): s.index for s in execution.slave_infos()}
    if params:
        with open(params) as f:
            record = json.load(f)
        for p in record["parameters_set"]:
            index, v = variable(execution, slaves, p["variable"])
            value = p["value"]
            if v.type == CosimVariableType.REAL.value:
                execution.real_initial_value(index, v.reference, float(value))
            elif v.type == CosimVariableType.INTEGER.value:
                execution.integer_initial_value(index, v.reference, int(value))
            elif v.type == CosimVariableType.BOOLEAN.value:
                execution.boolean_initial_value(index, v.reference, bool(value))
            else:
                execution.string_initial_value(index, v.reference, str(value))
    ok = execution.simulate_until(target_time=int(round(stop * 1e9)))
    status = execution.status()
    values = {}
    for name in wanted:
        index, v = variable(execution, slaves, name)
        if v.type == CosimVariableType.REAL.value:
            values[name] = observer.last_real_values(index, [v.reference])[0]
        elif v.type == CosimVariableType.INTEGER.value:
            values[name] = observer.last_integer_values(index, [v.reference])[0]
        elif v.type == CosimVariableType.BOOLEAN.value:
            values[name] = bool(observer.last_boolean_values(index, [v.reference])[0])
        else:
            values[name] = observer.last_string_values(index, [v.reference])[0]
    result = {"ok": bool(ok), "time_s": status.current_time * 1e-9, "values": values}
    print("RESULT " + json.dumps(result), flush=True)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
