"""How far the myoArm's settled hand moves with the physics step and integrator.

    python docs/mujoco/physics_step.py [N]

For N random commands (seeded), each from the same start (the model's reference pose
with every muscle at 0.5, held 10 s), holds the command 20 s of simulated time with the
model's own step (2 ms, Euler) and with pipelines/myoarm.toml's (10 ms, implicitfast),
and prints the distance between the two settled hands (site S_grasp_r), and the cost.
"""

import sys
import time
from pathlib import Path

import mujoco
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tests" / "peers"))
from results import record  # noqa: E402

XML = "datasets/myoarm/myoarm.xml"


def settle(dt, integrator, commands):
    model = mujoco.MjModel.from_xml_path(XML)
    model.opt.timestep = dt
    model.opt.integrator = integrator
    data = mujoco.MjData(model)
    site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "S_grasp_r")
    data.ctrl[:] = 0.5
    for _ in range(round(10 / dt)):
        mujoco.mj_step(model, data)
    spec = mujoco.mjtState.mjSTATE_INTEGRATION
    start = np.zeros(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, data, start, spec)
    out, began = [], time.perf_counter()
    for q in commands:
        mujoco.mj_setState(model, data, start, spec)
        data.ctrl[:] = q
        for _ in range(round(20 / dt)):
            mujoco.mj_step(model, data)
        mujoco.mj_kinematics(model, data)
        out.append(data.site_xpos[site].copy())
    return np.array(out), time.perf_counter() - began


def main(n):
    commands = np.random.default_rng(2026).random((n, 32))
    own, own_s = settle(0.002, mujoco.mjtIntegrator.mjINT_EULER, commands)
    fast, fast_s = settle(0.01, mujoco.mjtIntegrator.mjINT_IMPLICITFAST, commands)
    gap = np.sort(np.linalg.norm(own - fast, axis=1)) * 1e3
    print(f"{n} commands, 20 s holds from one start: the model's 2 ms Euler vs 10 ms implicitfast")
    print(f"  settled hands apart: median {np.median(gap):.2f} mm, 90 % {gap[int(0.9 * (n - 1))]:.2f} mm, "
          f"max {gap[-1]:.2f} mm; {int((gap > 10).sum())} of {n} over 1 cm")
    print(f"  wall time: {own_s:.1f} s vs {fast_s:.1f} s ({own_s / fast_s:.1f}x)")
    record("physics_step", commands=n, median_mm=float(np.median(gap)), p90_mm=float(gap[int(0.9 * (n - 1))]),
           max_mm=float(gap[-1]), over_1cm=int((gap > 10).sum()), own_s=own_s, fast_s=fast_s)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 50)
