"""The default CPG keeps PM at the paper's γ off its standing stall, in every situation.

Pure numpy: the composed default config against the steady-load analysis of
cpgexp.feedback.phase_modulation. A robot standing on four feet loads each with about m g / 4
(L = 0.25), and the S4 payload raises that by payload / robot mass.
"""

import pytest

from cpgexp.config import compose
from cpgexp.cpg.so2 import so2_weights
from cpgexp.feedback.phase_modulation import loaded_orbit_offset, stall_load
from cpgexp.quadruped.metrics import GUARD_OFFSET

ROBOT_MASS_KG = 2.5  # urdf/quadruped.urdf (tests/test_mujoco.py checks the URDF's masses)


def _default_pm():
    cfg = compose()
    return so2_weights(cfg.cpg.mi, cfg.cpg.diagonal, cfg.cpg.base), cfg.cpg.bias, cfg.feedback.gain


def test_default_pm_does_not_stall_standing_with_the_payload():
    weights, bias, gain = _default_pm()
    payload = compose(["scenario=load"]).scenario.payload_kg
    standing_s4 = 0.25 * (ROBOT_MASS_KG + payload) / ROBOT_MASS_KG
    assert stall_load(weights, bias, gain) > standing_s4 * 1.2


def test_default_pm_standing_orbit_inside_the_guard_with_margin():
    weights, bias, gain = _default_pm()
    assert loaded_orbit_offset(weights, bias, gain, 0.25) <= 0.9 * GUARD_OFFSET


def test_the_authors_mi_stalls_at_the_standing_load():
    """Why the default differs from the authors' 0.08: there 0.36 · m g / 4 is at the stall."""
    cfg = compose(["cpg.mi=0.08"])
    weights = so2_weights(cfg.cpg.mi, cfg.cpg.diagonal, cfg.cpg.base)
    assert stall_load(weights, cfg.cpg.bias, cfg.feedback.gain) == pytest.approx(0.256, abs=0.01)
