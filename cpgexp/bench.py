"""Throughput, scaling and memory figures (README "Performance"), measured in one process run.

raw: physics steps per second of the default quadruped standing with its motors holding a
pose and nothing else (the engine's limit). trial: a full default trial, as simulated
seconds per wall second and as physics steps per second over raw. scale: trials per minute
with 1 and with 2 local workers. memory: the largest worker's peak RSS, and the RSS growth
of one worker over many consecutive trials. env: a 200-step random-action rollout of the
Gymnasium environment QuadrupedCPG-v0 (reset, with its hold, included) against the CLI's
trial loop over the same hold and updates. video: a --quick trial recorded at 640x480,
30 fps, against the same trial unrecorded (needs the [video] extra, else nan).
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


def env_and_trial_s(overrides: list[str], steps: int = 200,
                    repeats: int = 3) -> tuple[float, float, float]:
    """Best wall times of reset + `steps` steps of QuadrupedCPG-v0 with random actions and
    with zero actions, and of simulate() over the same hold and `steps` updates; each builds
    its world. Zero actions make the very physics of the trial loop, so that ratio is the
    environment's own overhead; random actions thrash the feet and cost the engine more."""
    import gymnasium as gym
    import numpy as np

    import cpgexp.envs  # noqa: F401  (registers the ids)
    from cpgexp.quadruped.trial import simulate

    cfg = compose(overrides + [f"sim.duration_s={steps / compose(overrides).sim.control_hz}"])
    env = gym.make("cpgexp/QuadrupedCPG-v0", overrides=overrides)
    env.action_space.seed(0)
    zero = np.zeros(env.action_space.shape, dtype=np.float32)
    times: dict[str, list[float]] = {"random": [], "zero": [], "trial": []}

    def rollout(random: bool) -> None:
        env.reset(seed=0)
        for _ in range(steps):
            env.step(env.action_space.sample() if random else zero)

    try:
        for _ in range(repeats):  # interleaved, so a busy core slows all alike
            for name, run in (("random", lambda: rollout(True)), ("zero", lambda: rollout(False)),
                              ("trial", lambda: simulate(cfg))):
                began = time.perf_counter()
                run()
                times[name].append(time.perf_counter() - began)
    finally:
        env.close()
    return min(times["random"]), min(times["zero"]), min(times["trial"])


def video_and_trial_s(overrides: list[str]) -> tuple[float, float]:
    """Wall time of a --quick trial recorded at 640x480, 30 fps, and of the same unrecorded."""
    import tempfile

    from cpgexp.quadruped.trial import simulate
    from cpgexp.studies.grid import QUICK
    from cpgexp.video import TrialRecorder, VideoError, check_video

    cfg = compose(QUICK + overrides)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "bench.mp4"
        try:
            check_video(path, 30.0)
        except VideoError:
            return float("nan"), float("nan")
        began = time.perf_counter()
        simulate(cfg)
        plain = time.perf_counter() - began
        began = time.perf_counter()
        recorder = TrialRecorder(path, cfg.sim.control_hz)
        try:
            simulate(cfg, on_update=recorder)
        finally:
            recorder.close()
        return time.perf_counter() - began, plain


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

    # last: these load the EGL plugin into this process, and the memory stage forks its
    # workers from it (their peak RSS would count the plugin)
    stage("Gymnasium rollout against the trial loop")
    random_s, zero_s, loop_s = env_and_trial_s(overrides)
    figures["env_random_200_s"] = random_s
    figures["env_zero_action_200_s"] = zero_s
    figures["trial_loop_200_s"] = loop_s
    figures["env_random_speed_over_trial_loop"] = loop_s / random_s
    figures["env_zero_action_speed_over_trial_loop"] = loop_s / zero_s
    stage("video recording against the same trial")
    video_s, plain_s = video_and_trial_s(overrides)
    figures["video_trial_s"] = video_s
    figures["video_over_trial"] = video_s / plain_s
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
