"""Every world meets one contract: reset(seed) -> obs, step(action) -> obs, close(); the same
seed and actions give the same observations, another seed another start."""

import numpy as np
import pytest

from cpgexp.biped3.world import make_biped3
from cpgexp.config import compose
from cpgexp.looper.world import LooperWorld
from cpgexp.quadruped.world import Quadruped
from cpgexp.schema import Biped3Config, LooperConfig


def quadruped():
    cfg = compose(["sim.hold_updates=5", "sim.release_jitter_m=0.01", "scenario=load"])
    world = Quadruped.from_config(cfg)
    return world, lambda k: world.locked_pose + 0.2 * np.sin(0.3 * k)


def looper():
    return LooperWorld(LooperConfig()), lambda k: np.array([k % 6 < 3, k % 4 < 2, k % 4 >= 2], float)


def biped(model):
    def make():
        return make_biped3(Biped3Config(model=model)), lambda k: np.array([5.0, -5.0]) * np.cos(k)
    return make


def flat(obs) -> np.ndarray:
    """Any world's observation as one vector of numbers."""
    if isinstance(obs, dict):
        return np.concatenate([np.ravel(obs[k]).astype(float) for k in sorted(obs)])
    if isinstance(obs, tuple):
        return np.concatenate([np.ravel(v).astype(float) for v in obs])
    return np.concatenate([np.ravel(v).astype(float) for v in vars(obs).values()])


def episode(make, seed: int, steps: int = 30) -> np.ndarray:
    world, action = make()
    try:
        trace = [flat(world.reset(seed))]
        trace += [flat(world.step(action(k))) for k in range(steps)]
    finally:
        world.close()
        world.close()  # closing twice is allowed
    return np.array(trace)


WORLDS = {"quadruped": quadruped, "looper": looper, "biped3-analytic": biped("analytic"),
          "biped3-pybullet": biped("pybullet")}


@pytest.mark.parametrize("name", WORLDS)
def test_world_is_a_function_of_seed_and_actions(name):
    make = WORLDS[name]
    first, again, other = episode(make, 3), episode(make, 3), episode(make, 4)
    assert np.all(np.isfinite(first))
    assert np.array_equal(first, again)
    assert not np.array_equal(first[0], other[0])  # the seed selects the start
    assert not np.array_equal(first[0], first[-1])  # the actions move the world
