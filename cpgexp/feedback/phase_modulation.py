"""Continuous phase modulation (PM), paper eq. 6.

f1k = -γ F_k/(mg) cos(o1k),  f2k = -γ F_k/(mg) sin(o2k)

Why it can coordinate legs: on the SO(2) limit cycle o1 rises while o2 > 0 and o2 falls
while o1 > 0. f1 = -γF/mg cos(o1) is always negative (|o1| < 1), so it delays the phase
while o2 > 0 and advances it while o2 < 0. f2 = -γF/mg sin(o2) pulls o2 towards zero,
advancing where o1 and o2 share a sign and delaying where they differ. A loaded leg
therefore lingers in some parts of the cycle and hurries through others; which part is
stance is set by the motor mapping (docs/gait-emergence.md measures the response curve).
"""

from __future__ import annotations

import numpy as np

from cpgexp.cpg.so2 import SO2Oscillators


class PhaseModulation:
    def __init__(self, gain: float, body_weight_n: float) -> None:
        self.gain = float(gain)
        self.body_weight_n = float(body_weight_n)

    def __call__(self, grf: np.ndarray, oscillators: SO2Oscillators) -> np.ndarray:
        load = self.gain * np.asarray(grf, dtype=float) / self.body_weight_n
        o = oscillators.outputs
        return np.vstack((-load * np.cos(o[0]), -load * np.sin(o[1])))
