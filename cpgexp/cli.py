"""cpgexp command line: the only module that prints.

Every command takes Hydra-style overrides as trailing arguments, e.g.
`cpgexp run feedback=pr feedback.threshold=0.64 scenario=load seed=3`.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console
from rich.table import Table

from cpgexp.config import ConfigError, ExperimentConfig, compose, resolve_path
from cpgexp.results import ResultsError, TrialTable, columns_for, git_commit, new_run_dir

app = typer.Typer(add_completion=False, no_args_is_help=True, pretty_exceptions_enable=False,
                  help="Reproducible CPG + sensory-feedback locomotion experiments in PyBullet.")
console = Console()
errors = Console(stderr=True)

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
    urdf = getattr(cfg.robot, "urdf", None)
    if urdf is not None and not resolve_path(urdf).is_file():
        fail(f"robot.urdf={urdf!r}: file not found ({resolve_path(urdf)})")
    return cfg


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
) -> None:
    """Run one trial, print its metrics and write trials.csv + config.yaml."""
    from cpgexp.trial import run_trial

    overrides = list(overrides or [])
    if quick:
        overrides = ["sim.duration_s=5", "sim.hold_updates=60"] + overrides
    cfg = load_config(overrides)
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


def _not_built(name: str, issue: int) -> None:
    fail(f"`cpgexp {name}` is not built yet (issue {issue})")


@app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
def sweep(ctx: typer.Context) -> None:
    """A grid of trials from comma lists / range() in the overrides (not built yet)."""
    _not_built("sweep", 4)


@app.command("compare-pm-pr", context_settings={"allow_extra_args": True,
                                                "ignore_unknown_options": True})
def compare_pm_pr(ctx: typer.Context) -> None:
    """The paper's PM-vs-PR study over S1-S4 (not built yet)."""
    _not_built("compare-pm-pr", 4)


@app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
def train(ctx: typer.Context) -> None:
    """Learning: looper CPG-actor-critic, biped NN actor-critic (not built yet)."""
    _not_built("train", 6)


def main() -> None:
    app()


if __name__ == "__main__":
    main()
