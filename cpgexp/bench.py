"""Throughput, scaling and memory figures (README "Performance"), measured in one process run.

raw: physics steps per second of the default quadruped standing with its motors holding a
pose and nothing else (the engine's limit). trial: a full default trial, as simulated
seconds per wall second and as physics steps per second over raw. scale: trials per minute
with 1 and with 2 local workers. memory: the largest worker's peak RSS, and the RSS growth
of one worker over many consecutive trials.
"""

from __future__ import annotations

import concurrent.futures as cf
import csv
import multiprocessing
import resource
import time
from pathlib import Path
from typing import Callable

from cpgexp.config import ExperimentConfig, compose
from cpgexp.executors import run_local
from cpgexp.studies.grid import TrialSpec
from cpgexp.studies.study import run_spec


def raw_steps_per_s(cfg: ExperimentConfig, steps: int = 2400) -> float:
    import numpy as np

    from cpgexp.quadruped.motor_map import MotorMap
    from cpgexp.engines.pybullet import QuadrupedWorld

    world = QuadrupedWorld(cfg.robot, cfg.scenario, cfg.sim)
    try:
        pose = MotorMap(cfg.robot)(np.zeros((2, 4)))
        world.hold_in_air(world.foot_depth(pose) + 0.001)
        world.set_joint_positions(pose)
        world.release()
        world.step(pose)  # motors set once; from here on only the engine runs
        step = world.client.stepSimulation
        began = time.perf_counter()
        for _ in range(steps):
            step()
        return steps / (time.perf_counter() - began)
    finally:
        world.close()


def _specs(cfg: ExperimentConfig, count: int) -> list[dict]:
    base = cfg.to_dict()
    return [TrialSpec({**base, "seed": seed}, "bench").as_dict() for seed in range(count)]


def _peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _rss_mb() -> float:
    import psutil

    return psutil.Process().memory_info().rss / 2**20


def _memory_run(spec_and_count: tuple[dict, int]) -> tuple[float, float, float]:
    """In a fresh worker: RSS after a warm-up of 10 trials and after `count` more."""
    spec, count = spec_and_count
    for _ in range(10):
        run_spec(spec)
    warm = _rss_mb()
    for _ in range(count):
        run_spec(spec)
    return warm, _rss_mb(), _peak_rss_mb()


def _trials_per_min(specs: list[dict], jobs: int) -> float:
    """Trials per minute of one batch on `jobs` workers."""
    began = time.perf_counter()
    rows = list(run_local(run_spec, specs, jobs))
    elapsed = time.perf_counter() - began
    assert len(rows) == len(specs)
    return 60.0 * len(specs) / elapsed


def run_bench(overrides: list[str], trials: int = 6, memory_trials: int = 200,
              on_stage: Callable[[str], None] | None = None) -> dict[str, float]:
    """All figures of `cpgexp bench` for the config composed from `overrides`."""
    stage = on_stage or (lambda name: None)
    cfg = compose(overrides)
    sim = cfg.sim
    figures: dict[str, float] = {"physics_hz": sim.control_hz * sim.physics_substeps,
                                 "solver_iterations": sim.solver_iterations}
    stage("raw engine speed")
    figures["raw_steps_per_s"] = raw_steps_per_s(cfg)

    stage("one full trial")
    began = time.perf_counter()
    row = run_spec(_specs(cfg, 1)[0])
    wall = time.perf_counter() - began
    simulated_s = sim.hold_updates / sim.control_hz + sim.duration_s
    figures["trial_wall_s"] = wall
    figures["trial_realtime_factor"] = simulated_s / wall
    physics_steps = simulated_s * sim.control_hz * sim.physics_substeps
    figures["trial_over_raw"] = physics_steps / wall / figures["raw_steps_per_s"]
    figures["trial_status_ok"] = float(row["status"] in ("ok", "fell"))

    stage(f"{trials} trials on 1 worker")
    figures["trials_per_min_1_worker"] = _trials_per_min(_specs(cfg, trials), 1)
    stage(f"{2 * trials} trials on 2 workers")
    figures["trials_per_min_2_workers"] = _trials_per_min(_specs(cfg, 2 * trials), 2)
    figures["speedup_2_workers"] = figures["trials_per_min_2_workers"] / figures["trials_per_min_1_worker"]

    stage(f"memory over {memory_trials} consecutive short trials in one worker")
    short = compose(overrides + ["sim.duration_s=1", "sim.hold_updates=30"])
    context = multiprocessing.get_context("fork")
    with cf.ProcessPoolExecutor(max_workers=1, mp_context=context) as pool:
        warm, last, peak_short = pool.submit(_memory_run, (_specs(short, 1)[0], memory_trials)).result()
    with cf.ProcessPoolExecutor(max_workers=1, mp_context=context) as pool:
        peak_full = pool.submit(_memory_run, (_specs(cfg, 1)[0], 0)).result()[2]
    figures["peak_rss_mb"] = max(peak_short, peak_full)
    figures["rss_growth_mb"] = last - warm
    figures["memory_trials"] = memory_trials
    return figures


def write_bench(folder: Path, figures: dict[str, float]) -> Path:
    """bench.csv: one (metric, value) row per figure."""
    path = folder / "bench.csv"
    with path.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["metric", "value"])
        for metric, value in figures.items():
            writer.writerow([metric, f"{value:.6g}"])
    return path
