"""The statistics behind a claim's verdict, on plain arrays (cpgexp.paper.claims picks the rows).

Every test returns a `Test`: the one-sided p of the claim, the one-sided p of its opposite,
an effect size with a bootstrap CI and the n it rests on. Claims that name several pairs or
groups ("each of S2-S4 faster than S1", "S3 is the fastest of the four") are
intersection-union tests: the claim's p is the largest of its parts (every part must hold),
the opposite's p the smallest (one part significantly the other way contradicts it).
Pure numpy and scipy: no pandas, no simulator.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy import stats

CI_LEVEL = 0.95


@dataclass
class Test:
    """One claim's numbers. `effect` is in the metric's units (or a rate, or ρ)."""

    p: float                       # one-sided p of the claim (1.0: nothing supports it)
    p_opposite: float              # one-sided p of the opposite
    effect_name: str
    effect: float
    ci: tuple[float, float]
    n: str                         # the replicates, e.g. "15 vs 15" or "5 seeds"
    detail: str = ""


def _p(value: float) -> float:
    """A p-value, with undefined (all ties, zero variance) read as 'no evidence'."""
    return 1.0 if value is None or not np.isfinite(value) else float(value)


def bootstrap_ci(samples: tuple[np.ndarray, ...], statistic: Callable, resamples: int,
                 seed: int, paired: bool = False, vectorized: bool = True) -> tuple[float, float]:
    """Percentile bootstrap CI (scipy.stats.bootstrap): percentile, not BCa, because tied or
    constant samples (identical trials) make BCa undefined. resamples = 0: no CI.
    `statistic(*samples, axis=-1)` unless vectorized is False."""
    if resamples <= 0 or any(len(s) < 2 for s in samples):
        return (math.nan, math.nan)
    if all(np.ptp(s) == 0 for s in samples):
        value = float(statistic(*samples, axis=-1) if vectorized else statistic(*samples))
        return (value, value)
    result = stats.bootstrap(samples, statistic, n_resamples=resamples, paired=paired,
                             vectorized=vectorized, method="percentile",
                             confidence_level=CI_LEVEL, random_state=np.random.default_rng(seed))
    return (float(result.confidence_interval.low), float(result.confidence_interval.high))


def _mean_difference(a: np.ndarray, b: np.ndarray, axis: int = -1) -> np.ndarray:
    return np.mean(a, axis=axis) - np.mean(b, axis=axis)


def compare(pairs: list[tuple[np.ndarray, np.ndarray]], direction: str, resamples: int,
            seed: int) -> Test:
    """Each pair's A less (greater) than its B: one-sided Mann-Whitney U per pair.
    Effect: mean(A) - mean(B) of the weakest pair, with its bootstrap CI."""
    other = "greater" if direction == "less" else "less"
    parts = []
    for a, b in pairs:
        p = _p(stats.mannwhitneyu(a, b, alternative=direction).pvalue)
        q = _p(stats.mannwhitneyu(a, b, alternative=other).pvalue)
        parts.append((p, q, a, b))
    p, _, a, b = max(parts, key=lambda part: part[0])
    return Test(p, min(q for _, q, _, _ in parts), "mean A − B", float(_mean_difference(a, b)),
                bootstrap_ci((a, b), _mean_difference, resamples, seed), f"{len(a)} vs {len(b)}")


def _std(x: np.ndarray, axis: int = -1) -> np.ndarray:
    return np.std(x, axis=axis, ddof=1)


STATISTICS: dict[str, Callable[..., np.ndarray]] = {"mean": np.mean, "median": np.median,
                                                    "std": _std}


def _one_sample(values: np.ndarray, bound: float, alternative: str, stat: str) -> float:
    """One-sided p that the mean (t-test) or the median (exact sign test) lies on the
    `alternative` side of bound. Missing values arrive as ±inf on the claim's wrong side:
    the sign test counts them against the claim (and for its opposite); a mean with one
    has no test (p = 1)."""
    if stat == "median":  # exact sign test; ties with the bound carry no sign
        wins = np.sum(values < bound) if alternative == "less" else np.sum(values > bound)
        trials = int(np.sum(values != bound))
        return float(stats.binomtest(int(wins), trials, 0.5, alternative="greater").pvalue
                     ) if trials else 1.0
    if not np.isfinite(values).all():
        return 1.0
    if np.ptp(values) == 0:  # identical replicates: only the side of the bound is known
        side = values[0] < bound if alternative == "less" else values[0] > bound
        return 0.0 if side else 1.0
    return _p(stats.ttest_1samp(values, bound, alternative=alternative).pvalue)


def value(values: np.ndarray, low: float | None, high: float | None, stat: str,
          resamples: int, seed: int) -> Test:
    """The mean (median) lies in [low, high] (either end may be open): one one-sided test per
    stated end, the claim's p the larger (both ends must hold: an equivalence test for
    'about 6 s'), the opposite's the smaller (outside either end contradicts). A missing
    value (NaN: a None plateau, a seed that never walked) is a failure, never dropped: it
    sits beyond the claim's bound."""
    filled = np.where(np.isnan(values), np.inf if high is not None else -np.inf, values)
    ends = [(b, side) for b, side in ((low, "greater"), (high, "less")) if b is not None]
    flip = {"greater": "less", "less": "greater"}
    p = max(_one_sample(filled, b, side, stat) for b, side in ends)
    q = min(_one_sample(filled, b, flip[side], stat) for b, side in ends)
    effect = float(STATISTICS[stat](filled, axis=-1)) if len(filled) else math.nan
    ci = (bootstrap_ci((filled,), STATISTICS[stat], resamples, seed)
          if np.isfinite(filled).all() else (math.nan, math.nan))
    missing = int(np.isnan(values).sum())
    return Test(p, q, stat, effect, ci, f"{len(values)}",
                f"{missing} missing, counted as failures" if missing else "")


def rate(groups: dict[str, tuple[int, int]], claimed: float, null: float, at_least: bool) -> Test:
    """Every group's share of events at least (at most) `claimed`: exact binomial tests.
    Reproduced needs each share significantly beyond `null` (the rate the claim must beat);
    contradicted needs one share significantly short of `claimed` (for 100 % or 0 %, one
    failure does it). Effect: the weakest group's share with its exact (Clopper-Pearson)
    CI — the bootstrap of a share of 15/15 is degenerate."""
    side, other = ("greater", "less") if at_least else ("less", "greater")
    parts = {name: (stats.binomtest(k, n, null, alternative=side).pvalue,
                    stats.binomtest(k, n, claimed, alternative=other).pvalue, k, n)
             for name, (k, n) in groups.items()}
    weakest = max(parts, key=lambda g: (parts[g][0], -parts[g][2] / parts[g][3] if at_least
                                        else parts[g][2] / parts[g][3]))
    p, _, k, n = parts[weakest]
    ci = stats.binomtest(k, n, 0.5).proportion_ci(CI_LEVEL, method="exact")
    total = sum(n for _, _, _, n in parts.values())
    return Test(float(p), float(min(q for _, q, _, _ in parts.values())),
                f"share at {weakest}" if len(groups) > 1 else "share", k / n,
                (float(ci.low), float(ci.high)),
                f"{total} ({len(groups)} groups)" if len(groups) > 1 else f"{n}")


def _spread(x: np.ndarray) -> np.ndarray:
    return np.abs(x - np.median(x))


def extreme(named: np.ndarray, others: dict[str, np.ndarray], stat: str, smallest: bool,
            resamples: int, seed: int) -> Test:
    """The named group's statistic is the smallest (largest) of all: against each other
    group, a one-sided Mann-Whitney U (mean, median) or a one-sided Brown-Forsythe test
    (std: Welch's t on absolute deviations from the median). Effect: named minus the
    closest competitor's statistic, with its bootstrap CI."""
    direction, opposite = ("less", "greater") if smallest else ("greater", "less")
    measure = STATISTICS[stat]
    parts = []
    for name, values in others.items():
        if stat == "std":
            x, y = _spread(named), _spread(values)
            if np.ptp(np.concatenate([x, y])) == 0:
                p = q = 1.0
            else:
                p = _p(stats.ttest_ind(x, y, equal_var=False, alternative=direction).pvalue)
                q = _p(stats.ttest_ind(x, y, equal_var=False, alternative=opposite).pvalue)
        else:
            p = _p(stats.mannwhitneyu(named, values, alternative=direction).pvalue)
            q = _p(stats.mannwhitneyu(named, values, alternative=opposite).pvalue)
        parts.append((p, q, name, values))
    closest = (min if smallest else max)(parts, key=lambda part: measure(part[3], axis=-1))
    rival = closest[3]

    def difference(a: np.ndarray, b: np.ndarray, axis: int = -1) -> np.ndarray:
        return measure(a, axis=axis) - measure(b, axis=axis)

    return Test(max(p for p, *_ in parts), min(q for _, q, *_ in parts),
                f"{stat} − {stat} at {closest[2]}", float(difference(named, rival)),
                bootstrap_ci((named, rival), difference, resamples, seed),
                f"{len(named)} vs {len(parts)} groups of {min(len(v) for v in others.values())}+")


def _rho(x: np.ndarray, y: np.ndarray) -> float:
    return float(stats.spearmanr(x, y).statistic)


def correlation(x: np.ndarray, y: np.ndarray, direction: str, resamples: int, seed: int) -> Test:
    """Spearman's ρ, one-sided (less: negative, greater: positive); CI: paired bootstrap."""
    opposite = "greater" if direction == "less" else "less"
    if np.ptp(x) == 0 or np.ptp(y) == 0:
        return Test(1.0, 1.0, "Spearman ρ", math.nan, (math.nan, math.nan), f"{len(x)}")
    p = _p(stats.spearmanr(x, y, alternative=direction).pvalue)
    q = _p(stats.spearmanr(x, y, alternative=opposite).pvalue)
    return Test(p, q, "Spearman ρ", _rho(x, y),
                bootstrap_ci((x, y), _rho, resamples, seed, paired=True, vectorized=False),
                f"{len(x)}")


def adjust(p: list[float]) -> list[float]:
    """Benjamini-Hochberg adjusted p over a paper's family (scipy.stats.false_discovery_control)."""
    if not p:
        return []
    return [float(v) for v in stats.false_discovery_control(np.asarray(p, dtype=float))]
