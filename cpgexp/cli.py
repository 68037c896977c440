"""cpgexp command line: the only module that prints.

Every command takes Hydra-style overrides as trailing arguments, e.g.
`cpgexp run feedback=pr feedback.threshold=0.64 scenario=load seed=3`.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console
from rich.table import Table

from cpgexp.config import ConfigError, ExperimentConfig, compose, resolve_path
from cpgexp.results import ResultsError, TrialTable, columns_for, git_commit, new_run_dir

app = typer.Typer(add_completion=False, no_args_is_help=True, pretty_exceptions_enable=False,
                  help="Reproducible CPG + sensory-feedback locomotion experiments in PyBullet.")
# logs and pipes get 120 columns (rich's 80 would abbreviate the summary tables); a real
# terminal keeps its own width
console = Console() if sys.stdout.isatty() else Console(width=120)
errors = Console(stderr=True)

QUICK = ["sim.duration_s=5", "sim.hold_updates=60"]
STUDY_DIR_FILE = "study.yaml"
OverridesArg = typer.Argument(None, help="Hydra overrides, e.g. feedback=pr seed=3",
                              show_default=False)


def fail(message: str) -> None:
    """One clear line on stderr and exit code 2: the contract for every bad input."""
    errors.print(f"[bold red]error:[/] {message}", highlight=False, soft_wrap=True)
    raise typer.Exit(2)


def load_config(overrides: list[str] | None) -> ExperimentConfig:
    try:
        cfg = compose(overrides or [])
    except ConfigError as exc:
        fail(str(exc))
    check_robot_files(cfg)
    return cfg


def load_saved_config(path: Path, overrides: list[str]) -> ExperimentConfig:
    """A config.yaml written by an earlier run, validated as it stands."""
    from omegaconf import OmegaConf

    from cpgexp.config import from_dict

    if overrides:
        fail(f"--config {path} re-runs a saved config as it is; drop the overrides {overrides} "
             "(or edit a copy of the file)")
    if not path.is_file():
        fail(f"--config {path}: file not found")
    try:
        cfg = from_dict(OmegaConf.to_container(OmegaConf.load(path), resolve=True))
    except ConfigError as exc:
        fail(f"--config {path}: {exc}")
    except Exception as exc:  # not YAML, or not a mapping
        fail(f"--config {path}: not a cpgexp config ({' '.join(str(exc).split())})")
    check_robot_files(cfg)
    return cfg


def check_robot_files(cfg: ExperimentConfig) -> None:
    """The robot's URDF must exist before anything is run or written."""
    urdf = getattr(cfg.robot, "urdf", None)
    if urdf is not None:
        check_urdf(urdf)


def check_urdf(urdf: str) -> None:
    if not resolve_path(urdf).is_file():
        fail(f"robot.urdf={urdf!r}: file not found ({resolve_path(urdf)})")


def _fmt(value: object) -> str:
    if isinstance(value, float):
        return "—" if math.isnan(value) else f"{value:.3f}"
    return str(value)


def metrics_table(row: dict, title: str) -> Table:
    table = Table(title=title, show_header=True, header_style="bold")
    table.add_column("metric")
    table.add_column("value", justify="right")
    for key in ("status", "error", "converged", "convergence_time_s", "success", "gait", "phi12",
                "phi13", "phi14", "target_distance_rad", "phase_deviation", "cot", "distance_m",
                "forward_m", "speed_mps", "wall_s"):
        if key == "error" and not row.get(key):
            continue
        table.add_row(key, _fmt(row.get(key, "")))
    return table


@app.command()
def run(
    overrides: Optional[list[str]] = OverridesArg,
    out: Optional[Path] = typer.Option(None, "--out", help="write results exactly here"),
    trace: bool = typer.Option(False, "--trace", help="also save the per-update time series"),
    gui: bool = typer.Option(False, "--gui", help="open PyBullet's window"),
    quick: bool = typer.Option(False, "--quick", help="a 5 s trial after a short hold (smoke runs)"),
    config: Optional[Path] = typer.Option(None, "--config",
                                          help="re-run a saved config.yaml exactly (no overrides)"),
) -> None:
    """Run one trial, print its metrics and write trials.csv + config.yaml."""
    from cpgexp.trial import run_trial

    overrides = list(overrides or [])
    if quick:
        overrides = QUICK + overrides
    cfg = load_saved_config(config, overrides) if config is not None else load_config(overrides)
    try:
        folder = new_run_dir("run", out, cfg.key())
    except ResultsError as exc:
        fail(str(exc))
    (folder / "config.yaml").write_text(cfg.to_yaml())
    with console.status(f"trial {cfg.key()}: {cfg.feedback.name}, {cfg.scenario.name}, "
                        f"seed {cfg.seed}, {cfg.sim.duration_s:g} s"):
        row, series = run_trial(cfg, commit=git_commit())
    with TrialTable(folder / "trials.csv", columns_for()) as table:
        table.add(row)
    if trace and series is not None:
        series.save(folder / "trace.npz")
    console.print(metrics_table(row, f"{cfg.feedback.name} · {cfg.scenario.name} · seed {cfg.seed}"))
    console.print(f"results: {folder}")
    if row["status"] == "error":
        raise typer.Exit(1)


@app.command("show-config")
def show_config(overrides: Optional[list[str]] = OverridesArg) -> None:
    """Print the composed, validated config; nothing is run."""
    cfg = load_config(overrides)
    console.print(cfg.to_yaml(), highlight=False, markup=False)
    console.print(f"# trial_key: {cfg.key()}", highlight=False, markup=False)


def _study_preset(overrides: list[str]) -> tuple[list[str], int | None]:
    """Expand a `study=NAME` pseudo-override into the preset's overrides and trial count."""
    from omegaconf import OmegaConf

    from cpgexp.config import CONF_DIR

    presets = sorted(p.stem for p in (CONF_DIR / "study").glob("*.yaml"))
    chosen = [o for o in overrides if o.startswith("study=")]
    rest = [o for o in overrides if not o.startswith("study=")]
    if not chosen:
        return rest, None
    name = chosen[-1].split("=", 1)[1]
    if name not in presets:
        fail(f"study={name!r} is unknown; valid: {', '.join(presets)}")
    preset = OmegaConf.load(CONF_DIR / "study" / f"{name}.yaml")
    return list(preset.overrides) + rest, int(preset.trials)


def run_study(command: str, overrides: list[str], trials: int | None, jobs: int | None,
              executor: str, out: Path | None, resume: Path | None, quick: bool) -> Path:
    """Build, run (or resume) and summarise a study; returns its folder."""
    import os

    from omegaconf import OmegaConf

    from cpgexp.executors import EXECUTORS
    from cpgexp.studies import build_specs, done_keys, trial_key

    if executor not in EXECUTORS:
        fail(f"--executor {executor!r} is unknown; valid: {', '.join(EXECUTORS)}")
    jobs = jobs if jobs is not None else (os.cpu_count() or 1)
    if jobs < 1:
        fail(f"--jobs {jobs}: must be at least 1")
    if resume is not None:
        saved = resume / STUDY_DIR_FILE
        if not saved.is_file():
            fail(f"--resume {resume}: no {STUDY_DIR_FILE} there (not a cpgexp study folder)")
        meta = OmegaConf.to_container(OmegaConf.load(saved))
        folder, overrides, trials = resume, list(meta["overrides"]), int(meta["trials"])
        command = meta["command"]
    else:
        overrides, preset_trials = _study_preset(overrides)
        trials = trials if trials is not None else (preset_trials or 15)
        if quick:
            overrides = QUICK + overrides
    commit = git_commit()
    try:
        specs, swept = build_specs(overrides, trials, command, commit)
    except ConfigError as exc:
        fail(str(exc))
    for urdf in sorted({str(spec.config["robot"].get("urdf")) for spec in specs} - {"None"}):
        check_urdf(urdf)
    if resume is None:
        try:
            folder = new_run_dir(command, out, _hash(overrides, trials))
        except ResultsError as exc:
            fail(str(exc))
        (folder / STUDY_DIR_FILE).write_text(OmegaConf.to_yaml(OmegaConf.create(
            {"command": command, "overrides": overrides, "trials": trials, "swept": swept})))
        (folder / "config.yaml").write_text(OmegaConf.to_yaml(OmegaConf.create(specs[0].config)))
    finished = done_keys(folder / "trials.csv")
    todo = [spec for spec in specs if trial_key(spec) not in finished]
    console.print(f"{command}: {len(specs)} trials ({len(specs) - len(todo)} already done), "
                  f"{jobs} {executor} worker(s) -> {folder}")
    _run_with_progress(todo, swept, jobs, executor, folder)
    _summarise(folder, swept)
    return folder


def _hash(overrides: list[str], trials: int) -> str:
    import hashlib

    return hashlib.sha1(repr((overrides, trials)).encode()).hexdigest()[:8]


def _run_with_progress(todo: list, swept: list[str], jobs: int, executor: str,
                       folder: Path) -> None:
    """Run the pending trials, appending each row as it arrives, under a progress bar."""
    from rich.progress import (BarColumn, MofNCompleteColumn, Progress, TextColumn,
                               TimeElapsedColumn, TimeRemainingColumn)

    from cpgexp.executors import run_local, run_submitit
    from cpgexp.studies import run_spec

    if not todo:
        return
    specs = [spec.as_dict() for spec in todo]
    rows = (run_local(run_spec, specs, jobs) if executor == "local"
            else run_submitit(run_spec, specs, jobs, folder / "submitit"))
    successes = done = 0
    progress = Progress(TextColumn("[bold]trials"), BarColumn(), MofNCompleteColumn(),
                        TextColumn("success {task.fields[rate]}"), TimeElapsedColumn(),
                        TextColumn("ETA"), TimeRemainingColumn(), console=console)
    with TrialTable(folder / "trials.csv", columns_for(swept)) as table, progress:
        task = progress.add_task("trials", total=len(specs), rate="—")
        try:
            for row in rows:
                table.add(row)
                done += 1
                successes += bool(row.get("success"))
                progress.update(task, advance=1, rate=f"{successes}/{done}")
        except KeyboardInterrupt:
            progress.stop()
            errors.print(f"interrupted: {done} new rows saved; continue with "
                         f"`cpgexp {todo[0].study} --resume {folder}`")
            raise typer.Exit(130)


def _summarise(folder: Path, swept: list[str]) -> None:
    import pandas as pd

    from cpgexp.report import draw_study
    from cpgexp.studies import study_summary

    trials = pd.read_csv(folder / "trials.csv")
    if trials.empty:
        console.print(f"results: {folder} (no trials finished)")
        return
    summary = study_summary(trials, swept)
    summary.to_csv(folder / "summary.csv", index=False)
    figures = draw_study(folder)
    table = Table(title=f"summary ({len(trials)} trials)", header_style="bold")
    headers = {"feedback": "fb", "feedback_param": "γ|F_t", "scenario": "scenario", "n": "n",
               "success_rate": "success", "n_converged": "conv", "T_median": "T med [s]",
               "phase_deviation_median": "φs med", "cot_mean": "COT", "speed_mean": "m/s",
               "target_distance_mean": "Δtrot"}
    headers.update({key: key.split(".")[-1] for key in swept if key not in headers})
    swept = [k for k in swept if k not in ("feedback.gain", "feedback.threshold")]  # = γ|F_t
    shown = [c for c in ["feedback", "feedback_param", "scenario", *swept, "n", "success_rate",
                         "n_converged", "T_median", "phase_deviation_median", "cot_mean",
                         "speed_mean", "target_distance_mean"] if c in summary.columns]
    shown = list(dict.fromkeys(shown))
    for column in shown:
        table.add_column(headers[column], justify="right")
    for _, r in summary.iterrows():
        table.add_row(*[_fmt(r[c]) for c in shown])
    console.print(table)
    console.print(f"results: {folder}  (figures: {', '.join(p.name for p in figures) or 'none'})")


TrialsOpt = typer.Option(None, "--trials", help="seeds per grid point (default: preset or 15)")
JobsOpt = typer.Option(None, "--jobs", help="worker processes (default: all cores)")
ExecutorOpt = typer.Option("local", "--executor", help="local | submitit")
OutOpt = typer.Option(None, "--out", help="write results exactly here")
ResumeOpt = typer.Option(None, "--resume", help="continue the study saved in this folder")
QuickOpt = typer.Option(False, "--quick", help="5 s trials (smoke runs, CI)")


@app.command()
def sweep(overrides: Optional[list[str]] = OverridesArg, trials: Optional[int] = TrialsOpt,
          jobs: Optional[int] = JobsOpt, executor: str = ExecutorOpt,
          out: Optional[Path] = OutOpt, resume: Optional[Path] = ResumeOpt,
          quick: bool = QuickOpt) -> None:
    """A grid from comma lists / range(a,b,step) in the overrides x --trials seeds.

    Presets: study=pm_gain (paper Fig. 4), study=pr_threshold (Fig. 5).
    """
    run_study("sweep", list(overrides or []), trials, jobs, executor, out, resume, quick)


@app.command("compare-pm-pr")
def compare_pm_pr(overrides: Optional[list[str]] = OverridesArg, trials: Optional[int] = TrialsOpt,
                  jobs: Optional[int] = JobsOpt, executor: str = ExecutorOpt,
                  out: Optional[Path] = OutOpt, resume: Optional[Path] = ResumeOpt,
                  quick: bool = QuickOpt) -> None:
    """The paper's study: PM (γ=0.36) vs PR (F_t=0.64) in S1-S4 (Fig. 7-11)."""
    grid = ["feedback=pm,pr", "scenario=normal,noise,damage,load"]
    run_study("compare-pm-pr", grid + list(overrides or []), trials, jobs, executor, out, resume,
              quick)


@app.command()
def report(folder: Path = typer.Argument(..., help="a results folder of sweep/compare-pm-pr/train, "
                                         "or a folder of train runs (one per learner seed)")) -> None:
    """Redraw summary.csv and every figure of a results folder from its CSVs alone."""
    from omegaconf import OmegaConf

    from cpgexp.report import draw_learner, draw_learner_seeds

    if (folder / "learning_curve.csv").is_file():
        figures = draw_learner(folder)
        console.print(f"figures: {', '.join(str(p) for p in figures)}")
        return
    if sorted(folder.glob("*/learning_curve.csv")):
        try:
            figures = draw_learner_seeds(folder)
        except ValueError as exc:
            fail(str(exc))
        console.print(f"figures: {', '.join(str(p) for p in figures)}")
        return
    if not (folder / "trials.csv").is_file():
        fail(f"{folder}: no trials.csv or learning_curve.csv there (not a cpgexp results folder)")
    meta = OmegaConf.load(folder / STUDY_DIR_FILE) if (folder / STUDY_DIR_FILE).is_file() else {}
    _summarise(folder, list(meta.get("swept", [])))


@app.command()
def prc(overrides: Optional[list[str]] = OverridesArg,
        out: Path = typer.Option(Path("results/prc.png"), "--out", help="PNG to write")) -> None:
    """Phase-response curve of PM for the configured CPG and gain: where in the cycle a
    loaded leg lingers (negative) or hurries (positive). Nothing is simulated."""
    from cpgexp.cpg.so2 import so2_weights
    from cpgexp.feedback.phase_modulation import phase_response
    from cpgexp.report import phase_response_figure

    cfg = load_config(overrides)
    gain = getattr(cfg.feedback, "gain", None)
    if gain is None:
        fail(f"prc needs feedback=pm (got feedback={cfg.feedback.name})")
    weights = so2_weights(cfg.cpg.mi, cfg.cpg.diagonal, cfg.cpg.base)
    curves = {f"F/mg = {load:g}": phase_response(weights, cfg.cpg.bias, gain, load)
              for load in (0.25, 0.5)}
    out.parent.mkdir(parents=True, exist_ok=True)
    phase_response_figure(curves, f"PM phase response, γ = {gain:g}, MI = {cfg.cpg.mi:g}", out)
    console.print(f"figure: {out}")


@app.command()
def bench(overrides: Optional[list[str]] = OverridesArg, out: Optional[Path] = OutOpt,
          trials: int = typer.Option(6, "--trials", help="full trials per worker for the scaling figures"),
          memory_trials: int = typer.Option(200, "--memory-trials",
                                            help="consecutive trials for the RSS growth figure")) -> None:
    """Throughput, scaling and memory of the default trial; writes bench.csv (metric,value)."""
    import csv

    from cpgexp.bench import run_bench

    if trials < 1 or memory_trials < 1:
        fail(f"--trials {trials} / --memory-trials {memory_trials}: must be at least 1")
    load_config(overrides)
    try:
        folder = new_run_dir("bench", out, "bench")
    except ResultsError as exc:
        fail(str(exc))
    with console.status("bench") as status:
        figures = run_bench(list(overrides or []), trials, memory_trials,
                            on_stage=lambda name: status.update(f"bench: {name}"))
    with (folder / "bench.csv").open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["metric", "value"])
        for metric, value in figures.items():
            writer.writerow([metric, f"{value:.6g}"])
    table = Table(title="cpgexp bench", header_style="bold")
    table.add_column("metric")
    table.add_column("value", justify="right")
    for metric, value in figures.items():
        table.add_row(metric, f"{value:.4g}")
    console.print(table)
    console.print(f"results: {folder / 'bench.csv'}")


@app.command()
def train(overrides: Optional[list[str]] = OverridesArg, out: Optional[Path] = OutOpt,
          quick: bool = typer.Option(False, "--quick",
                                     help="the learner's quick_overrides: a short run that still learns")
          ) -> None:
    """Learning: `robot=looper learner=cpg_actor_critic` or `robot=biped3 learner=nnrl`."""
    import json

    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    from cpgexp.learning import CsvLog, learners, training_config
    from cpgexp.report import draw_learner

    try:
        cfg = training_config(list(overrides or []), quick)
    except ConfigError as exc:
        fail(str(exc))
    check_robot_files(cfg)
    modules = learners()
    if cfg.learner.name not in modules:
        fail(f"learner={cfg.learner.name!r} cannot train; valid: {', '.join(modules)}")
    module = modules[cfg.learner.name]
    if cfg.robot.name != module.ROBOT:
        fail(f"learner={cfg.learner.name} trains robot={module.ROBOT}, not robot={cfg.robot.name}")
    try:
        folder = new_run_dir("train", out, cfg.key())
    except ResultsError as exc:
        fail(str(exc))
    (folder / "config.yaml").write_text(cfg.to_yaml())
    progress = Progress(TextColumn(f"[bold]{cfg.learner.name}"), BarColumn(), MofNCompleteColumn(),
                        TextColumn("{task.fields[last]}"), TimeRemainingColumn(), console=console)
    with progress, CsvLog(folder) as log:
        task = progress.add_task("train", total=cfg.learner.episodes, last="")

        def on_row(table: str, row: dict) -> None:
            if table == "learning_curve":
                shown = ", ".join(f"{k}={row[k]:.3g}" for k in ("mean_reward", "return",
                                                               "distance_m", "steps_walked")
                                  if k in row)
                progress.update(task, completed=row["episode"], last=shown)

        log.listeners.append(on_row)
        summary = module.train(cfg, folder, log)
    (folder / "summary.json").write_text(json.dumps(summary, indent=2, default=float) + "\n")
    figures = draw_learner(folder)
    table = Table(title=f"train {cfg.learner.name} on {cfg.robot.name}", header_style="bold")
    table.add_column("result")
    table.add_column("value", justify="right")
    for key, value in summary.items():
        if isinstance(value, (int, float, str, bool)):
            table.add_row(key, _fmt(value))
    console.print(table)
    console.print(f"results: {folder}  (figures: {', '.join(p.name for p in figures)})")


def main() -> None:
    app()


if __name__ == "__main__":
    main()
