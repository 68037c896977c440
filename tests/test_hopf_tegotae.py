"""Known answers of the Hopf oscillator and of the Tegotae rule (pure numpy)."""

import numpy as np
import pytest

from cpgexp.cpg import period_from_zero_crossings
from cpgexp.cpg.hopf import HopfOscillators, cycle_start
from cpgexp.cpg.so2 import SO2Oscillators, limit_cycle_state, so2_weights
from cpgexp.feedback.tegotae import Tegotae, rotate

MG = 2.5 * 9.81


@pytest.mark.parametrize("amplitude, period", [(0.88, 51.0), (0.5, 20.0)])
def test_hopf_limit_cycle_has_the_configured_amplitude_and_period(amplitude, period):
    osc = HopfOscillators(amplitude, period, 0.1, np.array([[0.0], [0.05]]))  # from near 0
    o1 = np.array([osc.step()[0, 0] for _ in range(3000)])
    measured_period, measured_amplitude = period_from_zero_crossings(o1)
    assert measured_period == pytest.approx(period, rel=1e-3)
    assert measured_amplitude == pytest.approx(amplitude, rel=1e-3)
    assert np.hypot(*osc.outputs[:, 0]) == pytest.approx(amplitude, rel=1e-6)


def test_hopf_phase_grows_like_the_so2_phase():
    """ψ = atan2(o1, o2) increases on both cycles: the motor map's stance moves the same way."""
    hopf = HopfOscillators(0.88, 51.0, 0.1, cycle_start(0.88)[:, None])
    weights = so2_weights(0.08)
    so2 = SO2Oscillators(weights, 0.01, limit_cycle_state(weights, 0.01)[:, None])
    for osc in (hopf, so2):
        before = np.arctan2(*osc.outputs[:, 0])
        after = np.arctan2(*osc.step()[:, 0])
        assert 0 < np.angle(np.exp(1j * (after - before))) < 0.3


def test_rotate_advances_the_phase_and_keeps_the_radius():
    state = np.array([[0.0], [0.8]])  # ψ = 0
    turned = rotate(state, np.array([0.5]))
    assert np.arctan2(turned[0, 0], turned[1, 0]) == pytest.approx(0.5)
    assert np.hypot(*turned[:, 0]) == pytest.approx(0.8)


def phase_step(osc_factory, tegotae, psi, load):
    """The phase advance of one update at phase ψ with and without the Tegotae term."""
    osc = osc_factory(psi)
    free = osc_factory(psi)
    before = np.arctan2(*osc.outputs[:, 0])
    shifted = osc.step(tegotae(np.array([load]), osc))
    plain = free.step()
    delta = lambda out: np.angle(np.exp(1j * (np.arctan2(out[0, 0], out[1, 0]) - before)))
    return delta(shifted), delta(plain)


def hopf_at(psi):
    return HopfOscillators(0.88, 51.0, 0.1, 0.88 * np.array([[np.sin(psi)], [np.cos(psi)]]))


def so2_at(psi):
    return SO2Oscillators(so2_weights(0.08), 0.01, 0.88 * np.array([[np.sin(psi)], [np.cos(psi)]]))


@pytest.mark.parametrize("factory", [hopf_at, so2_at], ids=["hopf", "so2"])
def test_tegotae_holds_a_loaded_leg_in_late_stance_and_hurries_early_stance(factory):
    stance = np.radians(-150.0)
    rule = Tegotae(20.0, MG, 60.0, stance)
    late, free_late = phase_step(factory, rule, stance + np.pi / 3, MG / 2)
    early, free_early = phase_step(factory, rule, stance - np.pi / 3, MG / 2)
    expected = 20.0 * 0.5 * np.sin(np.pi / 3) / 60.0  # σ (N/mg) |sin(ψ − ψ_s)| Δt
    assert late - free_late == pytest.approx(-expected, rel=0.05)  # delayed
    assert early - free_early == pytest.approx(expected, rel=0.05)  # advanced
    unloaded, free = phase_step(factory, rule, stance + np.pi / 3, 0.0)
    assert unloaded == pytest.approx(free)
    in_swing, free_swing = phase_step(factory, rule, stance + np.pi, MG / 2)
    assert in_swing == pytest.approx(free_swing, abs=1e-9)  # sin(π) = 0: no shift at swing centre


def test_tegotae_fixed_point_under_a_steady_load_lies_in_late_stance():
    """Owaki's rule stops the phase where ω = σ N sin(ψ − ψ_s) (cos φ = ω/σN), with ψ past
    the stance centre: a leg bearing enough load stays in stance until unloaded."""
    stance = 0.3
    osc = hopf_at(0.0)
    rule = Tegotae(40.0, MG, 60.0, stance)
    for _ in range(2000):
        osc.step(rule(np.array([MG]), osc))
    psi = np.arctan2(*osc.outputs[:, 0])
    omega = 2 * np.pi / 51.0 * 60.0
    assert np.sin(psi - stance) == pytest.approx(omega / 40.0, abs=0.02)
    assert np.cos(psi - stance) > 0  # the stable one of the two, in late stance
