"""Studies: grids of trials from override sweeps, resumable, summarised per grid point.

A grid comes from Hydra's override grammar: `feedback.gain=0,0.12,0.36` or
`feedback.threshold=range(0,1.5,0.1)` are sweeps; every combination of sweeps x N seeds
is one trial, identified by its trial_key (the hash of its full config).
"""

from __future__ import annotations

import csv
import itertools
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from cpgexp.config import ConfigError, compose, config_key, from_dict


@dataclass
class TrialSpec:
    """Everything a worker needs to run one trial: picklable, simulator-free."""

    config: dict
    study: str
    swept: dict[str, str] = field(default_factory=dict)
    commit: str = ""

    def as_dict(self) -> dict:
        return {"config": self.config, "study": self.study, "swept": self.swept,
                "commit": self.commit}


def parse_grid(overrides: list[str]) -> tuple[list[str], list[str], list[list[str]]]:
    """Split overrides into fixed ones and sweeps: (fixed, swept_keys, values per key)."""
    from hydra.core.override_parser.overrides_parser import OverridesParser
    from hydra.errors import HydraException

    parser = OverridesParser.create()
    fixed, keys, values = [], [], []
    for text in overrides:
        try:
            override = parser.parse_override(text)
        except HydraException as exc:
            raise ConfigError(f"malformed override {text!r}: {' '.join(str(exc).split())}") from None
        if override.is_sweep_override():
            if override.is_discrete_sweep() is False and not override.is_range_sweep():
                raise ConfigError(f"{text!r}: only comma lists and range() sweeps are supported")
            try:
                options = list(override.sweep_string_iterator())
            except HydraException as exc:
                raise ConfigError(f"{text!r}: {exc}") from None
            if not options:
                raise ConfigError(f"{text!r}: the sweep is empty (check range(start,stop,step))")
            if override.is_range_sweep():  # float steps: 0.24000000000000002 -> 0.24
                options = [o if "." not in o else repr(round(float(o), 10)) for o in options]
            keys.append(override.get_key_element())
            values.append(options)
        else:
            fixed.append(text)
    return fixed, keys, values


def build_specs(overrides: list[str], trials: int, study: str, commit: str = "") -> tuple[list[TrialSpec], list[str]]:
    """Every (grid point, seed) of a study as a validated TrialSpec, plus the swept keys."""
    if trials < 1:
        raise ConfigError(f"--trials {trials}: must be at least 1")
    fixed, keys, values = parse_grid(overrides)
    specs: list[TrialSpec] = []
    for point in itertools.product(*values):  # no sweeps: one empty point
        swept = dict(zip(keys, point))
        base = compose(fixed + [f"{k}={v}" for k, v in swept.items()]).to_dict()
        for i in range(trials):  # seeds base.seed, base.seed+1, ...: only the seed differs
            specs.append(TrialSpec({**base, "seed": base["seed"] + i}, study, swept, commit))
    return specs, keys


def trial_key(spec: TrialSpec) -> str:
    return config_key(spec.config)


def run_spec(spec: dict) -> dict:
    """Worker entry point: one trial, one row (plus its swept parameter columns)."""
    from cpgexp.quadruped.trial import run_trial

    cfg = from_dict(spec["config"])
    row, _ = run_trial(cfg, study=spec["study"], commit=spec["commit"])
    row.update(spec["swept"])
    return row


def done_keys(trials_csv: Path) -> set[str]:
    """Trial keys already in a table: a resumed study runs only the others."""
    from cpgexp.results import drop_partial_last_line

    if not trials_csv.exists():
        return set()
    drop_partial_last_line(trials_csv)
    with trials_csv.open(newline="") as f:
        return {row["trial_key"] for row in csv.DictReader(f) if row.get("trial_key")}


def _stats(values: pd.Series, prefix: str) -> dict:
    v = pd.to_numeric(values, errors="coerce").dropna()
    v = v[np.isfinite(v)]
    return {f"{prefix}_mean": v.mean() if len(v) else math.nan,
            f"{prefix}_std": v.std(ddof=1) if len(v) > 1 else math.nan,
            f"{prefix}_median": v.median() if len(v) else math.nan}


GROUP_COLUMNS = ["feedback", "feedback_param", "scenario"]


def _truthy(values: pd.Series) -> pd.Series:
    return values.astype(str).str.lower() == "true"


def metric_rows(trials: pd.DataFrame, metric: str) -> pd.DataFrame:
    """The trials a metric is defined on: T and φ^s on converged trials (eq. 15-16 need the
    crossing), COT and speed on every trial that ran to the end upright (status ok)."""
    if metric in ("convergence_time_s", "phase_deviation"):
        return trials[_truthy(trials["converged"]) & (trials["status"] == "ok")]
    return trials[trials["status"] == "ok"]


def summarise(trials: pd.DataFrame, swept: list[str]) -> pd.DataFrame:
    """Per grid point: n, success rate, and mean/std/median of T, φ^s, COT and speed, each
    over the trials it is defined on (metric_rows)."""
    groups = GROUP_COLUMNS + [k for k in swept if k not in GROUP_COLUMNS]
    rows = []
    for key, group in trials.groupby(groups, dropna=False, sort=True):
        success = _truthy(group["success"])
        row = dict(zip(groups, key if isinstance(key, tuple) else (key,)))
        row.update({"n": len(group), "n_success": int(success.sum()),
                    "success_rate": float(success.mean()),
                    "n_converged": int(_truthy(group["converged"]).sum()),
                    "n_fell": int((group["status"] == "fell").sum()),
                    "n_error": int(group["status"].isin(["error", "diverged"]).sum())})
        for metric, prefix in (("convergence_time_s", "T"), ("phase_deviation", "phase_deviation"),
                               ("cot", "cot"), ("speed_mps", "speed")):
            row.update(_stats(metric_rows(group, metric)[metric], prefix))
        # how far every finished trial ended from the target gait: informative when none succeed
        row.update(_stats(group["target_distance_rad"], "target_distance"))
        rows.append(row)
    return pd.DataFrame(rows)


TESTED_METRICS = ("convergence_time_s", "phase_deviation", "cot")


def pm_vs_pr_tests(trials: pd.DataFrame) -> pd.DataFrame:
    """Per scenario, a two-sided Mann-Whitney U test of PM against PR for T, φ^s and COT,
    each over the trials it is defined on (metric_rows); n of each side and p are reported
    (NaN below 2 per side)."""
    from scipy.stats import mannwhitneyu

    rows = []
    for scenario, group in trials.groupby("scenario", sort=False):
        row: dict = {"scenario": scenario}
        for metric in TESTED_METRICS:
            defined = metric_rows(group, metric)
            pm = pd.to_numeric(defined.loc[defined["feedback"] == "pm", metric], errors="coerce").dropna()
            pr = pd.to_numeric(defined.loc[defined["feedback"] == "pr", metric], errors="coerce").dropna()
            enough = len(pm) >= 2 and len(pr) >= 2
            result = mannwhitneyu(pm, pr, alternative="two-sided") if enough else None
            row.update({f"{metric}_n_pm": len(pm), f"{metric}_n_pr": len(pr),
                        f"{metric}_u": result.statistic if result else math.nan,
                        f"{metric}_p": result.pvalue if result else math.nan})
        rows.append(row)
    return pd.DataFrame(rows)


def study_summary(trials: pd.DataFrame, swept: list[str]) -> pd.DataFrame:
    """summary.csv: per-group statistics, with the scenario's PM-vs-PR tests beside each
    group when the study has both mechanisms."""
    summary = summarise(trials, swept)
    if {"pm", "pr"} <= set(trials["feedback"]):
        tests = pm_vs_pr_tests(trials)
        if not tests.empty:
            summary = summary.merge(tests.add_prefix("mw_").rename(columns={"mw_scenario": "scenario"}),
                                    on="scenario", how="left")
    return summary
