"""A stopwatch on the physics step of an engine, for `cpgexp bench`'s python_share.

Inside the `with`, every physics step call of worlds in this process is timed: MuJoCo's
mj_step (looked up at each call by the worlds and the batch) and the stepSimulation that a
PyBullet quadruped world binds when it is built. A trial's wall time minus this is the
time spent outside the engine's step: controller, sensing, bookkeeping, world building,
metrics. The wrapper's own cost, two clock reads per call (under a microsecond), counts
partly on either side.
"""

from __future__ import annotations

import time
from contextlib import contextmanager
from typing import Callable, Iterator


class StepClock:
    """Seconds spent in the engine's step calls so far."""

    def __init__(self) -> None:
        self.seconds = 0.0

    def wrap(self, step: Callable) -> Callable:
        clock = time.perf_counter

        def timed(*args, **kwargs):
            began = clock()
            try:
                return step(*args, **kwargs)
            finally:
                self.seconds += clock() - began

        return timed


@contextmanager
def step_clock(engine: str) -> Iterator[StepClock]:
    """Time engine `engine`'s physics steps (sim.name) while inside."""
    watch = StepClock()
    if engine == "mujoco":
        import mujoco

        original = mujoco.mj_step
        mujoco.mj_step = watch.wrap(original)
        try:
            yield watch
        finally:
            mujoco.mj_step = original
        return
    from cpgexp.quadruped.engines.pybullet import QuadrupedWorld

    build = QuadrupedWorld.__init__

    def timed_build(world, *args, **kwargs) -> None:
        build(world, *args, **kwargs)
        world._step_simulation = watch.wrap(world._step_simulation)

    QuadrupedWorld.__init__ = timed_build
    try:
        yield watch
    finally:
        QuadrupedWorld.__init__ = build
