"""The ground (terrain= group) as engine-independent numbers: a gravity vector and a seeded
heightfield, which each engine turns into its own floor.

A slope is a tilt of gravity, not of the floor: walking forward (+x) on the level plane
under g = 9.81·(−sin θ, 0, −cos θ) is walking uphill at θ, with the same fall and distance
measures as on flat ground. Rough ground and steps are heightfields on a regular grid.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cpgexp.schema import TerrainConfig
from cpgexp.world import GRAVITY

EXTENT_X_M = (-1.0, 7.0)  # the heightfield's span: the start ± its drift over a trial
EXTENT_Y_M = (-2.0, 2.0)
SPACING_M = 0.02
WAVES = 8  # cosines summed for rough ground
FIRST_STEP_X_M = 0.2  # steps start this far ahead of the start


def gravity(terrain: TerrainConfig) -> np.ndarray:
    theta = np.radians(terrain.slope_deg)
    return GRAVITY * np.array([-np.sin(theta), 0.0, -np.cos(theta)])


@dataclass(frozen=True)
class Heightfield:
    """heights[iy, ix] at x = x0 + ix·spacing, y = y0 + iy·spacing (x varies fastest when
    raveled, as both engines read it)."""

    heights: np.ndarray
    spacing: float
    x0: float
    y0: float

    @property
    def centre(self) -> tuple[float, float]:
        ny, nx = self.heights.shape
        return (self.x0 + (nx - 1) * self.spacing / 2, self.y0 + (ny - 1) * self.spacing / 2)

    def height_at(self, x: float, y: float) -> float:
        """Bilinear height at (x, y), m."""
        fx, fy = (x - self.x0) / self.spacing, (y - self.y0) / self.spacing
        ix, iy = int(np.floor(fx)), int(np.floor(fy))
        tx, ty = fx - ix, fy - iy
        h = self.heights
        return float((1 - ty) * ((1 - tx) * h[iy, ix] + tx * h[iy, ix + 1])
                     + ty * ((1 - tx) * h[iy + 1, ix] + tx * h[iy + 1, ix + 1]))


def heightfield(terrain: TerrainConfig, seed: int) -> Heightfield | None:
    """The seeded heightfield of rough ground or steps; None for a plane."""
    x = np.arange(EXTENT_X_M[0], EXTENT_X_M[1] + SPACING_M / 2, SPACING_M)
    y = np.arange(EXTENT_Y_M[0], EXTENT_Y_M[1] + SPACING_M / 2, SPACING_M)
    gx, gy = np.meshgrid(x, y)
    if terrain.name == "rough" and terrain.amplitude_m > 0:
        rng = np.random.default_rng([seed + terrain.seed_offset, 16])
        k = 2 * np.pi / terrain.wavelength_m
        angles, phases = rng.uniform(0, 2 * np.pi, WAVES), rng.uniform(0, 2 * np.pi, WAVES)
        h = sum(np.cos(k * (np.cos(a) * gx + np.sin(a) * gy) + p) for a, p in zip(angles, phases))
        h = terrain.amplitude_m * h / np.max(np.abs(h))  # peak |height| = amplitude
    elif terrain.name == "steps" and terrain.step_height_m > 0:
        count = np.floor((gx - FIRST_STEP_X_M) / terrain.step_length_m) + 1
        h = terrain.step_height_m * np.maximum(count, 0.0)
    else:
        return None
    return Heightfield(h, SPACING_M, float(x[0]), float(y[0]))


def start_clearance(terrain: TerrainConfig) -> float:
    """Extra drop height so no foot starts inside rough ground."""
    return terrain.amplitude_m if terrain.name == "rough" else 0.0
