"""Batched MuJoCo trials give the rows of the trials run alone, whatever the batch."""

import math

import pytest

from cpgexp.config import compose
from cpgexp.quadruped.batch import batch_groups, run_batch
from cpgexp.quadruped.trial import run_trial

SHORT = ["sim=mujoco", "sim.duration_s=3", "sim.hold_updates=30"]  # variation on (defaults)


def _configs(overrides: list[str], seeds) -> list:
    return [compose(SHORT + overrides + [f"seed={s}"]) for s in seeds]


def _metrics(row: dict) -> dict:
    """Every column but the wall time, NaN made comparable."""
    return {k: ("nan" if isinstance(v, float) and math.isnan(v) else v)
            for k, v in row.items() if k != "wall_s"}


@pytest.mark.parametrize("overrides", [
    ["feedback=pm"],
    ["feedback=pr", "scenario=noise"],
    ["feedback=pr", "scenario=damage"],
    ["feedback=pm", "scenario=load"],
    ["feedback=tegotae", "cpg=hopf"],
    ["perturbation=push", "perturbation.t_s=1"],
    ["perturbation=sensor", "perturbation.t_s=1", "terrain=rough"],
])
def test_a_batch_gives_each_trial_its_row_alone(overrides):
    configs = _configs(overrides, [2, 0, 1])
    alone = [_metrics(run_trial(cfg)[0]) for cfg in configs]
    batched = [_metrics(row) for row in run_batch(configs)]
    assert batched == alone
    assert len({row["phi12"] for row in alone}) > 1  # the seeds made different trials
    assert _metrics(run_batch(configs[1:2])[0]) == alone[1]  # and a batch of one


def test_a_batch_of_16_gives_the_rows_of_batches_of_1():
    configs = [compose(["sim=mujoco", "sim.duration_s=1.5", "sim.hold_updates=30", f"seed={s}"])
               for s in range(16)]
    batched = [_metrics(r) for r in run_batch(configs)]
    assert [batched[s] for s in (0, 7, 15)] == [_metrics(run_batch([configs[s]])[0]) for s in (0, 7, 15)]
    assert len({row["phi12"] for row in batched}) > 8  # sixteen different trials


def test_batches_hold_only_configs_that_differ_in_the_seed():
    configs = (_configs(["feedback=pm"], range(5)) + _configs(["feedback=pr"], range(2))
               + [compose(["seed=0"])])  # PyBullet: never batched
    assert batch_groups(configs, size=2) == [[0, 1], [2, 3], [4], [5, 6], [7]]


def test_a_batch_of_different_configs_is_refused():
    configs = _configs(["feedback=pm"], [0]) + _configs(["feedback=pm", "feedback.gain=0.2"], [1])
    with pytest.raises(ValueError, match="differ only in their seed"):
        run_batch(configs)


@pytest.mark.parametrize("engine", ["mujoco", "pybullet"])
def test_the_step_clock_times_the_engine_inside_a_trial_and_lets_go(engine):
    import time

    import mujoco

    from cpgexp.quadruped.engines.clock import step_clock
    from cpgexp.quadruped.engines.pybullet import QuadrupedWorld

    step, build = mujoco.mj_step, QuadrupedWorld.__init__
    cfg = compose([f"sim={engine}", "sim.duration_s=1", "sim.hold_updates=30"])
    with step_clock(engine) as clock:
        began = time.perf_counter()
        run_trial(cfg)
        wall = time.perf_counter() - began
    assert 0 < clock.seconds < wall
    assert (mujoco.mj_step, QuadrupedWorld.__init__) == (step, build)


def test_bench_batch_figures_are_shares_and_rates():
    from cpgexp.studies.bench import _batch_figures

    figures = _batch_figures(compose(SHORT), (1, 2), raw=1e5)
    assert figures["best_batch"] in (1, 2) and figures["best_batch_over_raw"] > 0
    for size in (1, 2):
        assert figures[f"trials_per_s_batch_{size}"] > 0
        assert 0 < figures[f"python_share_batch_{size}"] < 1


def test_rpy_series_is_rpy_from_quat_bit_for_bit():
    import numpy as np

    from cpgexp.quadruped.engines.mujoco import rpy_from_quat, rpy_series

    q = np.random.default_rng(1).normal(size=(2000, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    q[:3] = [[1, 0, 0, 0], [0.7071068, 0, 0.7071068, 0], [np.nan, 0, 0, 0]]  # level, |sin| ≥ 1
    one_by_one = np.array([rpy_from_quat(row) for row in q])
    np.testing.assert_array_equal(rpy_series(q), one_by_one)  # NaN where NaN, else equal bits
