"""The contract every world meets, whatever robot or engine is behind it.

In the spirit of Gymnasium's Env, without its reward and flags: a world turns an action into
an observation, and what ends an episode (a fall, a time limit, a heel strike) is read from the
observation by the system that runs it. A new seed is a new episode; the same seed and the
same actions give the same observations (tests/test_worlds.py).
"""

from __future__ import annotations

from typing import Any, Protocol, TypeVar

GRAVITY = 9.81  # m/s², the gravity every world simulates

ObsT = TypeVar("ObsT", covariant=True)


class World(Protocol[ObsT]):
    def reset(self, seed: int) -> ObsT:
        """Start an episode from the state `seed` selects; its first observation."""

    def step(self, action: Any) -> ObsT:
        """Apply `action` for one control period; the observation at its end."""

    def close(self) -> None:
        """Release the engine (safe to call twice)."""
