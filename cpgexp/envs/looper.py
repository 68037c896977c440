"""The looper (Makino et al.) as a Gymnasium environment: the paper's CPG-coupled system.

The agent drives the three two-neuron oscillators (body, front legs, hind legs) through
their inputs u (eq. 1), and the oscillators' first neurons switch the actuators
(cpgexp.cpg.two_neuron.actuator_commands), exactly as the CPG-actor-critic's policy does.
Its state is the paper's s = (x, y): the oscillator states y and the robot's body stretch.

Action (3,) in [-1, 1]: u of the body, front-leg and hind-leg oscillators.
Observation (9,): oscillator states (2, 3) row-major (y1, y3, y5, then y2, y4, y6); the
stretch x2 − x3 − l (m, l the head-to-tail distance at half stroke) and its rate (m/s);
the centre link's velocity ẋ1 (m/s).
Reward: ẋ1, the centre's displacement per control period over the period (the paper's).
The looper cannot fall: episodes end only by truncation at `robot.episode_s`.
"""

from __future__ import annotations

import numpy as np

from cpgexp.cpg.two_neuron import TwoNeuronOscillators, actuator_commands
from cpgexp.envs import CpgexpEnv, box
from cpgexp.looper.world import LooperWorld

INITIAL_STATE_STD = 0.1  # oscillators start at N(0, std²), seeded, as the learner's do
STRETCH_BOUND_M, RATE_BOUND_MPS = 0.2, 2.0


class LooperEnv(CpgexpEnv):
    env_id = "cpgexp/Looper-v0"
    robot = "looper"

    def __init__(self, overrides: list[str] | tuple[str, ...] = (),
                 render_mode: str | None = None, width: int = 640, height: int = 480) -> None:
        super().__init__(overrides, render_mode, width, height)
        robot = self.cfg.robot
        self._set_rate(robot.control_dt, round(robot.episode_s * robot.control_hz))
        self.action_space = box(np.full(3, -1.0), np.full(3, 1.0))
        self.observation_space = box([-1.0] * 6 + [-STRETCH_BOUND_M] + [-RATE_BOUND_MPS] * 2,
                                     [1.0] * 6 + [STRETCH_BOUND_M] + [RATE_BOUND_MPS] * 2)
        self._world = LooperWorld(self.cfg.robot)
        self._length = self._world.mean_head_tail_length_m
        self._oscillators: TwoNeuronOscillators | None = None

    def _observation(self, world_obs: dict) -> np.ndarray:
        x, v = world_obs.xyz[:, 0], world_obs.velocity[:, 0]
        stretch = [x[1] - x[2] - self._length, v[1] - v[2]]
        return self._observe_clipped(np.concatenate([self._oscillators.states.ravel(), stretch,
                                                     [v[0]]]))

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        episode_seed = self._episode_seed(seed)
        world_seed, cpg_seed = np.random.SeedSequence(episode_seed).spawn(2)
        world_obs = self._world.reset(int(world_seed.generate_state(1)[0]))
        states = np.random.default_rng(cpg_seed).normal(0.0, INITIAL_STATE_STD, (2, 3))
        self._oscillators = TwoNeuronOscillators(states, self.cfg.robot.control_dt)
        self._x = float(world_obs.xyz[0, 0])
        return self._observation(world_obs), {"seed": episode_seed}

    def step(self, action: np.ndarray):
        states = self._oscillators.step(self._action(action))
        world_obs = self._world.step(actuator_commands(states))
        x = float(world_obs.xyz[0, 0])
        reward = (x - self._x) / self.cfg.robot.control_dt
        self._x = x
        info = {"reward_forward": reward, "x1_m": x, "time_s": world_obs.time_s}
        return self._observation(world_obs), reward, False, bool(world_obs.truncated), info

    def _frame(self) -> np.ndarray:
        return self._world.render(self.width, self.height)

    def close(self) -> None:
        self._world.close()
        super().close()
