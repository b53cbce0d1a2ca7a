"""FMPy runs the packaged A1Plant3D: `fmpy validate`, then `simulate_fmu` for 1 s with the
planar inputs holding the standing pose (start values: q_des, kp, kd of the four pairs), as
any FMI 2.0 master would run it. Prints one JSON object:

    {"problems": [...], "time": [...], "final": {"name": value, ...}}

Usage: python plant3d_fmpy.py A1Plant3D.fmu
"""

import json
import sys

from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

OUTPUTS = [
    "base_x", "base_y", "base_z", "base_pitch", "base_roll", "fallen", "collision",
    "contact_front", "contact_rear", "contact_FR", "contact_FL", "contact_RR", "contact_RL",
    "force_front_z", "force_rear_z", "q_front_hip", "q_FR_abduction", "imu_acc_z",
]


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    filename = sys.argv[1]
    problems = [str(p) for p in validate_fmu(filename)]
    result = {"problems": problems}
    if not problems:
        start = {"init_foot_clearance": 0.01}
        for pair, q in [("front_hip", 0.9), ("front_knee", -1.8), ("rear_hip", 0.9), ("rear_knee", -1.8)]:
            start[f"q_des_{pair}"] = q
            start[f"kp_{pair}"] = 60.0
            start[f"kd_{pair}"] = 2.0
        res = simulate_fmu(
            filename,
            fmi_type="CoSimulation",
            start_time=0.0,
            stop_time=1.0,
            step_size=1e-3,
            output_interval=1e-3,
            start_values=start,
            output=OUTPUTS,
            validate=True,
        )
        result["time"] = [float(t) for t in res["time"]]
        result["final"] = {name: float(res[name][-1]) for name in OUTPUTS}
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
