"""Metrics of the PM/PR paper (eq. 11-17) as pure functions on arrays.

Conventions: legs are ordered RF, RH, LF, LH; φ_1l is the angle between
leg 1's CPG state and leg l's, in [0, π]; a trot is (φ12, φ13, φ14) = (π, π, 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

GAITS: dict[str, tuple[float, float, float]] = {
    "trot": (np.pi, np.pi, 0.0),
    "pace": (0.0, np.pi, np.pi),
    "bound": (np.pi, 0.0, np.pi),
    "pronk": (0.0, 0.0, 0.0),
}


def phase_differences(outputs: np.ndarray) -> np.ndarray:
    """φ_1l(n) for l = 2..K (eq. 11) from CPG outputs of shape (T, 2, K); returns (T, K-1)."""
    reference = outputs[:, :, :1]
    others = outputs[:, :, 1:]
    dot = np.sum(reference * others, axis=1)
    norms = np.linalg.norm(reference, axis=1) * np.linalg.norm(others, axis=1)
    cosine = np.divide(dot, norms, out=np.ones_like(dot), where=norms > 0)
    return np.arccos(np.clip(cosine, -1.0, 1.0))


def windowed_std(values: np.ndarray, window: int = 50, printed_form: bool = False) -> np.ndarray:
    """Trailing-window standard deviation of each column (eq. 12-13).

    Over the last `window` samples (all samples so far while fewer exist). The paper prints
    (1/N)·sqrt(Σ(x - mean)²), which is the standard deviation divided by sqrt(N) and never
    reaches the 0.7 threshold; the default is the standard deviation sqrt(Σ(x - mean)²/N).
    `printed_form=True` gives the printed expression.
    """
    x = np.asarray(values, dtype=float)
    if x.ndim == 1:
        x = x[:, None]
    zero = np.zeros((1, x.shape[1]))
    s1 = np.concatenate((zero, np.cumsum(x, axis=0)))
    s2 = np.concatenate((zero, np.cumsum(x * x, axis=0)))
    end = np.arange(1, x.shape[0] + 1)
    start = np.maximum(end - window, 0)
    count = (end - start)[:, None].astype(float)
    total = s1[end] - s1[start]
    total_sq = s2[end] - s2[start]
    sum_sq_dev = np.maximum(total_sq - total * total / count, 0.0)
    if printed_form:
        return np.sqrt(sum_sq_dev) / count
    return np.sqrt(sum_sq_dev / count)


def phase_std_sum(phi: np.ndarray, window: int = 50, printed_form: bool = False) -> np.ndarray:
    """φ^std(n) = Σ_l φ_1l^std(n) (eq. 14)."""
    return windowed_std(phi, window, printed_form).sum(axis=1)


def convergence_index(phi_std: np.ndarray, threshold: float = 0.7) -> int | None:
    """First update n with φ^std(n-1) >= threshold > φ^std(n) (eq. 15), or None."""
    crossing = np.flatnonzero((phi_std[:-1] >= threshold) & (phi_std[1:] < threshold))
    return int(crossing[0] + 1) if crossing.size else None


def phase_deviation(phi_std: np.ndarray, start: int | None) -> float:
    """φ^s = 1 / mean(φ^std) after convergence (eq. 16); NaN when never converged."""
    if start is None or start >= len(phi_std):
        return float("nan")
    mean = float(np.mean(phi_std[start:]))
    return 1.0 / mean if mean > 0 else float("inf")


def cost_of_transport(power_w: np.ndarray, dt: float, mass_kg: float, distance_m: float,
                      gravity: float = 9.81) -> float:
    """COT = E / (m g d) with E = Σ P Δt (eq. 17); NaN for no forward travel."""
    energy = float(np.sum(power_w) * dt)
    if distance_m <= 0:
        return float("nan")
    return energy / (mass_kg * gravity * distance_m)


def mechanical_power(torques: np.ndarray, velocities: np.ndarray) -> np.ndarray:
    """Σ_j |τ_j ω_j| per sample: positive and negative work both cost energy (no regeneration)."""
    return np.sum(np.abs(torques * velocities), axis=-1)


def nearest_gait(mean_phi: np.ndarray, tolerance: float = 0.6) -> tuple[str, float]:
    """Name of the closest reference gait and its distance; 'none' beyond the tolerance."""
    distances = {name: float(np.linalg.norm(np.asarray(mean_phi) - np.asarray(ref)))
                 for name, ref in GAITS.items()}
    name = min(distances, key=distances.get)
    return (name if distances[name] <= tolerance else "none"), distances[name]


@dataclass(frozen=True)
class GaitMetrics:
    converged: bool
    convergence_time_s: float
    phase_deviation: float
    phi_mean_last: tuple[float, float, float]
    target_distance: float
    gait: str


def gait_metrics(outputs: np.ndarray, rate_hz: float, target: str = "trot", window: int = 50,
                 threshold: float = 0.7, last_s: float = 5.0, printed_form: bool = False,
                 tolerance: float = 0.6) -> GaitMetrics:
    """All phase metrics of one trial from its post-release CPG outputs (T, 2, K)."""
    phi = phase_differences(outputs)
    phi_std = phase_std_sum(phi, window, printed_form)
    index = convergence_index(phi_std, threshold)
    tail = max(1, int(round(last_s * rate_hz)))
    mean_last = phi[-tail:].mean(axis=0)
    gait, _ = nearest_gait(mean_last, tolerance)
    target_distance = float(np.linalg.norm(mean_last - np.asarray(GAITS[target])))
    return GaitMetrics(
        converged=index is not None,
        convergence_time_s=index / rate_hz if index is not None else float("nan"),
        phase_deviation=phase_deviation(phi_std, index),
        phi_mean_last=tuple(float(v) for v in mean_last),
        target_distance=target_distance,
        gait=gait,
    )
