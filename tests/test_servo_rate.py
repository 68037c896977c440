"""The PyBullet servo's speed loop runs at sim.servo_speed_rate_per_s, not at the physics rate.

A joint of the held robot is kicked to 2 rad/s with its target unchanged; how far it moves in
one control update is the speed loop's response. PyBullet's bare motor removes any speed
error within one physics step, whatever the step; with a speed loop of a fixed rate the
response converges, as the physics rate rises, to that of the continuous loop.
"""

import numpy as np
import pytest

from cpgexp.config import compose
from cpgexp.quadruped.engines.pybullet import QuadrupedWorld

KICK_RAD_S = 2.0


def _kicked_displacement(substeps: int) -> float:
    cfg = compose([f"sim.physics_substeps={substeps}"])
    world = QuadrupedWorld(cfg.robot, cfg.scenario, cfg.sim)
    try:
        world.hold_in_air(1.0)
        zero = np.zeros((2, 4))
        world.set_joint_positions(zero)
        knee = world.joint_list[2]  # RF knee
        start = world.client.getJointState(world.body, knee)[0]
        world.client.resetJointState(world.body, knee, start, KICK_RAD_S)
        world.step(zero)
        return world.client.getJointState(world.body, knee)[0] - start
    finally:
        world.close()


def test_speed_loop_converges_with_the_physics_rate():
    at_480, at_960, at_1920 = (_kicked_displacement(n) for n in (8, 16, 32))
    assert 0 < at_480 < at_960 < at_1920 < KICK_RAD_S / 240  # at most the continuous loop's
    assert at_1920 - at_960 < at_960 - at_480  # the steps shrink: it converges


def test_speed_loop_is_the_bare_motor_at_240_hz():
    """At 240 Hz the rate is one step: the rows of earlier studies stay bit-identical."""
    assert _kicked_displacement(4) == pytest.approx(0.0, abs=1e-4)
