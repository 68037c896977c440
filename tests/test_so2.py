import numpy as np
import pytest

from cpgexp.cpg.so2 import SO2Oscillators, limit_cycle_state, measure_period, so2_weights


def test_default_weights_follow_authors_code():
    np.testing.assert_allclose(so2_weights(0.08), [[1.4, 0.26], [-0.26, 1.4]])


def test_period_and_amplitude_with_mi_008():
    period, amplitude = measure_period(so2_weights(0.08), 0.01)
    assert period == pytest.approx(51.3, abs=0.2)
    assert amplitude == pytest.approx(0.88, abs=0.01)


def test_printed_weight_gives_a_five_update_period():
    period, _ = measure_period(so2_weights(2.6 - 0.18), 0.01)
    assert period == pytest.approx(5.1, abs=0.2)


def test_oscillators_are_independent_columns():
    w = so2_weights(0.08)
    start = np.array([[0.1, 0.5], [0.3, -0.2]])
    together = SO2Oscillators(w, 0.01, start)
    alone = SO2Oscillators(w, 0.01, start[:, 1:])
    for _ in range(30):
        together.step()
        alone.step()
    np.testing.assert_allclose(together.outputs[:, 1:], alone.outputs)


def test_limit_cycle_state_is_on_the_cycle():
    state = limit_cycle_state(so2_weights(0.08), 0.01)
    assert 0.8 < np.linalg.norm(state) < 0.95
    assert state[1] > 0 and abs(state[0]) < 0.15
