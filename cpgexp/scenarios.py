"""Perturbation scenarios S1-S4 (paper Table 2).

S2's noise is added to the *sensed* GRF only (what the feedback sees), never to the
physics. Its standard deviation is a fraction of the largest GRF one leg carries in a
trot, taken as half the body weight (two legs in stance carry the robot).
S3 (locked joints) and S4 (payload) act on the physics and live in robots/quadruped.py.
"""

from __future__ import annotations

import numpy as np

from cpgexp.config import ScenarioConfig


class GrfSensor:
    def __init__(self, scenario: ScenarioConfig, body_weight_n: float,
                 rng: np.random.Generator) -> None:
        self.noise_std_n = scenario.grf_noise_frac * body_weight_n / 2.0
        self.rng = rng

    def __call__(self, grf: np.ndarray) -> np.ndarray:
        if self.noise_std_n <= 0:
            return grf
        return grf + self.rng.normal(0.0, self.noise_std_n, grf.shape)
