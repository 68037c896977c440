import numpy as np
import pytest

from cpgexp.cpg.so2 import SO2Oscillators, so2_weights
from cpgexp.feedback import NoFeedback
from cpgexp.feedback.phase_modulation import PhaseModulation
from cpgexp.feedback.phase_reset import PhaseReset

MG = 2.5 * 9.81


def oscillators(outputs):
    return SO2Oscillators(so2_weights(0.08), 0.01, np.array(outputs, dtype=float))


def test_pr_rising_edge_resets_to_tanh1_tanh0():
    osc = oscillators([[0.3, -0.5], [0.8, 0.6]])
    reset = PhaseReset(0.64, MG, legs=2)
    threshold = 0.64 * MG / 4
    osc.step(reset(np.array([0.0, 0.0]), osc))
    out = osc.step(reset(np.array([threshold + 1.0, 0.0]), osc))
    assert out[:, 0] == pytest.approx([0.7616, 0.0], abs=1e-3)
    free = oscillators([[0.3, -0.5], [0.8, 0.6]])
    free.step()
    assert out[:, 1] == pytest.approx(free.step()[:, 1])  # leg 2 never loaded: untouched


def test_pr_fires_once_per_touchdown():
    osc = oscillators([[0.3], [0.8]])
    reset = PhaseReset(0.64, MG, legs=1)
    high = np.array([MG])
    assert np.any(reset(high, osc) != 0)
    assert np.all(reset(high, osc) == 0)  # still loaded: no second reset


def test_pm_term_sign_and_size():
    osc = oscillators([[0.5], [-0.4]])
    term = PhaseModulation(0.36, MG)(np.array([MG / 2]), osc)
    load = 0.36 * 0.5
    assert term[0, 0] == pytest.approx(-load * np.cos(0.5))
    assert term[1, 0] == pytest.approx(-load * np.sin(-0.4))
    assert term[0, 0] < 0 < term[1, 0]


def test_pm_is_zero_without_load_and_none_is_zero():
    osc = oscillators([[0.5, 0.1], [-0.4, 0.7]])
    assert np.all(PhaseModulation(0.36, MG)(np.zeros(2), osc) == 0)
    assert np.all(NoFeedback()(np.array([5.0, 9.0]), osc) == 0)


def test_pm_phase_response_delays_near_o2_max_and_advances_near_o2_min():
    from cpgexp.feedback.phase_modulation import phase_response

    psi, shift = phase_response(so2_weights(0.08), 0.01, gain=0.36, load=0.5)
    near = lambda angle: shift[np.argmin(np.abs(np.angle(np.exp(1j * (psi - angle)))))]
    assert near(np.radians(-20)) < -0.1  # lingers just before o1 crosses zero upward
    assert near(np.radians(170)) > 0.1  # hurries while o2 is at its minimum
    assert np.all(np.abs(phase_response(so2_weights(0.08), 0.01, gain=0.0, load=0.5)[1]) < 1e-12)


def test_pm_stall_load_falls_as_one_over_gain():
    """The standing stall: a constant load above L_c freezes the CPG; γ·L_c is constant."""
    from cpgexp.feedback.phase_modulation import stall_load

    weights = so2_weights(0.08)
    low_gain, paper_gain = stall_load(weights, 0.01, 0.2), stall_load(weights, 0.01, 0.36)
    assert 0.25 < paper_gain < 0.27  # just above a standing leg's m g / 4
    assert low_gain * 0.2 == pytest.approx(paper_gain * 0.36, rel=0.03)
    assert stall_load(weights, 0.01, 0.0) == float("inf")
    osc = oscillators([[0.01], [0.01]])  # below L_c the oscillator keeps turning
    pm = PhaseModulation(0.36, 1.0)
    trace = [osc.step(pm(np.array([0.9 * paper_gain]), osc))[0, 0] for _ in range(3000)]
    assert np.ptp(trace[1500:]) > 0.5


def test_a_steady_load_shifts_the_pm_orbit_off_centre():
    from cpgexp.feedback.phase_modulation import loaded_orbit_offset

    weights = so2_weights(0.08)
    assert loaded_orbit_offset(weights, 0.0, 0.0, 0.25) < 0.02  # no bias, no feedback: centred
    offsets = [loaded_orbit_offset(weights, 0.01, gain, 0.25) for gain in (0.0, 0.12, 0.2, 0.28, 0.36)]
    assert all(a < b for a, b in zip(offsets, offsets[1:]))  # grows with γ·L
    assert offsets[2] < 0.327 < offsets[4]  # the authors' guard: γ = 0.2 passes, 0.36 does not
