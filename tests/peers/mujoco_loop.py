"""MuJoCo's own loops on babble's myoArm, for benches/mujoco_steps.rs.

    python tests/peers/mujoco_loop.py MODEL.xml TRAJECTORY.json

TRAJECTORY.json holds the state babble's plant started from (mj_getState with
mjSTATE_INTEGRATION), its commands and each command's hold in physics steps. The model
is stepped through them (10 ms, implicitfast, as pipelines/myoarm.toml) twice: by a
Python `mj_step` loop and by `mujoco.rollout` (MuJoCo's C++ loop, no Python between
steps). Prints one JSON line: steps per second of each, and where each left the hand
(site S_grasp_r in body torso's frame), to compare with babble's last observation.
"""

import json
import sys
import time

import mujoco
import numpy as np
from mujoco import rollout


def hand(model, data):
    mujoco.mj_kinematics(model, data)
    site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "S_grasp_r")
    torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")
    r = data.xmat[torso].reshape(3, 3)
    return (r.T @ (data.site_xpos[site] - data.xpos[torso])).tolist()


def main(model_path, trajectory_path):
    t = json.load(open(trajectory_path))
    commands, holds = np.array(t["commands"]), [int(h) for h in t["holds"]]
    model = mujoco.MjModel.from_xml_path(model_path)
    model.opt.timestep = 0.01
    model.opt.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec = mujoco.mjtState.mjSTATE_INTEGRATION

    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, np.array(t["state"]), spec)
    start = time.perf_counter()
    for command, steps in zip(commands, holds):
        data.ctrl[:] = command
        for _ in range(steps):
            mujoco.mj_step(model, data)
    loop_s = time.perf_counter() - start
    loop_hand = hand(model, data)

    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, np.array(t["state"]), spec)
    full = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state0 = np.zeros(mujoco.mj_stateSize(model, full))
    mujoco.mj_getState(model, data, state0, full)
    warm = data.qacc_warmstart.copy()
    control = np.repeat(commands, holds, axis=0)[None, :, :]
    rollout.rollout(model, data, state0, control[:, :10], initial_warmstart=warm)  # thread pool start-up, untimed
    start = time.perf_counter()
    states, _ = rollout.rollout(model, data, state0, control, initial_warmstart=warm)
    rollout_s = time.perf_counter() - start
    mujoco.mj_setState(model, data, states[0, -1], full)
    rollout_hand = hand(model, data)

    steps = int(sum(holds))
    print(json.dumps({
        "steps": steps,
        "mj_step_loop_steps_per_s": steps / loop_s,
        "rollout_steps_per_s": steps / rollout_s,
        "loop_hand": loop_hand,
        "rollout_hand": rollout_hand,
    }))


if __name__ == "__main__":
    main(*sys.argv[1:3])
