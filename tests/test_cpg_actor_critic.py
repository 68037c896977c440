"""Known answers for the CPG-actor-critic learner, and one quick training run end to end."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from cpgexp.learning import CsvLog
from cpgexp.looper.cpg_actor_critic import (
    actor_features,
    basis_functions,
    centred_moving_average,
    compatible_features,
    curve_rises,
    episode_reaching_fraction_of_plateau,
    log_policy,
    lstd_natural_gradient,
    policy_mean,
    oscillator_period_s,
    train,
    trailing_mean,
)
from cpgexp.schema import CpgActorCriticConfig
from cpgexp.studies.train import training_config


def test_policy_mean_is_eq_5() -> None:
    theta = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    features = actor_features(np.array([0.1, -0.2]), np.array([0.3, 0.4]))
    np.testing.assert_allclose(policy_mean(theta, features), [0.1 - 0.4, 0.9 + 1.6, 1.5 + 2.4])


def test_psi_equals_finite_differences_of_log_pi() -> None:
    rng = np.random.default_rng(0)
    sigma = 0.1
    for _ in range(5):
        theta = rng.normal(0.0, 0.5, 6)
        features = actor_features(rng.normal(0, 0.05, 2), rng.normal(0, 0.5, 2))
        u = policy_mean(theta, features) + rng.normal(0.0, sigma, 3)
        h = 1e-6
        numeric = np.array([
            (log_policy(u, theta + h * e, features, sigma) - log_policy(u, theta - h * e, features, sigma)) / (2 * h)
            for e in np.eye(6)
        ])
        np.testing.assert_allclose(compatible_features(u, theta, features, sigma), numeric, rtol=1e-5, atol=1e-6)


def test_natural_gradient_points_at_the_optimum_of_a_linear_gaussian_problem() -> None:
    """One-step problem: features f ~ N(0, I), reward −|u − μ_θ*(f)|².

    J(θ) = −|θ − θ*|² − 3σ², Fisher F = I/σ², so the natural gradient is exactly
    F⁻¹∇J = −2σ²(θ − θ*). With γ = 0 LSTD is least squares of r on [ψ, φ(s)]; the baseline
    features (1, f_k²) soak up the parts of r that do not depend on the action.
    """
    rng = np.random.default_rng(3)
    sigma, samples = 0.2, 20_000
    theta, optimum = rng.normal(0, 1, 6), rng.normal(0, 1, 6)
    features = rng.normal(0, 1, (samples, 6))
    u = np.array([policy_mean(theta, f) for f in features]) + rng.normal(0, sigma, (samples, 3))
    rewards = -np.sum((u - np.array([policy_mean(optimum, f) for f in features])) ** 2, axis=1)
    psi = np.array([compatible_features(u[t], theta, features[t], sigma) for t in range(samples)])
    phi = np.hstack([np.ones((samples, 1)), features**2])
    w, _ = lstd_natural_gradient(psi, phi, np.zeros_like(phi), rewards, 0.0, 0.0, 0.0)
    expected = -2 * sigma**2 * (theta - optimum)
    cosine = w @ expected / (np.linalg.norm(w) * np.linalg.norm(expected))
    assert cosine > 0.99
    assert np.linalg.norm(w) == pytest.approx(np.linalg.norm(expected), rel=0.05)


def test_lstd_recovers_the_discounted_value_of_a_deterministic_cycle() -> None:
    """States 0 -> 1 -> 2 -> 0 with rewards (1, 0, 0): V = (1, γ², γ) / (1 − γ³)."""
    gamma, laps = 0.9, 50
    states = np.tile([0, 1, 2], laps)
    phi = np.eye(3)[states]
    phi_next = np.eye(3)[np.roll(states, -1)]
    rewards = (states == 0).astype(float)
    no_actions = np.zeros((states.size, 1))
    for trace_decay in (0.0, 0.7):
        _, v = lstd_natural_gradient(no_actions, phi, phi_next, rewards, gamma, trace_decay, 1e-9)
        np.testing.assert_allclose(v, np.array([1.0, gamma**2, gamma]) / (1 - gamma**3), rtol=1e-4)


def test_basis_functions_are_bumps_on_the_phase_differences() -> None:
    omega = np.array([0.3, 0.3 + 2 * math.pi * 5 / 16, 0.3 + math.pi, 0.3 - 0.1])
    phi = basis_functions(omega, 49, 3.0)
    assert phi.shape == (49,)
    assert phi[48] == 1.0
    assert phi[0 * 16 + 4] == pytest.approx(1.0)  # i = 2, j = 5: centred on 2π·5/16
    assert phi[1 * 16 + 7] == pytest.approx(1.0)  # i = 3, j = 8: centred on π
    assert phi[1 * 16 + 15] == pytest.approx(math.exp(-6.0))  # opposite side of the circle
    assert np.argmax(phi[32:48]) == 15  # i = 4: −0.1 is nearest the centre 2π (j = 16)


def test_moving_averages_and_plateau_episode_from_the_raw_curve() -> None:
    np.testing.assert_allclose(centred_moving_average(np.array([0, 0, 3, 0, 0.0]), 3), [0, 1, 1, 1, 0])
    np.testing.assert_allclose(trailing_mean(np.array([5, 0, 0, 0, 0, 0, 10.0])), [5, 2.5, 5 / 3, 1.25, 1, 0, 2])
    ramp = np.concatenate([np.arange(11) / 10, np.ones(40)])
    # trailing 5-mean: index 11 (0.7 .. 1) gives 0.88, index 12 (0.8, 0.9, 1, 1, 1) 0.94
    noisy = 0.01 * np.random.default_rng(0).standard_normal(51)
    assert episode_reaching_fraction_of_plateau(ramp + noisy) == 13
    assert np.isnan(episode_reaching_fraction_of_plateau(-ramp))
    step = np.concatenate([np.zeros(6), np.ones(40)]) + noisy[:46]  # a jump at episode 7
    assert episode_reaching_fraction_of_plateau(step) == 11  # 5 of 5 needed for >= 0.9


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_no_plateau_is_read_from_a_flat_curve(seed) -> None:
    """Flat noise around a positive level: the old read-off said episode 1 (90 % of its own
    level at once); a curve that does not rise gives NaN."""
    flat = 0.03 + 0.005 * np.random.default_rng(seed).standard_normal(100)
    assert not curve_rises(flat)
    assert np.isnan(episode_reaching_fraction_of_plateau(flat))
    assert curve_rises(flat + np.linspace(0.0, 0.02, 100))


def test_period_follows_the_configured_oscillator_constants() -> None:
    assert oscillator_period_s(CpgActorCriticConfig(), 0.05) == pytest.approx(2.475, abs=1e-3)
    slower = oscillator_period_s(CpgActorCriticConfig(time_constant_per_s=2.0), 0.05)
    assert slower == pytest.approx(2 * 2.475, rel=1e-2)


def test_config_rejects_out_of_range_values() -> None:
    with pytest.raises(ValueError, match=r"CpgActorCriticConfig\.noise_std.*valid"):
        CpgActorCriticConfig(noise_std=0.0)
    with pytest.raises(ValueError, match=r"learner\.basis_functions.*3k \+ 1"):
        CpgActorCriticConfig(basis_functions=50)
    with pytest.raises(ValueError, match=r"learner\.initial_theta"):
        CpgActorCriticConfig(initial_theta=(0.0, 1.0))


def _quick(out: Path, *overrides: str) -> dict:
    cfg = training_config(["robot=looper", "learner=cpg_actor_critic", *overrides], quick=True)
    with CsvLog(out) as log:
        return train(cfg, out, log)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_quick_training_moves_the_robot_further(tmp_path, seed) -> None:
    """`cpgexp train --quick robot=looper learner=cpg_actor_critic seed=N`: the mean
    evaluation distance after learning exceeds the one before by at least 0.1 m (before:
    about 0.48 m; measured after: 0.62-0.66 m). Checked by hand: with the θ update a no-op,
    or a random direction of the same size, this fails for each of the three seeds."""
    summary = _quick(tmp_path / "a", f"seed={seed}")
    out = tmp_path / "a"
    evaluation = pd.read_csv(out / "evaluation.csv")
    distance = evaluation.groupby("phase")["distance_m"].mean()
    assert distance["after"] > distance["before"] + 0.1, distance
    assert summary["evaluation_distance_after_m"] == pytest.approx(distance["after"])
    curve = pd.read_csv(out / "learning_curve.csv")
    assert list(curve.columns) == ["episode", "mean_reward", "distance_m"] + \
        [f"theta_{i}" for i in range(1, 7)] + ["theta_dw"]
    np.testing.assert_allclose(curve.iloc[0, 3:9], CpgActorCriticConfig().initial_theta)
    params = json.loads((out / "params.json").read_text())
    assert "theta_paper_learned" not in params
    assert params["paper_reference_not_measured"]["theta_after_100_episodes"][1] == -0.0064


def test_video_shows_the_final_evaluation_episode(tmp_path) -> None:
    """`train --video`: one camera frame per 20 Hz control period of the last evaluation
    episode (1 s here: 20 frames)."""
    imageio = pytest.importorskip("imageio.v3")
    cfg = training_config(["robot=looper", "learner=cpg_actor_critic", "learner.episodes=1",
                           "learner.episode_s=1", "learner.evaluation_seeds=1"], quick=True)
    with CsvLog(tmp_path) as log:
        train(cfg, tmp_path, log, video=tmp_path / "final.gif")
    frames = imageio.imread(tmp_path / "final.gif")
    assert len(frames) == 20 and frames.shape[1:3] == (480, 640)


def test_training_repeats_exactly_and_depends_on_the_seed(tmp_path) -> None:
    overrides = ("learner.episodes=2", "learner.episode_s=5", "learner.evaluation_seeds=1")
    _quick(tmp_path / "b", *overrides)
    _quick(tmp_path / "c", *overrides)
    for name in ("learning_curve.csv", "evaluation.csv"):
        assert (tmp_path / "b" / name).read_text() == (tmp_path / "c" / name).read_text()
    _quick(tmp_path / "d", *overrides, "seed=8")
    assert (tmp_path / "b" / "learning_curve.csv").read_text() != \
        (tmp_path / "d" / "learning_curve.csv").read_text()


def test_learner_episode_may_not_exceed_the_world_time_limit(tmp_path) -> None:
    overrides = ["robot=looper", "learner=cpg_actor_critic", "robot.episode_s=10"]
    with pytest.raises(ValueError, match=r"learner.episode_s=20.0 exceeds robot.episode_s"):
        training_config(overrides + ["learner.episode_s=20"])
    cfg = training_config(overrides + ["learner.episode_s=10"])
    cfg.learner.episode_s = 20.0  # a caller of train() that skipped training_config
    with pytest.raises(ValueError, match="robot.episode_s"), CsvLog(tmp_path) as log:
        train(cfg, tmp_path, log)
