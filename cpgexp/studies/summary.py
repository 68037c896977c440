"""Summary statistics of a study's trials: per grid point, and PM against PR per scenario."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd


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


def _numbers(values: pd.Series) -> np.ndarray:
    v = pd.to_numeric(values, errors="coerce").to_numpy(dtype=float)
    return v[np.isfinite(v)]


T_RESOLUTION_S = 1e-6  # T is a whole number of control updates: coarser than this by far
FORWARD_RESOLUTION_M = 1e-3


def replicate_diversity(group: pd.DataFrame) -> dict:
    """How independent a group's trials are: distinct T among its successes (T is a whole
    number of control updates, so distinct values differ by at least one update), their
    range, the coefficient of variation of the forward distance over all finished trials,
    and the number of distinct outcomes (status, success, T and forward distance to 1 mm)."""
    success = _truthy(group["success"])
    t = _numbers(group.loc[success, "convergence_time_s"])
    t_steps = np.unique(np.round(t / T_RESOLUTION_S))
    finished = group[group["status"].isin(["ok", "fell"])]
    forward = _numbers(finished["forward_m"]) if "forward_m" in group else np.zeros(0)
    mean = forward.mean() if len(forward) else math.nan
    cv = forward.std(ddof=1) / abs(mean) if len(forward) > 1 and mean != 0 else math.nan
    time_s = pd.to_numeric(group["convergence_time_s"], errors="coerce")
    moved = pd.to_numeric(group.get("forward_m", pd.Series(math.nan, group.index)), errors="coerce")
    outcomes = pd.DataFrame({"status": group["status"].astype(str), "success": success,
                             "T": (time_s / T_RESOLUTION_S).round(),
                             "forward": (moved / FORWARD_RESOLUTION_M).round()})
    return {"n_distinct_T": len(t_steps), "T_min": float(t.min()) if len(t) else math.nan,
            "T_max": float(t.max()) if len(t) else math.nan, "forward_cv": cv,
            "n_outcomes": len(outcomes.drop_duplicates())}


def _per_group(trials: pd.DataFrame, swept: list[str]) -> pd.DataFrame:
    """Per grid point: n, success and sustained rates, mean/std/median of T, φ^s, COT and
    speed, each over the trials it is defined on (metric_rows), and replicate diversity."""
    groups = GROUP_COLUMNS + [k for k in swept if k not in GROUP_COLUMNS]
    rows = []
    if "trial_key" in trials:  # sums in a fixed order: a byte-stable summary
        trials = trials.sort_values("trial_key")
    for key, group in trials.groupby(groups, dropna=False, sort=True):
        success = _truthy(group["success"])
        row = dict(zip(groups, key if isinstance(key, tuple) else (key,)))
        row.update({"n": len(group), "n_success": int(success.sum()),
                    "success_rate": float(success.mean()),
                    **({"n_sustained": int(_truthy(group["sustained"]).sum())}
                       if "sustained" in group else {}),
                    "n_converged": int(_truthy(group["converged"]).sum()),
                    "n_fell": int((group["status"] == "fell").sum()),
                    "n_error": int(group["status"].isin(["error", "diverged"]).sum())})
        for metric, prefix in (("convergence_time_s", "T"), ("phase_deviation", "phase_deviation"),
                               ("cot", "cot"), ("speed_mps", "speed")):
            row.update(_stats(metric_rows(group, metric)[metric], prefix))
        row.update(replicate_diversity(group))
        # how far every finished trial ended from the target gait: informative when none succeed
        row.update(_stats(group["target_distance_rad"], "target_distance"))
        if "gait_load" in group:  # the load-phase gait, independent of the CPG metric
            row["n_load_trot"] = int((group["gait_load"] == "trot").sum())
            row.update(_stats(group["load_coherence"], "load_coherence"))
            row.update(_stats(group["orbit_offset_max"], "orbit_offset"))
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


def summary_table(trials: pd.DataFrame, swept: list[str]) -> pd.DataFrame:
    """summary.csv: per-group statistics, with the scenario's PM-vs-PR tests beside each
    group when the study has both mechanisms."""
    summary = _per_group(trials, swept)
    if {"pm", "pr"} <= set(trials["feedback"]):
        tests = pm_vs_pr_tests(trials)
        if not tests.empty:
            summary = summary.merge(tests.add_prefix("mw_").rename(columns={"mw_scenario": "scenario"}),
                                    on="scenario", how="left")
    return summary
