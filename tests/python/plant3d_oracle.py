"""MuJoCo's own stepping of the 3D plant's scene, for fmu-plant/fmu-plant-3d/tests/oracle.rs.

Loads the compiled scene the plant wrote (MJB, so the mjModel is the plant's bit for bit),
puts the robot in the plant's initial state, and for every communication step of a recorded
command sequence (held over the step, as a co-simulation master holds an FMU's inputs)
closes each motor's PD before every mj_step exactly as the plant's motor driver does:

    tau = clip(tau_cmd + kp * (q_des - q) + kd * (dq_des - dq), -33.5, 33.5)

(the same operations in the same order, so the same bits), writes it to ctrl and steps.
Prints one JSON object: {"mujoco": version, "qpos": [[...] per step], "qvel": [[...] per step]},
floats written with repr() so the Rust side can compare bits.

Usage: python plant3d_oracle.py SCENE.mjb INPUT.json
INPUT.json: {"qpos0": [...], "substeps": n, and either
             "joints": [12 joint names in motor order],
             "commands": [[[tau, q_des, dq_des, kp, kd] x 12] per communication step]
             (per-motor commands), or
             "planar": {"columns": [20 names "{tau,q_des,dq_des,kp,kd}_{pair}"],
                        "abduction_kp": kp, "abduction_kd": kd,
                        "commands": [[20 values in column order] per communication step]}
             (the sagittal pairs' commands, mapped to the motors here: see PAIRS)}
"""

import json
import sys

import mujoco

LIMIT = 33.5

# The planar joint pairs and the Menagerie joints of their right and left motors: a pair's
# command goes unchanged to both (the planar joints use the thigh and calf axes and signs).
# Written out from the joint names here, independently of the Rust mapping under test.
PAIRS = {
    "front_hip": ("FR_thigh_joint", "FL_thigh_joint"),
    "front_knee": ("FR_calf_joint", "FL_calf_joint"),
    "rear_hip": ("RR_thigh_joint", "RL_thigh_joint"),
    "rear_knee": ("RR_calf_joint", "RL_calf_joint"),
}
# The abduction joints, which the planar model lacks: held at 0 by a joint PD.
ABDUCTION = ("FR_hip_joint", "FL_hip_joint", "RR_hip_joint", "RL_hip_joint")
QUANTITIES = ("tau", "q_des", "dq_des", "kp", "kd")


def planar_motors(planar):
    """The joints and, per communication step, their [tau, q_des, dq_des, kp, kd]."""
    index = {name: i for i, name in enumerate(planar["columns"])}
    assert len(index) == 20, f"{len(index)} planar columns"
    joints = [j for pair in PAIRS.values() for j in pair] + list(ABDUCTION)
    hold = [0.0, 0.0, 0.0, planar["abduction_kp"], planar["abduction_kd"]]
    commands = []
    for row in planar["commands"]:
        motors = []
        for pair, both in PAIRS.items():
            cmd = [row[index[f"{q}_{pair}"]] for q in QUANTITIES]
            motors += [cmd] * len(both)
        motors += [hold] * len(ABDUCTION)
        commands.append(motors)
    return joints, commands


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

    if "planar" in spec:
        names, commands = planar_motors(spec["planar"])
    else:
        names, commands = spec["joints"], spec["commands"]
    joints = [model.joint(name) for name in names]
    qadr = [int(j.qposadr[0]) for j in joints]
    dadr = [int(j.dofadr[0]) for j in joints]
    act = []
    for j in joints:
        ids = [a for a in range(model.nu) if int(model.actuator_trnid[a][0]) == j.id]
        assert len(ids) == 1, f"joint {j.name} has {len(ids)} actuators"
        act.append(ids[0])
    assert sorted(act) == list(range(model.nu)), "every actuator driven once"

    qpos, qvel = [], []
    for cmd in commands:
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
