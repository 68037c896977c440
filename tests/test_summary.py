"""Replicate diversity per summary group, on synthetic rows whose answers are known."""

import math

import pandas as pd
import pytest

from cpgexp.studies.summary import replicate_diversity, summary_table


def rows(times, forwards, success, status=None):
    n = len(times)
    return pd.DataFrame({"feedback": "pr", "feedback_param": 0.64, "scenario": "normal",
                         "status": status or ["ok"] * n, "success": success,
                         "converged": [not math.isnan(t) for t in times],
                         "sustained": success, "convergence_time_s": times,
                         "forward_m": forwards, "phase_deviation": 2.0, "cot": 1.0,
                         "speed_mps": 0.05, "target_distance_rad": 0.5,
                         "trial_key": [f"{k:012x}" for k in range(n)]})


def test_copies_are_one_outcome_and_spread_trials_are_many():
    same = replicate_diversity(rows([1.0] * 4, [0.5] * 4, [True] * 4))
    assert same["n_distinct_T"] == 1 and same["n_outcomes"] == 1 and same["forward_cv"] == 0.0
    t = [1.0, 1 + 1 / 60, 2.0, 2.0, float("nan")]
    spread = replicate_diversity(rows(t, [1.0, 2.0, 3.0, 3.0, 2.0], [True] * 4 + [False]))
    assert spread["n_distinct_T"] == 3 and (spread["T_min"], spread["T_max"]) == (1.0, 2.0)
    assert spread["forward_cv"] == pytest.approx(pd.Series([1.0, 2, 3, 3, 2]).std() / 2.2)
    assert spread["n_outcomes"] == 4  # the two (T = 2 s, 3 m) trials are one outcome


def test_only_successes_count_for_T_and_errors_not_for_the_cv():
    d = replicate_diversity(rows([1.0, 3.0, 5.0], [1.0, 1.0, float("nan")], [True, False, False],
                                 status=["ok", "fell", "error"]))
    assert d["n_distinct_T"] == 1 and d["T_max"] == 1.0 and d["forward_cv"] == 0.0


def test_the_summary_carries_the_diversity_columns():
    table = summary_table(rows([1.0, 2.0], [1.0, 2.0], [True, True]), [])
    assert {"n_sustained", "n_distinct_T", "T_min", "T_max", "forward_cv", "n_outcomes"} <= set(table)
