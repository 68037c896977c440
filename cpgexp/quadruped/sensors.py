"""The quadruped's sensors as the controller reads them (S2's noise: quadruped.scenarios)."""

from __future__ import annotations

import numpy as np

from cpgexp.quadruped.scenarios import grf_noise_std_n
from cpgexp.schema import ScenarioConfig


class GrfSensor:
    """The GRF the controller sees: the physical force plus the scenario's noise, through the
    controller's first-order low-pass y(n) = w x(n) + (1 - w) y(n-1) (the authors' code uses
    w = 0.6; w = 1 passes the signal through)."""

    def __init__(self, scenario: ScenarioConfig, body_weight_n: float, rng: np.random.Generator,
                 filter_weight: float = 1.0) -> None:
        self.noise_std_n = grf_noise_std_n(scenario, body_weight_n)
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
