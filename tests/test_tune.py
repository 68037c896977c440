"""cpgexp tune on a synthetic success surface (no simulation): a known region is found within
a stated budget, the same seed gives the same points (with --jobs 1 and 2), and a kill
followed by --resume adds no duplicate evaluation."""

from __future__ import annotations

import multiprocessing
import os
import signal

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from cpgexp.config import ConfigError
from cpgexp.studies.grid import TrialSpec, trial_key
from cpgexp.studies.study import report as report_study
from cpgexp.studies.tune import open_tune, resume_tune
from cpgexp.studies.tune_report import write_tune_results
from cpgexp.studies.tune_space import parse_space

SPACE = ["cpg.mi=interval(0.08,0.2)", "robot.lift_m=interval(0.004,0.015)"]
# the known answer: each cell passes in its own band; all four only in mi [0.12, 0.16] x
# lift [0.008, 0.012], 12 % of the space
BANDS = {("pm", "normal"): {"mi": (0.10, 0.18)},
         ("pr", "normal"): {"lift": (0.007, 0.013)},
         ("pm", "load"): {"mi": (0.12, 0.17), "lift": (0.006, 1.0)},
         ("pr", "load"): {"mi": (0.0, 0.16), "lift": (0.008, 0.012)}}
REGION = {"cpg.mi": (0.12, 0.16), "robot.lift_m": (0.008, 0.012)}
OBJECTIVE = {"mechanisms": {"pm": ["feedback=pm"], "pr": ["feedback=pr"]},
             "situations": ["normal", "load"], "trials": 5, "target_successes": 4,
             "startup_evaluations": 8}
CALLS: list[str] = []


def synthetic_row(spec: dict) -> dict:
    """A trial's row from the surface: success with p = 0.97 inside the cell's band, 0.15
    outside, drawn from the seed, the cell and the point only (not the rest of the config)."""
    config = spec["config"]
    key = trial_key(TrialSpec(config, spec["study"]))
    CALLS.append(key)
    value = {"mi": config["cpg"]["mi"], "lift": config["robot"]["lift_m"]}
    band = BANDS[(config["feedback"]["name"], config["scenario"]["name"])]
    inside = all(lo <= value[k] <= hi for k, (lo, hi) in band.items())
    cell = list(BANDS).index((config["feedback"]["name"], config["scenario"]["name"]))
    rng = np.random.default_rng([config["seed"], cell, round(value["mi"] * 1e6), round(value["lift"] * 1e7)])
    success = bool(rng.random() < (0.97 if inside else 0.15))
    return {"study": spec["study"], "trial_key": key, "seed": config["seed"],
            "feedback": config["feedback"]["name"], "scenario": config["scenario"]["name"],
            "status": "ok", "converged": success, "success": success,
            "orbit_offset_max": 0.1 + abs(value["mi"] - 0.14), "gait_load": "trot" if success else "none"}


def tune(folder, evaluations=10, seed=0, jobs=1, worker=synthetic_row):
    session = open_tune(SPACE, OBJECTIVE, evaluations, seed, folder)
    try:
        session.run(worker=worker, jobs=jobs)
    finally:
        session.close()
    return write_tune_results(folder)[0]


def points(folder) -> list[tuple]:
    table = pd.read_csv(folder / "evaluations.csv")
    return list(zip(table["cpg.mi"], table["robot.lift_m"], table["state"]))


def test_known_region_found_within_30_evaluations(tmp_path):
    """Within 30 evaluations the target holds at >= 6 points (a uniform random search would
    expect 3.6), every one inside the known region."""
    result = tune(tmp_path / "t", evaluations=30)
    best = result["best"]
    assert best["target_met"], best
    assert result["region"]["points"] >= 6 and result["region"]["missed_inside"] == 0
    for key, (lo, hi) in REGION.items():
        low, high = result["region"]["bounds"][key]
        assert lo <= low <= high <= hi, (key, result["region"])
    assert set(result["importances"]) == set(REGION)
    folder = tmp_path / "t"
    trials = pd.read_csv(folder / "trials.csv")
    assert trials["trial_key"].is_unique
    assert {"cpg.mi", "robot.lift_m"} <= set(trials.columns)
    assert (folder / "figures" / "tune_history.png").is_file()
    assert (folder / "figures" / "tune_success_cpg_mi_robot_lift_m.png").is_file()
    assert "cpg.mi=" in best["overrides"] and len(best["reproduce"]) == 2
    (folder / "figures" / "tune_history.png").unlink()
    summary, figures, swept, _ = report_study(folder)  # `cpgexp report` redraws it
    assert swept == list(REGION) and (folder / "figures" / "tune_history.png") in figures
    assert set(summary["cpg.mi"]) == set(pd.read_csv(folder / "evaluations.csv")["cpg.mi"])


def test_same_seed_same_points_with_one_and_two_jobs(tmp_path):
    tune(tmp_path / "a", seed=3)
    tune(tmp_path / "b", seed=3, jobs=2)
    tune(tmp_path / "c", seed=4)
    assert points(tmp_path / "a") == points(tmp_path / "b")
    assert points(tmp_path / "a") != points(tmp_path / "c")


def _killed_tune(folder, after: int) -> None:
    """Child process: a tune whose worker SIGKILLs the process on its `after`-th trial."""
    def worker(spec: dict) -> dict:
        if len(CALLS) + 1 >= after:
            os.kill(os.getpid(), signal.SIGKILL)
        return synthetic_row(spec)

    CALLS.clear()
    tune(folder, worker=worker)


def test_resume_after_kill_adds_no_duplicate_evaluation(tmp_path):
    tune(tmp_path / "whole", seed=0)
    child = multiprocessing.get_context("fork").Process(target=_killed_tune, args=(tmp_path / "k", 60))
    child.start()
    child.join(120)
    assert child.exitcode == -signal.SIGKILL
    before = pd.read_csv(tmp_path / "k" / "trials.csv")
    assert len(before) == 59
    CALLS.clear()
    session = resume_tune(tmp_path / "k")
    try:
        session.run(worker=synthetic_row)
    finally:
        session.close()
    import optuna

    from cpgexp.studies.tune_space import DB_FILE, STUDY_NAME

    states = [t.state.name for t in optuna.load_study(
        study_name=STUDY_NAME, storage=f"sqlite:///{tmp_path / 'k' / DB_FILE}").trials]
    assert states.count("FAIL") == 1  # the evaluation the kill cut off, then re-run
    write_tune_results(tmp_path / "k")
    after = pd.read_csv(tmp_path / "k" / "trials.csv")
    assert after["trial_key"].is_unique
    assert not set(CALLS) & set(before["trial_key"])  # no saved trial was run again
    assert points(tmp_path / "k") == points(tmp_path / "whole")


@pytest.mark.parametrize("free, message", [
    (["cpg.nope=interval(0,1)"], "cpg.nope"),
    (["robot.lift_m=interval(0.02,0.01)"], "low < high"),
    (["robot.grf_filter=interval(0.1,1.5)"], "grf_filter"),
    (["scenario=choice(normal,load)"], "set by the objective"),
    (["cpg.mi=0.1"], "no free parameter"),
])
def test_bad_space_is_one_line_refusal(tmp_path, free, message):
    with pytest.raises(ConfigError, match=message) as info:
        open_tune(free, OBJECTIVE, 5, 0, tmp_path / "x")
    assert "\n" not in str(info.value)
    assert not (tmp_path / "x").exists()


def test_cli_refuses_unknown_objective_with_exit_2(tmp_path):
    from cpgexp.cli import app

    result = CliRunner().invoke(app, ["tune", *SPACE, "--objective", "nope", "--out", str(tmp_path / "x")])
    assert result.exit_code == 2 and "nope" in result.output and "pm_pr" in result.output
    assert not (tmp_path / "x").exists()


def test_space_grammar():
    fixed, params = parse_space(["seed=2", "cpg.mi=tag(log,interval(0.05,0.2))",
                                 "robot.grf_filter=choice(0.1,0.2)", "sim.physics_substeps=tag(int,interval(2,8))"])
    assert fixed == ["seed=2"]
    assert [(p.key, p.kind, p.log) for p in params] == [
        ("cpg.mi", "float", True), ("robot.grf_filter", "choice", False),
        ("sim.physics_substeps", "int", False)]
    assert params[0].override(0.123456789) == "cpg.mi=0.123457"


def test_point_config_is_the_composed_config(tmp_path):
    """The per-point shortcut (a cell composed once, values set, not re-validated) gives the
    config, and so the trial key, that composing the point's overrides gives."""
    from cpgexp.config import compose
    from cpgexp.studies.tune import Cells
    from cpgexp.studies.tune_space import make_plan

    plan = make_plan(SPACE + ["robot.front_knee_gain=interval(-0.2,-0.05)"], OBJECTIVE, 5, 0)
    cells = Cells(plan)
    cells.check_ranges()
    assert cells.proven == {name for name, _ in plan.objective.cells}
    point = {"cpg.mi": 0.1371, "robot.lift_m": 0.0093, "robot.front_knee_gain": -0.123}
    for name, overrides in plan.objective.cells:
        fast = cells.cell_config(name, overrides, point)
        assert fast["robot"]["hind_knee_gain"] == -0.123  # the interpolation follows
        assert fast == compose([*overrides, *(f"{k}={v}" for k, v in point.items())]).to_dict()
