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


def test_windowed_std_is_the_population_std_of_the_trailing_51_samples():
    x = np.random.default_rng(0).normal(size=(300, 2))
    got = metrics.windowed_std(x, 51)
    assert got[120, 0] == pytest.approx(np.std(x[70:121, 0]))  # idx-50..idx, ddof 0
    assert got[10, 1] == pytest.approx(np.std(x[:11, 1]))
    printed = metrics.windowed_std(x, 51, printed_form=True)
    assert printed[120, 0] == pytest.approx(np.std(x[70:121, 0]) / np.sqrt(51))


def test_smoothing_is_savitzky_golay_91_2_nearest():
    from scipy.signal import savgol_filter

    x = np.random.default_rng(1).normal(size=(400, 3))
    np.testing.assert_allclose(metrics.smooth(x), savgol_filter(x, 91, 2, axis=0, mode="nearest"))
    line = np.linspace(0, 1, 400)[:, None]  # order 2 keeps a straight line (away from the ends)
    np.testing.assert_allclose(metrics.smooth(line)[50:-50], line[50:-50], atol=1e-12)
    short = x[:20]  # shorter than the window: the longest odd window that fits
    np.testing.assert_allclose(metrics.smooth(short), savgol_filter(short, 19, 2, axis=0, mode="nearest"))


def test_smoothing_removes_the_within_cycle_swing_of_phi():
    t = np.arange(1200)
    swing = np.pi - 0.4 * np.abs(np.sin(2 * np.pi * t / 51.0))  # a fold that swings each cycle
    phi = np.stack((swing, swing, 0.4 * np.abs(np.sin(2 * np.pi * t / 51.0))), axis=1)
    assert metrics.phase_std_sum(phi, profile="raw")[600] > 0.3
    assert metrics.phase_std_sum(phi, profile="authors")[600] < 0.05


def test_crossing_rules():
    phi_std = np.concatenate((np.linspace(0, 2, 100), np.linspace(2, 0.1, 50), np.full(100, 0.1)))
    n = metrics.convergence_index(phi_std, 0.7)
    assert phi_std[n - 1] > 0.7 >= phi_std[n]
    assert n == 100 + int(np.ceil((2 - 0.7) / (1.9 / 49)))
    exact = np.array([1.0, 0.7, 0.5])  # authors: > 0.7 then ≤ 0.7; eq. 15 literally: ≥ then <
    assert metrics.convergence_index(exact, 0.7) == 1
    assert metrics.convergence_index(exact, 0.7, strict=False) == 2
    assert metrics.convergence_index(np.full(300, 0.2), 0.7) is None
    assert metrics.convergence_index(np.full(300, 1.5), 0.7) is None


def test_touch_moment_needs_two_legs_above_a_fifth_of_the_weight():
    grf = np.zeros((10, 4))
    grf[3, 0] = 6.0  # one leg only
    grf[5, :2] = 5.1  # two legs, above 25/5 = 5 N
    grf[4, :2] = 5.0  # two legs at exactly a fifth: not above
    assert metrics.touch_index(grf, 25.0) == 5
    assert metrics.touch_index(np.zeros((10, 4)), 25.0) is None


def test_orbit_centre_guard_measures_each_cpg_over_samples_500_to_800():
    t = np.arange(1000)
    out = circle([0, 0, 0, 0], t)
    out[:, 0, 2] += 0.5  # CPG 3's orbit shifted along o1
    out[:500, 1, 1] += 3.0  # CPG 2 off centre only before the window
    offsets = metrics.orbit_offsets(out)
    assert offsets[2] == pytest.approx(0.5, abs=0.01)
    assert offsets[1] < 0.01 and offsets[0] < 0.01
    assert np.isnan(metrics.orbit_offsets(out[:400])).all()


def synthetic_trot(seconds=40, settle_from=300, offset=0.0):
    t = np.arange(seconds * 60)
    phases = np.where(t[:, None] < settle_from, 0.0, [0, np.pi, np.pi, 0]) * np.minimum(1, t[:, None] / 600)
    angle = 2 * np.pi * t[:, None] / 51.0 + phases
    out = np.stack((np.sin(angle), np.cos(angle)), axis=1) * 0.88
    out[:, 0, :] += offset
    grf = np.full((len(t), 4), 8.0)
    grf[:30] = 0.0  # touches down at sample 30
    return out, grf


def test_authors_profile_counts_from_touch_and_converges_on_a_trot():
    out, grf = synthetic_trot()
    good = metrics.gait_metrics(out, grf, 60.0, 25.0)
    assert good.start == 30 and good.why_not == ""
    assert good.converged and good.gait == "trot" and good.target_distance < 0.1
    assert good.phase_deviation > 10
    raw = metrics.gait_metrics(out, grf, 60.0, 25.0, profile="raw")
    assert raw.start == 0 and raw.converged
    by_distance = metrics.gait_metrics(out, grf, 60.0, 25.0, convergence="distance")
    assert by_distance.converged


def test_authors_profile_rejects_off_centre_orbits_stalls_and_no_touch():
    out, grf = synthetic_trot(offset=0.4)
    shifted = metrics.gait_metrics(out, grf, 60.0, 25.0)
    assert not shifted.converged and shifted.why_not == "orbit off centre"
    assert shifted.orbit_offset_max == pytest.approx(0.4, abs=0.02)
    assert metrics.gait_metrics(out, grf, 60.0, 25.0, profile="raw").converged  # no guard there
    t = np.arange(2400)
    still = metrics.gait_metrics(circle([0, 0, 0, 0], t), np.full((2400, 4), 8.0), 60.0, 25.0,
                                 convergence="std")  # the stall guard is method 1's
    assert not still.converged and still.gait == "pronk" and "stall" in still.why_not
    assert np.isnan(still.convergence_time_s) and np.isnan(still.phase_deviation)
    by_distance = metrics.gait_metrics(circle([0, 0, 0, 0], t), np.full((2400, 4), 8.0), 60.0, 25.0)
    assert not by_distance.converged and by_distance.why_not == "no crossing"
    assert np.isnan(by_distance.convergence_time_std_s)
    airborne = metrics.gait_metrics(*synthetic_trot()[:1], np.zeros((2400, 4)), 60.0, 25.0)
    assert airborne.why_not == "no touch" and not airborne.converged


def stepped_trot(step: int, samples: int = 1200) -> np.ndarray:
    """CPG outputs in phase until `step`, an exact trot from then on."""
    t = np.arange(samples)
    phases = np.where(t[:, None] < step, 0.0, [0, np.pi, np.pi, 0])
    angle = 2 * np.pi * t[:, None] / 51.0 + phases
    return np.stack((np.sin(angle), np.cos(angle)), axis=1) * 0.88


def test_both_methods_known_answers_on_a_step_into_trot():
    """Raw profile: the distance to trot drops from 4.44 to 0 at the step; φ^std of a
    two-valued window is 2π·sqrt(p(1-p)), ≥ 0.7 until the whole 51-sample window is new."""
    out = stepped_trot(300)
    grf = np.full((len(out), 4), 8.0)
    m = metrics.gait_metrics(out, grf, 60.0, 25.0, profile="raw")
    assert m.convergence_time_distance_s == 300 / 60.0
    assert m.convergence_time_std_s == 350 / 60.0
    assert m.converged and m.convergence_time_s == 300 / 60.0  # distance is the default
    by_std = metrics.gait_metrics(out, grf, 60.0, 25.0, profile="raw", convergence="std")
    assert by_std.convergence_time_s == 350 / 60.0 and by_std.convergence_index == 350
    assert by_std.convergence_time_distance_s == 300 / 60.0


def test_distance_method_known_answer_on_a_linear_approach():
    """Authors' profile on synthetic_trot: after sample 300 the distance to trot is
    sqrt(2)·π·(1 - t/600), linear, so the smoothing keeps it; it reaches 1.4 rad at
    t = 411, i.e. 381 samples after the touch moment (sample 30)."""
    out, grf = synthetic_trot()
    m = metrics.gait_metrics(out, grf, 60.0, 25.0)
    assert m.convergence_index == 381 and m.convergence_time_distance_s == 381 / 60.0


def load_waves(lags, period=51.0, samples=1200, noise=0.0, seed=0):
    n = np.arange(samples)[:, None]
    wave = 6 + 5 * np.cos(2 * np.pi * (n / period - np.asarray(lags)[None, :]))
    return wave + np.random.default_rng(seed).normal(0, noise, wave.shape)


@pytest.mark.parametrize("gait, lags", [("trot", [0, 0.5, 0.5, 0]), ("pace", [0, 0, 0.5, 0.5]),
                                        ("bound", [0, 0.5, 0, 0.5]), ("pronk", [0, 0, 0, 0])])
def test_load_phases_recover_known_lags(gait, lags):
    got = metrics.load_phases(load_waves([lag + 0.1 for lag in lags]), 51.0)
    assert got.gait == gait
    expected = np.mod(np.asarray(lags[1:]) - lags[0], 1.0)
    d = np.abs(np.mod(np.asarray(got.phases) - expected + 0.5, 1.0) - 0.5)
    assert d.max() < 1e-6
    assert got.coherence == pytest.approx(1.0, abs=1e-6)


def test_load_phases_of_an_uncoordinated_or_flat_load():
    assert metrics.load_phases(load_waves([0, 0.25, 0.5, 0]), 51.0).gait == "none"
    noise = np.random.default_rng(2).normal(6, 2, (1200, 4))
    assert metrics.load_phases(noise, 51.0).coherence < 0.05
    flat = metrics.load_phases(np.full((1200, 4), 6.0), 51.0)
    assert flat.gait == "none" and np.isnan(flat.phases).all()
    assert np.isnan(metrics.load_phases(noise, float("nan")).coherence)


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

