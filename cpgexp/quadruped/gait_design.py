"""Design an eq.-3 motor map from the foot path it should produce.

Under PM, what decides which gait emerges is where in the CPG cycle a leg is loaded: the
phase-response curve of the PM term (docs/gait-emergence.md) delays some phases and
advances others. With θ_hip2 = a_h o1 + b_h and θ_knee = a_k o2 + b_k, the stance phase is
only implicit in four numbers. This module inverts that: given the stance centre ψ_s
(ψ = atan2(o1, o2)), stride, lift and standing depth, it finds the map whose planar foot
path (thigh L1, shank L2) is closest to the ellipse

    x(ψ) = -S sin(ψ - ψ_s)            (the foot moves backward through stance)
    depth(ψ) = D + H cos(ψ - ψ_s)      (deepest at the stance centre)

by least squares, from a few starting points. Pure numpy/scipy; deterministic.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from functools import lru_cache
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

CPG_AMPLITUDE = 0.88  # |o| on the SO(2) limit cycle with the default weights


def leg_lengths(urdf: Path) -> tuple[float, float]:
    """(thigh, shank) lengths: the knee joint's offset and the foot sphere's offset."""
    root = ET.parse(urdf).getroot()
    knee = next(j for j in root.iter("joint") if j.get("name", "").endswith("_knee"))
    thigh = abs(float(knee.find("origin").get("xyz").split()[2]))
    shank_link = knee.find("child").get("link")
    link = next(l for l in root.iter("link") if l.get("name") == shank_link)
    foot = next(c for c in link.iter("collision") if c.find("geometry/sphere") is not None)
    shank = abs(float(foot.find("origin").get("xyz").split()[2]))
    return thigh, shank


def foot_path(params: np.ndarray, psi: np.ndarray, thigh: float, shank: float,
              amplitude: float = CPG_AMPLITUDE) -> tuple[np.ndarray, np.ndarray]:
    """Foot (x forward, depth below the hip) for map (a_h, b_h, a_k, b_k) along phases ψ."""
    a_h, b_h, a_k, b_k = params
    hip = b_h + a_h * amplitude * np.sin(psi)
    knee = b_k + a_k * amplitude * np.cos(psi)
    x = -thigh * np.sin(hip) - shank * np.sin(hip + knee)
    depth = thigh * np.cos(hip) + shank * np.cos(hip + knee)
    return x, depth


@lru_cache(maxsize=256)
def design_map(stance_phase_deg: float, stride_m: float, lift_m: float, depth_m: float,
               thigh: float, shank: float) -> tuple[float, float, float, float]:
    """(hip2 gain, hip2 offset, knee gain, knee offset) for the requested foot ellipse."""
    psi = np.linspace(-np.pi, np.pi, 36, endpoint=False)
    centre = np.radians(stance_phase_deg)
    target_x = -stride_m / 2 * np.sin(psi - centre)
    target_depth = depth_m + lift_m / 2 * np.cos(psi - centre)

    def residual(p: np.ndarray) -> np.ndarray:
        x, depth = foot_path(p, psi, thigh, shank)
        return np.concatenate((x - target_x, depth - target_depth))

    best = None
    for b_h in (-0.6, -0.2, 0.2, 0.6):
        for a_h in (-0.3, 0.3):
            for a_k in (-0.3, 0.3):
                for b_k in (-1.0, 1.0):
                    fit = least_squares(residual, [a_h, b_h, a_k, b_k],
                                        bounds=([-1.5, -1.5, -1.5, -2.3], [1.5, 1.5, 1.5, 2.3]))
                    if best is None or fit.cost < best.cost:
                        best = fit
    return tuple(float(v) for v in best.x)
