"""Cross-engine checks: the same URDF's mass properties and the same servo's step response,
read from a PyBullet and a MuJoCo quadruped world (tests and docs/engines.md use these).

`python -m cpgexp.engines.crosscheck FIGURE.png` draws the step-response figure.
"""

from __future__ import annotations

import sys

import numpy as np

from cpgexp.config import LEGS, compose
from cpgexp.robots.quadruped import JOINTS_PER_LEG


def _worlds(overrides: list[str] = ()) -> tuple:
    from cpgexp.engines.mujoco import MujocoQuadrupedWorld
    from cpgexp.robots.quadruped import QuadrupedWorld

    pb, mj = compose(["sim=pybullet", *overrides]), compose(["sim=mujoco", *overrides])
    return (QuadrupedWorld(pb.robot, pb.scenario, pb.sim),
            MujocoQuadrupedWorld(mj.robot, mj.scenario, mj.sim))


def pybullet_properties(world) -> dict[str, dict]:
    """Per link at the zero pose, base at the origin: mass, world COM, world inertia about the
    COM, joint anchor and limits."""
    c, body = world.client, world.body
    c.resetBasePositionAndOrientation(body, [0, 0, 0], [0, 0, 0, 1])
    for j in range(c.getNumJoints(body)):
        c.resetJointState(body, j, 0.0, 0.0)
    out = {}
    for link in [-1] + list(range(c.getNumJoints(body))):
        mass, _, local_inertia, inertial_pos, inertial_orn = c.getDynamicsInfo(body, link)[:5]
        if link == -1:
            name, com, orn = "base", np.array(c.getBasePositionAndOrientation(body)[0]), [0, 0, 0, 1]
            anchor, limits = None, None
        else:
            info, state = c.getJointInfo(body, link), c.getLinkState(body, link)
            name, com, orn = info[12].decode(), np.array(state[0]), state[1]
            anchor, limits = np.array(state[4]), (info[8], info[9])
        rot = np.array(c.getMatrixFromQuaternion(orn)).reshape(3, 3)
        out[name] = {"mass": mass, "com": com, "inertia": rot @ np.diag(local_inertia) @ rot.T,
                     "anchor": anchor, "limits": limits}
    return out


def mujoco_properties(world) -> dict[str, dict]:
    """The same as pybullet_properties, from the compiled MuJoCo model."""
    import mujoco

    m, d = world.model, world.data
    d.qpos[:] = 0.0
    d.qpos[3] = 1.0
    mujoco.mj_kinematics(m, d)
    out = {}
    for b in range(1, m.nbody):
        name = m.body(b).name
        if name in ("holder", "payload"):
            continue
        rot = d.ximat[b].reshape(3, 3)
        joint = m.body_jntadr[b] if m.body_jntnum[b] else -1
        hinge = joint >= 0 and m.jnt_type[joint] == mujoco.mjtJoint.mjJNT_HINGE
        out[name] = {"mass": float(m.body_mass[b]), "com": d.xipos[b].copy(),
                     "inertia": rot @ np.diag(m.body_inertia[b]) @ rot.T,
                     "anchor": d.xanchor[joint].copy() if hinge else None,
                     "limits": tuple(m.jnt_range[joint]) if hinge else None}
    return out


def joint_angle(world, index: int) -> float:
    """Angle of joint `index` (leg-major, hip1/hip2/knee) in either engine's world."""
    if hasattr(world, "client"):
        return world.client.getJointState(world.body, world.joint_list[index])[0]
    return float(world.data.qpos[world._qpos][index])


def step_response(world, step_rad: float, updates: int = 30, leg: str = "RF",
                  joint: str = "knee") -> np.ndarray:
    """One joint's angle after each control update when its target jumps from 0 to `step_rad`
    at t = 0, body held high in the air, every other joint held at 0."""
    index = LEGS.index(leg) * 3 + JOINTS_PER_LEG.index(joint)
    if joint == "hip1":
        raise ValueError("hip1 is held at robot.hip1_rad; step hip2 or knee")
    world.hold_in_air(1.0)
    zero = np.zeros((2, len(LEGS)))
    world.set_joint_positions(zero)
    target = zero.copy()
    target[JOINTS_PER_LEG.index(joint) - 1, LEGS.index(leg)] = step_rad
    angles = np.empty(updates)
    for n in range(updates):
        world.step(target)
        angles[n] = joint_angle(world, index)
    return angles


def draw_step_responses(path: str, steps: tuple[float, ...] = (0.1, 1.0), updates: int = 30) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    pybullet_world, mujoco_world = _worlds()
    try:
        fig, axes = plt.subplots(1, len(steps), figsize=(4.2 * len(steps), 3.2))
        for ax, step in zip(np.atleast_1d(axes), steps):
            t = np.arange(1, updates + 1) / pybullet_world.sim.control_hz
            for world, label, style in ((pybullet_world, "PyBullet", "o-"), (mujoco_world, "MuJoCo", "s--")):
                ax.plot(t * 1000, step_response(world, step, updates), style, ms=3, label=label)
            ax.axhline(step, color="grey", lw=0.5)
            ax.set(title=f"RF knee, target step {step:g} rad", xlabel="t (ms)", ylabel="angle (rad)")
            ax.legend()
        fig.tight_layout()
        fig.savefig(path, dpi=120)
    finally:
        pybullet_world.close()
        mujoco_world.close()


if __name__ == "__main__":
    draw_step_responses(sys.argv[1] if len(sys.argv) > 1 else "docs/figures/servo_step_response.png")
