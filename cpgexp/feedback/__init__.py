"""GRF feedback to the CPGs: phase modulation (eq. 6), phase resetting (eq. 7-8), none.

Every mechanism maps the sensed ground reaction forces F (shape (K,), newtons) and the
oscillators' state to the additive term f(n) of eq. 1 (shape (2, K)).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from cpgexp.cpg.so2 import SO2Oscillators


class Feedback(Protocol):
    def __call__(self, grf: np.ndarray, oscillators: SO2Oscillators) -> np.ndarray: ...


class NoFeedback:
    """f = 0: the open-loop baseline; the CPGs stay as they started."""

    def __call__(self, grf: np.ndarray, oscillators: SO2Oscillators) -> np.ndarray:
        return np.zeros_like(oscillators.outputs)
