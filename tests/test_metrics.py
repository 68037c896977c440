import numpy as np
import pytest

from cpgexp import metrics


def circle(phases, t):
    """CPG outputs (T, 2, K) on a unit circle with constant phase offsets."""
    angle = 2 * np.pi * t[:, None] / 50.0 + np.asarray(phases)[None, :]
    return np.stack((np.sin(angle), np.cos(angle)), axis=1)


def test_phase_differences_of_a_trot():
    out = circle([0, np.pi, np.pi, 0], np.arange(200))
    np.testing.assert_allclose(metrics.phase_differences(out), np.tile([np.pi, np.pi, 0], (200, 1)),
                               atol=1e-6)


def test_phase_difference_of_quarter_offset():
    out = circle([0, np.pi / 2, -np.pi / 2, 0.3], np.arange(10))
    np.testing.assert_allclose(metrics.phase_differences(out)[0], [np.pi / 2, np.pi / 2, 0.3],
                               atol=1e-9)


def test_windowed_std_matches_numpy():
    x = np.random.default_rng(0).normal(size=(300, 2))
    got = metrics.windowed_std(x, 50)
    assert got[120, 0] == pytest.approx(np.std(x[71:121, 0]))
    assert got[10, 1] == pytest.approx(np.std(x[:11, 1]))
    printed = metrics.windowed_std(x, 50, printed_form=True)
    assert printed[120, 0] == pytest.approx(np.std(x[71:121, 0]) / np.sqrt(50))


def test_convergence_time_on_synthetic_trace():
    phi_std = np.concatenate((np.linspace(0, 2, 100), np.linspace(2, 0.1, 50), np.full(100, 0.1)))
    n = metrics.convergence_index(phi_std, 0.7)
    assert phi_std[n - 1] >= 0.7 > phi_std[n]
    assert n == 100 + int(np.ceil((2 - 0.7) / (1.9 / 49)))


def test_trace_that_never_crosses_has_no_convergence():
    assert metrics.convergence_index(np.full(300, 0.2), 0.7) is None
    assert metrics.convergence_index(np.full(300, 1.5), 0.7) is None


def test_gait_metrics_trot_success_and_failure():
    t = np.arange(40 * 60)
    phases = np.where(t[:, None] < 300, 0.0, [0, np.pi, np.pi, 0]) * np.minimum(1, t[:, None] / 600)
    angle = 2 * np.pi * t[:, None] / 51.0 + phases
    out = np.stack((np.sin(angle), np.cos(angle)), axis=1)
    good = metrics.gait_metrics(out, 60.0)
    assert good.converged and good.gait == "trot" and good.target_distance < 0.1
    assert good.phase_deviation > 10
    still = metrics.gait_metrics(circle([0, 0, 0, 0], t), 60.0)
    assert not still.converged and still.gait == "pronk"
    assert np.isnan(still.convergence_time_s) and np.isnan(still.phase_deviation)


def test_cot_of_constant_power():
    power = np.full(600, 12.0)  # 12 W for 10 s at 60 Hz
    cot = metrics.cost_of_transport(power, 1 / 60, mass_kg=2.5, distance_m=2.0, gravity=9.81)
    assert cot == pytest.approx(120.0 / (2.5 * 9.81 * 2.0))
    assert np.isnan(metrics.cost_of_transport(power, 1 / 60, 2.5, 0.0))


def test_mechanical_power_counts_negative_work():
    tau = np.array([[1.0, -2.0]])
    omega = np.array([[3.0, 1.0]])
    assert metrics.mechanical_power(tau, omega)[0] == pytest.approx(5.0)


def test_nearest_gait():
    assert metrics.nearest_gait(np.array([3.0, 3.1, 0.2]))[0] == "trot"
    assert metrics.nearest_gait(np.array([1.5, 1.5, 1.5]))[0] == "none"

