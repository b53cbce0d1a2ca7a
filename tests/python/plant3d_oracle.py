"""MuJoCo's own stepping of the 3D plant's scene, for fmu-plant/fmu-plant-3d/tests/oracle.rs.

Loads the compiled scene the plant wrote (MJB, so the mjModel is the plant's bit for bit),
puts the robot in the plant's initial state, and for every communication step of a recorded
command sequence closes each motor's PD before every mj_step exactly as the plant's motor
driver does:

    tau = clip(tau_cmd + kp * (q_des - q) + kd * (dq_des - dq), -33.5, 33.5)

(the same operations in the same order, so the same bits), writes it to ctrl and steps.
Prints one JSON object: {"mujoco": version, "qpos": [[...] per step], "qvel": [[...] per step]},
floats written with repr() so the Rust side can compare bits.

Usage: python plant3d_oracle.py SCENE.mjb INPUT.json
INPUT.json: {"qpos0": [...], "substeps": n, "joints": [12 joint names in motor order],
             "commands": [[[tau, q_des, dq_des, kp, kd] x 12] per communication step]}
"""

import json
import sys

import mujoco

LIMIT = 33.5


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    model = mujoco.MjModel.from_binary_path(sys.argv[1])
    with open(sys.argv[2], encoding="utf-8") as f:
        spec = json.load(f)
    data = mujoco.MjData(model)
    data.qpos[:] = spec["qpos0"]
    data.qvel[:] = 0.0
    mujoco.mj_forward(model, data)

    joints = [model.joint(name) for name in spec["joints"]]
    qadr = [int(j.qposadr[0]) for j in joints]
    dadr = [int(j.dofadr[0]) for j in joints]
    act = []
    for j in joints:
        ids = [a for a in range(model.nu) if int(model.actuator_trnid[a][0]) == j.id]
        assert len(ids) == 1, f"joint {j.name} has {len(ids)} actuators"
        act.append(ids[0])

    qpos, qvel = [], []
    for cmd in spec["commands"]:
        for _ in range(spec["substeps"]):
            for m, (tau, q_des, dq_des, kp, kd) in enumerate(cmd):
                q = float(data.qpos[qadr[m]])
                dq = float(data.qvel[dadr[m]])
                u = tau + kp * (q_des - q) + kd * (dq_des - dq)
                data.ctrl[act[m]] = min(max(u, -LIMIT), LIMIT)
            mujoco.mj_step(model, data)
        qpos.append([float(x) for x in data.qpos])
        qvel.append([float(x) for x in data.qvel])
    print(json.dumps({"mujoco": mujoco.__version__, "qpos": qpos, "qvel": qvel}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
