"""Perturbation scenarios S1-S4 (paper Table 2).

S2's noise is added to the *sensed* GRF only (what the feedback sees), never to the
physics. Its standard deviation is a fraction of the largest GRF one leg carries in a
trot, taken as half the body weight (two legs in stance carry the robot).
S3 (locked joints) and S4 (payload) act on the physics and live in engines/pybullet.py.
"""

from __future__ import annotations

import numpy as np

from cpgexp.config import ScenarioConfig


class GrfSensor:
    """The GRF the controller sees: the physical force plus the scenario's noise, through the
    controller's first-order low-pass y(n) = w x(n) + (1 - w) y(n-1) (the authors' code uses
    w = 0.6; w = 1 passes the signal through)."""

    def __init__(self, scenario: ScenarioConfig, body_weight_n: float, rng: np.random.Generator,
                 filter_weight: float = 1.0) -> None:
        self.noise_std_n = scenario.grf_noise_frac * body_weight_n / 2.0
        self.rng = rng
        self.filter_weight = filter_weight
        self.filtered: np.ndarray | None = None

    def __call__(self, grf: np.ndarray) -> np.ndarray:
        sensed = grf
        if self.noise_std_n > 0:
            sensed = grf + self.rng.normal(0.0, self.noise_std_n, grf.shape)
        if self.filtered is None:
            self.filtered = sensed
        else:
            self.filtered = self.filter_weight * sensed + (1 - self.filter_weight) * self.filtered
        return self.filtered
