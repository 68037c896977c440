"""The Gymnasium environments: the checker, seeded determinism, the CLI's trial at zero
action, and what ends an episode."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from cpgexp.config import ConfigError, compose
from cpgexp.envs import ENVS
from cpgexp.quadruped.trial import simulate

SHORT = {  # a short hold keeps the quadruped's resets cheap
    "cpgexp/QuadrupedCPG-v0": ["sim.hold_updates=20"],
    "cpgexp/QuadrupedJoints-v0": ["sim.hold_updates=20"],
    "cpgexp/Looper-v0": [],
    "cpgexp/Biped3-v0": [],
}


@pytest.mark.parametrize("env_id", list(ENVS))
def test_check_env(env_id: str) -> None:
    env = gym.make(env_id, overrides=SHORT[env_id])
    try:
        check_env(env.unwrapped, skip_render_check=False)
    finally:
        env.close()


def rollout(env_id: str, seed: int, steps: int = 200) -> np.ndarray:
    """Observations of `steps` random actions from reset(seed), resetting at each end."""
    env = gym.make(env_id, overrides=SHORT[env_id])
    try:
        env.action_space.seed(seed)
        observations = [env.reset(seed=seed)[0]]
        for _ in range(steps):
            obs, _, terminated, truncated, _ = env.step(env.action_space.sample())
            observations.append(obs)
            if terminated or truncated:
                observations.append(env.reset()[0])
        return np.array(observations)
    finally:
        env.close()


@pytest.mark.parametrize("env_id", list(ENVS))
def test_same_seed_same_observations(env_id: str) -> None:
    first = rollout(env_id, seed=3)
    assert first.dtype == np.float32
    np.testing.assert_array_equal(first, rollout(env_id, seed=3))
    assert not np.array_equal(first[:20], rollout(env_id, seed=4, steps=19))


def test_zero_action_is_the_cli_trial() -> None:
    overrides = ["sim.hold_updates=20", "sim.duration_s=1", "seed=5"]
    trace, _ = simulate(compose(overrides))
    env = gym.make("cpgexp/QuadrupedCPG-v0", overrides=overrides)
    try:
        env.reset(seed=5)
        hold = trace.release
        for k in range(40):
            obs, *_ = env.step(np.zeros(8, dtype=np.float32))
            np.testing.assert_allclose(obs[:8], trace.cpg_outputs[hold + k + 1].ravel(), rtol=1e-6)
            np.testing.assert_allclose(obs[24:36], trace.joint_velocity[hold + k], rtol=1e-5,
                                       atol=1e-5)
    finally:
        env.close()


def test_time_limit_truncates() -> None:
    env = gym.make("cpgexp/QuadrupedCPG-v0", overrides=["sim.hold_updates=20", "sim.duration_s=0.5"])
    try:
        env.reset(seed=0)
        ends = [env.step(np.zeros(8, dtype=np.float32))[2:4] for _ in range(30)]
    finally:
        env.close()
    assert ends[-1] == (False, True) and all(e == (False, False) for e in ends[:-1])


def test_fall_terminates() -> None:
    env = gym.make("cpgexp/Biped3-v0")  # no torque: the biped falls within its first step
    try:
        env.reset(seed=0)
        for _ in range(300):
            _, reward, terminated, truncated, _ = env.step(np.zeros(2, dtype=np.float32))
            if terminated or truncated:
                break
    finally:
        env.close()
    assert (terminated, truncated, reward) == (True, False, -1.0)


def test_overrides_are_validated_like_the_cli() -> None:
    with pytest.raises(ConfigError, match="feedback.gain"):
        gym.make("cpgexp/QuadrupedCPG-v0", overrides=["feedback.gain=-1"])
    with pytest.raises(ValueError, match="sim=mujoco has no camera"):
        gym.make("cpgexp/QuadrupedCPG-v0", overrides=["sim=mujoco"], render_mode="rgb_array")
