"""Known answers for the two-neuron oscillator of the looper paper (eq. 1) and its τ map."""

from __future__ import annotations

import numpy as np
import pytest

from cpgexp.cpg.two_neuron import (
    TwoNeuronOscillators,
    actuator_commands,
    derivative,
    measure_period,
    phases,
)

# Derived: linearised at the origin, eigenvalues c((W^S-1) ± i W^I) = 0.4 ± 2.8i, so the origin
# is an unstable focus turning at 2.8 rad/s (2.24 s); saturation lengthens the limit cycle to
# the measured 2.475 s (RK4 at 1 ms and at 50 ms agree to 1e-4 s), amplitude of y_1 0.486.
LIMIT_CYCLE_PERIOD_S = 2.475
LIMIT_CYCLE_AMPLITUDE = 0.486


def test_origin_is_an_unstable_focus_with_the_derived_eigenvalues() -> None:
    eps = 1e-6
    jacobian = np.empty((2, 2))
    for k in range(2):
        step = np.zeros((2, 1))
        step[k, 0] = eps
        jacobian[:, k] = (derivative(step, np.zeros(1)) - derivative(-step, np.zeros(1)))[:, 0] / (2 * eps)
    eigenvalues = np.sort_complex(np.linalg.eigvals(jacobian))
    np.testing.assert_allclose(eigenvalues, [0.4 - 2.8j, 0.4 + 2.8j], atol=1e-6)


@pytest.mark.parametrize("angle", [0.0, 1.0, 2.5, 4.0, 5.5])
def test_small_initial_states_reach_the_same_limit_cycle(angle: float) -> None:
    start = 1e-3 * np.array([[np.cos(angle)], [np.sin(angle)]])
    osc = TwoNeuronOscillators(start, dt=0.05)
    radii = []
    for n in range(1600):  # 80 s
        states = osc.step()
        if n >= 1200:
            radii.append(np.hypot(*states[:, 0]))
    # grown by a factor of ~500 and settled on one closed curve: the radius of (y1, y2) stays
    # between 0.486 and 0.500 (the cycle is slightly squarish), whatever the start
    assert min(radii) == pytest.approx(0.4863, abs=0.002)
    assert max(radii) == pytest.approx(0.5005, abs=0.002)


def test_a_state_outside_the_cycle_returns_to_it() -> None:
    osc = TwoNeuronOscillators(np.array([[0.95], [0.0]]), dt=0.05)
    trace = np.array([osc.step()[0, 0] for _ in range(1600)])
    assert np.max(np.abs(trace[-400:])) == pytest.approx(LIMIT_CYCLE_AMPLITUDE, abs=0.005)


def test_period_and_amplitude_match_the_derived_values_at_the_control_rate() -> None:
    period, amplitude = measure_period(dt=0.05)
    assert period == pytest.approx(LIMIT_CYCLE_PERIOD_S, abs=0.002)
    assert amplitude == pytest.approx(LIMIT_CYCLE_AMPLITUDE, abs=0.002)
    # the linear estimate 2π/2.8 is clearly shorter: saturation matters
    assert period > 2 * np.pi / 2.8 + 0.2


def test_vectorised_step_equals_oscillators_stepped_one_by_one() -> None:
    rng = np.random.default_rng(1)
    states = rng.normal(0.0, 0.3, size=(2, 3))
    inputs = np.array([0.2, -0.1, 0.05])
    together = TwoNeuronOscillators(states, dt=0.05)
    alone = [TwoNeuronOscillators(states[:, [k]], dt=0.05) for k in range(3)]
    for _ in range(50):
        together.step(inputs)
        for k, osc in enumerate(alone):
            osc.step(inputs[k])
    np.testing.assert_allclose(together.states, np.hstack([o.states for o in alone]), atol=1e-12)


def test_input_shifts_the_first_neuron_only() -> None:
    states = np.zeros((2, 1))
    d = derivative(states, np.array([0.5]))
    assert d[0, 0] == pytest.approx(4.0 * np.tanh(0.5))
    assert d[1, 0] == 0.0


def test_binary_actuator_mapping() -> None:
    states = np.array([[0.3, -0.2, 0.0, 1e-9], [-0.9, 0.9, 0.5, 0.0]])
    np.testing.assert_array_equal(actuator_commands(states), [1.0, 0.0, 0.0, 1.0])


def test_phases_cover_the_whole_circle_and_decrease_with_time() -> None:
    np.testing.assert_allclose(phases(np.array([[1.0, -1.0], [0.0, -1e-12]])), [0.0, -np.pi])
    osc = TwoNeuronOscillators(np.array([[0.4], [0.0]]), dt=0.05)
    before = phases(osc.states)[0]
    after = phases(osc.step())[0]
    assert -0.3 < after - before < 0.0


def test_rejects_bad_shapes_and_time_steps() -> None:
    with pytest.raises(ValueError, match="shape"):
        TwoNeuronOscillators(np.zeros(3), dt=0.05)
    with pytest.raises(ValueError, match="dt"):
        TwoNeuronOscillators(np.zeros((2, 1)), dt=0.0)
