"""Gymnasium environments over cpgexp's worlds and configs (docs/gymnasium.md).

Importing this package registers four ids; each takes any Hydra override of the CLI, composed
the same way (`gymnasium.make("cpgexp/QuadrupedCPG-v0", overrides=["feedback=pr"])`):

| id | action | observation |
|---|---|---|
| cpgexp/QuadrupedCPG-v0 | (8,) terms added to the CPGs' feedback f(n), rows f1, f2 per leg | CPG outputs, sensed GRF/mg, joint angles and rates, body roll/pitch/yaw (39,) |
| cpgexp/QuadrupedJoints-v0 | (8,) hip2 and knee position targets, rad | sensed GRF/mg, joint angles and rates, body rpy (31,) |
| cpgexp/Looper-v0 | (3,) inputs u to the three two-neuron oscillators (paper eq. 1) | oscillator states, body stretch and its rate, centre velocity (9,) |
| cpgexp/Biped3-v0 | (2,) torques (u1, u2), N·m (paper eq. 1) | (θ1, θ2, θ3, θ̇1, θ̇2, θ̇3) (6,) |
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from cpgexp.config import ExperimentConfig, compose

ENVS = {
    "cpgexp/QuadrupedCPG-v0": "cpgexp.envs.quadruped:QuadrupedCPGEnv",
    "cpgexp/QuadrupedJoints-v0": "cpgexp.envs.quadruped:QuadrupedJointsEnv",
    "cpgexp/Looper-v0": "cpgexp.envs.looper:LooperEnv",
    "cpgexp/Biped3-v0": "cpgexp.envs.biped3:Biped3Env",
}


def box(low: Any, high: Any) -> gym.spaces.Box:
    """A float32 Box with these (broadcast) bounds."""
    low, high = np.broadcast_arrays(np.asarray(low, dtype=np.float32),
                                    np.asarray(high, dtype=np.float32))
    return gym.spaces.Box(low.copy(), high.copy(), dtype=np.float32)


class CpgexpEnv(gym.Env):
    """What every cpgexp environment shares: the config from the CLI's composition with the
    env's robot put first, the render mode, and the episode seed.

    reset(seed=s) runs the episode the CLI runs with `seed=s`; reset() without a seed draws
    the next episode seed from the generator the last seed set."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}
    robot = ""

    def __init__(self, overrides: list[str] | tuple[str, ...] = (),
                 render_mode: str | None = None, width: int = 640, height: int = 480) -> None:
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode={render_mode!r}; valid: None, "
                             f"{', '.join(self.metadata['render_modes'])}")
        self.cfg: ExperimentConfig = compose([f"robot={self.robot}", *overrides])
        self.render_mode = render_mode
        self.width, self.height = width, height

    def _episode_seed(self, seed: int | None) -> int:
        super().reset(seed=seed)
        return int(seed) if seed is not None else int(self.np_random.integers(2**31 - 1))

    def _observe_clipped(self, values: np.ndarray) -> np.ndarray:
        """The observation as float32, clipped into its documented bounds."""
        space = self.observation_space
        return np.clip(np.asarray(values, dtype=np.float32), space.low, space.high)


def register_envs() -> None:
    """Register every id (idempotent: importing twice does not re-register)."""
    for env_id, entry_point in ENVS.items():
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point=entry_point)


register_envs()
