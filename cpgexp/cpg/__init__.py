"""Central pattern generators: pure numpy, vectorised over oscillators."""

from __future__ import annotations

import numpy as np


def period_from_zero_crossings(trace: np.ndarray, settle: float = 0.5) -> tuple[float, float]:
    """(period in samples, amplitude) of an oscillating output after its transient.

    Skips the first `settle` fraction of the trace, then takes the mean spacing of rising zero
    crossings, each located by linear interpolation between samples. NaN period if fewer than
    two crossings.
    """
    tail = np.asarray(trace)[int(len(trace) * settle) :]
    amplitude = float(np.max(np.abs(tail)))
    rising = np.flatnonzero((tail[:-1] < 0.0) & (tail[1:] >= 0.0))
    if rising.size < 2:
        return float("nan"), amplitude
    crossings = rising - tail[rising] / (tail[rising + 1] - tail[rising])
    return float(np.mean(np.diff(crossings))), amplitude
