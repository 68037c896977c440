"""The motor map θ = α o + β (eq. 3) and the designed map that places stance in the cycle."""

import numpy as np
import pytest

from cpgexp.config import compose
from cpgexp.quadruped.gait_design import CPG_AMPLITUDE, design_map, foot_path, leg_lengths
from cpgexp.quadruped.motor_map import MotorMap
from cpgexp.resources import resolve_path

LENGTHS = leg_lengths(resolve_path("urdf/quadruped.urdf"))


def test_leg_lengths_are_read_from_the_urdf():
    assert LENGTHS == pytest.approx((0.07002, 0.08636))


@pytest.mark.parametrize("stance_deg", [-135.0, 45.0, 170.0])
def test_designed_map_puts_stance_where_asked(stance_deg):
    """Two joints driven by sin and cos of one phase cannot trace any ellipse: the least-squares
    map keeps the stride and depth, the stance centre low and moving backward, and trades lift
    (about 0.017 m of the 0.02 asked at -135°) and the exact deepest phase for them."""
    stride, lift, depth = 0.047, 0.02, 0.134
    params = design_map(stance_deg, stride, lift, depth, *LENGTHS)
    psi = np.radians(np.arange(-180.0, 180.0, 1.0))
    x, foot_depth = foot_path(np.array(params), psi, *LENGTHS, CPG_AMPLITUDE)
    centre = int(np.argmin(np.abs(np.angle(np.exp(1j * (psi - np.radians(stance_deg)))))))
    after, before = (centre + 10) % len(psi), centre - 10
    assert x[after] < x[centre] < x[before]  # the foot moves backward through stance
    assert foot_depth[centre] > foot_depth.mean() + 0.25 * np.ptp(foot_depth)  # and is low
    assert np.ptp(x) == pytest.approx(stride, rel=0.05)
    assert foot_depth.mean() == pytest.approx(depth, abs=0.001)
    assert 0 < np.ptp(foot_depth) <= lift


def test_designed_map_is_shared_by_all_legs():
    robot = compose().robot
    motor_map = MotorMap(robot)
    gains = design_map(robot.stance_phase_deg, robot.stride_m, robot.lift_m,
                       robot.stance_depth_m, *LENGTHS)
    assert motor_map.gain[0] == pytest.approx([gains[0]] * 4)
    assert motor_map.offset[0] == pytest.approx([gains[1]] * 4)
    assert motor_map.gain[1] == pytest.approx([gains[2]] * 4)
    assert motor_map.offset[1] == pytest.approx([gains[3]] * 4)


def test_explicit_map_has_front_and_hind_values():
    robot = compose(["robot.stance_phase_deg=null", "robot.front_hip2_gain=0.1",
                     "robot.front_hip2_offset=0.2", "robot.front_knee_gain=-0.3",
                     "robot.front_knee_offset=-0.4", "robot.hind_hip2_gain=0.5",
                     "robot.hind_hip2_offset=0.6", "robot.hind_knee_gain=-0.7",
                     "robot.hind_knee_offset=-0.8"]).robot
    outputs = np.array([[1.0, 2.0, 3.0, 4.0], [-1.0, -2.0, -3.0, -4.0]])  # legs RF, RH, LF, LH
    targets = MotorMap(robot)(outputs)
    assert targets[0] == pytest.approx([0.1 + 0.2, 0.5 * 2 + 0.6, 0.1 * 3 + 0.2, 0.5 * 4 + 0.6])
    assert targets[1] == pytest.approx([0.3 - 0.4, 0.7 * 2 - 0.8, 0.3 * 3 - 0.4, 0.7 * 4 - 0.8])


def test_hind_values_follow_the_front_ones_unless_overridden():
    robot = compose(["robot.front_knee_gain=0.3"]).robot
    assert robot.hind_knee_gain == 0.3
    assert compose(["robot.front_knee_gain=0.3", "robot.hind_knee_gain=0.2"]).robot.hind_knee_gain == 0.2
