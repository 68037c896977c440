import numpy as np
import pytest

from cpgexp.config import compose
from cpgexp.quadruped.engines.pybullet import QuadrupedWorld
from cpgexp.quadruped.model import JOINTS_PER_LEG, joint_limits
from cpgexp.resources import resolve_path
from cpgexp.quadruped.trial import simulate


def test_urdf_mass_and_servo_limits():
    cfg = compose()
    world = QuadrupedWorld(cfg.robot, cfg.scenario, cfg.sim)
    try:
        assert world.robot_mass == pytest.approx(2.5, abs=0.05)
        info = world.client.getJointInfo(world.body, int(world.joints[0, 1]))
        assert info[10] == pytest.approx(4.1) and info[11] == pytest.approx(4.8)
        limits = joint_limits(resolve_path(cfg.robot.urdf))  # read from the file, as PyBullet reads it
        for i in range(len(JOINTS_PER_LEG)):
            for k in range(world.joints.shape[0]):
                low, high = world.client.getJointInfo(world.body, int(world.joints[k, i]))[8:10]
                assert (low, high) == pytest.approx((-limits[i, k], limits[i, k]))
    finally:
        world.close()


def test_payload_adds_mass():
    cfg = compose(["scenario=load"])
    world = QuadrupedWorld(cfg.robot, cfg.scenario, cfg.sim)
    try:
        assert world.total_mass == pytest.approx(world.robot_mass + 0.6)
    finally:
        world.close()


def test_standing_robot_carries_its_weight_on_its_feet():
    cfg = compose(["feedback=none", "sim.duration_s=3", "sim.hold_updates=30"])
    trace, facts = simulate(cfg)
    settled = trace.grf[-30:].sum(axis=1).mean()
    assert settled == pytest.approx(facts["total_mass"] * 9.81, rel=0.15)
    assert np.all(np.isfinite(trace.joint_torque))
    assert np.all(trace.grf[: trace.release] == 0)  # held in the air: no ground contact
