"""A study folder from start to summary: everything the CLI does except parsing and printing.

Every check runs before the first byte is written (configs, robot files, the folder), and a
folder is locked while a process writes it, so a misuse leaves existing results as they were.
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterator

import pandas as pd
from omegaconf import OmegaConf

from cpgexp.config import ConfigError, ExperimentConfig, from_dict
from cpgexp.executors import EXECUTORS, run_local, run_submitit
from cpgexp.resources import resolve_path
from cpgexp.results import (FolderLock, ResultsError, TrialTable, check_new_folder, columns_for,
                            complete_trial_keys, git_commit, new_run_dir, read_folder_file)
from cpgexp.studies.grid import QUICK, TrialSpec, build_specs, expand_preset, trial_key
from cpgexp.studies.summary import summary_table

STUDY_FILE = "study.yaml"
TRIAL_ROBOT = "quadruped"  # run, sweep, compare-pm-pr and bench simulate the quadruped trial


def check_robot_files(config: dict) -> None:
    """The robot's model file must exist before anything is run or written."""
    urdf = config["robot"].get("urdf")
    if urdf is not None and not resolve_path(urdf).is_file():
        raise ConfigError(f"robot.urdf={urdf!r}: file not found ({resolve_path(urdf)})")


def check_trial_robot(config: dict, command: str) -> None:
    """run/sweep/compare-pm-pr run the quadruped trial; the other robots are trained."""
    robot = config["robot"]["name"]
    if robot != TRIAL_ROBOT:
        raise ConfigError(f"robot={robot!r}: `cpgexp {command}` runs robot={TRIAL_ROBOT} only; "
                          f"robot={robot} learns with `cpgexp train robot={robot} learner=...`")


def perturbed(config: dict) -> bool:
    """A trial with a timed perturbation or non-flat terrain: its table has the recovery columns."""
    return (config.get("perturbation", {}).get("name", "none") != "none"
            or config.get("terrain", {}).get("name", "flat") != "flat")


def run_spec(spec: dict) -> dict:
    """Worker entry point: one trial, one row (plus its swept parameter columns)."""
    from cpgexp.quadruped.trial import run_trial

    cfg = from_dict(spec["config"])
    row, _ = run_trial(cfg, study=spec["study"], commit=spec["commit"])
    row.update(spec["swept"])
    return row


def run_single(cfg: ExperimentConfig, out: Path | None, trace: bool = False,
               gui: bool = False, on_update: Callable | None = None) -> tuple[dict, Path]:
    """One trial in its own folder: config.yaml, trials.csv (+ trace.npz); `on_update` sees
    every control update (quadruped.trial.simulate)."""
    from cpgexp.quadruped.trial import run_trial

    check_trial_robot(cfg.to_dict(), "run")
    check_robot_files(cfg.to_dict())
    folder = new_run_dir("run", out, cfg.key())
    with FolderLock(folder):
        check_new_folder(folder)  # another process may have written it meanwhile
        (folder / "config.yaml").write_text(cfg.to_yaml())
        row, series = run_trial(cfg, gui=gui, commit=git_commit(), on_update=on_update)
        with TrialTable(folder / "trials.csv", columns_for(robustness=perturbed(cfg.to_dict()))) as table:
            table.add(row)
        if trace and series is not None:
            series.save(folder / "trace.npz")
    return row, folder


@dataclass
class Study:
    """A study folder being written: its grid, its specs and the lock that makes it ours."""

    command: str
    folder: Path
    overrides: list[str]
    trials: int
    swept: list[str]
    specs: list[TrialSpec]
    lock: FolderLock

    @property
    def columns(self) -> list[str]:
        return columns_for(self.swept, any(perturbed(spec.config) for spec in self.specs))

    def pending(self) -> list[TrialSpec]:
        """The specs whose trial key has no complete row yet."""
        finished = complete_trial_keys(self.folder / "trials.csv", self.columns)
        return [spec for spec in self.specs if trial_key(spec) not in finished]

    def run(self, todo: list[TrialSpec], jobs: int, executor: str) -> Iterator[dict]:
        """Run `todo`, appending and flushing each row as it finishes; yields the rows."""
        if not todo:
            return
        specs = [spec.as_dict() for spec in todo]
        rows = (run_local(run_spec, specs, jobs) if executor == "local"
                else run_submitit(run_spec, specs, jobs, self.folder / "submitit"))
        with TrialTable(self.folder / "trials.csv", self.columns) as table:
            for row in rows:
                table.add(row)
                yield row

    def close(self) -> None:
        self.lock.release()


def check_workers(jobs: int | None, executor: str) -> int:
    if executor not in EXECUTORS:
        raise ConfigError(f"--executor {executor!r} is unknown; valid: {', '.join(EXECUTORS)}")
    jobs = jobs if jobs is not None else (os.cpu_count() or 1)
    if jobs < 1:
        raise ConfigError(f"--jobs {jobs}: must be at least 1")
    return jobs


def plan_specs(command: str, overrides: list[str], trials: int) -> tuple[list[TrialSpec], list[str]]:
    """Every trial of a study, validated (configs, robot, files); nothing is written."""
    specs, swept = build_specs(overrides, trials, command, git_commit())
    for spec in specs:
        check_trial_robot(spec.config, command)
    for config in {spec.config["robot"].get("urdf"): spec.config for spec in specs}.values():
        check_robot_files(config)
    return specs, swept


def open_study(command: str, overrides: list[str], trials: int | None, out: Path | None,
               quick: bool = False) -> Study:
    """A new study: validated in full, then its folder created, locked and described."""
    overrides, preset_trials = expand_preset(overrides)
    trials = trials if trials is not None else (preset_trials or 15)
    if quick:
        overrides = QUICK + overrides
    specs, swept = plan_specs(command, overrides, trials)
    tag = hashlib.sha1(repr((overrides, trials)).encode()).hexdigest()[:8]
    folder = new_run_dir(command, out, tag)
    lock = FolderLock(folder)
    try:
        check_new_folder(folder)  # another process may have written it meanwhile
        (folder / STUDY_FILE).write_text(OmegaConf.to_yaml(OmegaConf.create(
            {"command": command, "overrides": overrides, "trials": trials, "swept": swept})))
        (folder / "config.yaml").write_text(OmegaConf.to_yaml(OmegaConf.create(specs[0].config)))
    except BaseException:
        lock.release()
        raise
    return Study(command, folder, overrides, trials, swept, specs, lock)


def read_study_file(folder: Path) -> dict:
    """study.yaml of a folder, checked; ResultsError if the folder is not a study."""
    def parse(meta: dict) -> dict:
        return {"command": meta["command"], "overrides": list(meta["overrides"]),
                "trials": int(meta["trials"]), "swept": list(meta.get("swept", []))}

    return read_folder_file(folder, STUDY_FILE, "study", parse)


def resume_study(folder: Path) -> Study:
    """An interrupted study, locked; its table is checked before anything runs."""
    try:
        meta = read_study_file(folder)
    except ResultsError as exc:
        raise ResultsError(f"--resume {exc}") from None
    specs, swept = plan_specs(meta["command"], meta["overrides"], meta["trials"])
    lock = FolderLock(folder)
    study = Study(meta["command"], folder, meta["overrides"], meta["trials"], swept, specs, lock)
    try:
        complete_trial_keys(folder / "trials.csv", study.columns)
    except BaseException:
        lock.release()
        raise
    return study


def summarise(folder: Path, swept: list[str] | None = None) -> tuple[pd.DataFrame, list[Path]]:
    """summary.csv and every figure of a study folder, from its trials.csv alone."""
    from cpgexp.report import draw_study

    if swept is None:
        swept = read_study_file(folder)["swept"] if (folder / STUDY_FILE).is_file() else []
    trials = pd.read_csv(folder / "trials.csv")
    if trials.empty:
        return trials, []
    summary = summary_table(trials, swept)
    summary.to_csv(folder / "summary.csv", index=False)
    figures = draw_study(folder)
    command = read_study_file(folder)["command"] if (folder / STUDY_FILE).is_file() else ""
    if command == "robustness":
        from cpgexp.studies.robustness import write_robustness

        figures += write_robustness(folder, trials, swept)
    if command == "tune":
        from cpgexp.studies.tune_report import write_tune_results

        figures += write_tune_results(folder)[1]
    return summary, figures


def report(folder: Path) -> tuple[pd.DataFrame, list[Path], list[str]]:
    """Redraw a finished (or interrupted) study's summary and figures; locked while drawn."""
    if not (folder / "trials.csv").is_file():
        raise ResultsError(f"{folder}: no trials.csv or learning_curve.csv there "
                           "(not a cpgexp results folder)")
    swept = read_study_file(folder)["swept"] if (folder / STUDY_FILE).is_file() else []
    with FolderLock(folder):
        summary, figures = summarise(folder, swept)
    return summary, figures, swept

