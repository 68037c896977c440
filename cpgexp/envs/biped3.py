"""The planar 3-link biped (Ghanbari et al.) as a Gymnasium environment.

Action (2,) in [-1, 1]: the paper's input u = (u1, u2) of eq. 1, torso on stance leg and
torso on swing leg, as fractions of `robot.torque_limit_nm`, held for one control period
(1/`robot.control_hz`) or until heel strike.
Observation (6,): the paper's state (θ1, θ2, θ3, θ̇1, θ̇2, θ̇3), stance leg, swing leg,
torso; absolute angles to the vertical (rad, clockwise positive) and their rates (rad/s).
Reward per period: 1 − (θ3 / robot.fall_torso_rad)², or −1 at a fall: the paper rewards the torso's
closeness to the vertical, and the 1 makes staying up worth it.
Terminated: a fall (robot.fall_torso_rad, robot.fall_leg_rad, a stalled step, divergence).
Truncated: `robot.max_steps` walking steps. Images come from PyBullet: the analytic model's
state is posed on a PyBullet twin to draw it.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from cpgexp.biped3.world import PyBulletBiped3, make_biped3
from cpgexp.envs import CpgexpEnv, biped_step_bound, box

RATE_BOUND_RAD_S = 30.0


class Biped3Env(CpgexpEnv):
    env_id = "cpgexp/Biped3-v0"
    robot = "biped3"

    def __init__(self, overrides: list[str] | tuple[str, ...] = (),
                 render_mode: str | None = None, width: int = 640, height: int = 480) -> None:
        super().__init__(overrides, render_mode, width, height)
        self._set_rate(1.0 / self.cfg.robot.control_hz, biped_step_bound(self.cfg.robot))
        self.action_space = box(np.full(2, -1.0), np.full(2, 1.0))
        high = [math.pi] * 3 + [RATE_BOUND_RAD_S] * 3
        self.observation_space = box([-h for h in high], high)
        self._robot = make_biped3(self.cfg.robot)
        self._viewer: PyBulletBiped3 | None = None
        if render_mode is not None:
            self._viewer = self._robot if isinstance(self._robot, PyBulletBiped3) else \
                PyBulletBiped3(dataclasses.replace(self.cfg.robot, model="pybullet"), render=True)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        episode_seed = self._episode_seed(seed)
        obs = self._robot.reset(episode_seed)
        return self._observe_clipped(obs.state), {"seed": episode_seed}

    def step(self, action: np.ndarray):
        robot, cfg = self._robot, self.cfg.robot
        obs = robot.step(cfg.torque_limit_nm * self._action(action))
        fell = robot.fallen
        terms = {"reward_upright": 0.0 if fell else 1.0 - (obs.state[2] / cfg.fall_torso_rad) ** 2,
                 "reward_fall": -1.0 if fell else 0.0}
        truncated = robot.steps >= cfg.max_steps and not fell
        info = {**terms, "impact": obs.impact, "steps": robot.steps,
                "stance_foot_x_m": robot.stance_foot_x}
        return self._observe_clipped(obs.state), float(sum(terms.values())), fell, truncated, info

    def _frame(self) -> np.ndarray:
        if self._viewer is not self._robot:  # the analytic state, posed on the twin
            self._viewer.reset(state=self._robot.state)
        return self._viewer.render(self.width, self.height)

    def close(self) -> None:
        self._robot.close()
        if self._viewer is not None:
            self._viewer.close()
        super().close()
