"""A paper's claims as data (conf/paper/*.yaml) and the tests that judge them on our tables.

The claims file is the only place a claim, its number and its threshold live: this module
knows test *kinds* (a median comparison, a value in a range, a rate threshold, which group
is extreme, a correlation), never a paper's numbers or a robot's settings. So editing a
threshold in the file changes a verdict on `cpgexp report DIR` without re-simulating.
Pure pandas and scipy: no simulator.

Verdicts: `reproduced` (the test holds), `contradicted` (it does not; the reason says how),
`untestable` (too few trials where the claim is defined, or a table or column is missing).
"""

from __future__ import annotations

import glob
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from omegaconf import OmegaConf

from cpgexp.results import TEXT_COLUMNS
from cpgexp.schema import ConfigError

TESTS = ("compare", "value", "rate", "extreme", "correlation")
TRIAL_SETS = ("success", "defined", "all")
STATS = ("mean", "median", "std", "min", "max")
DIRECTIONS = ("less", "greater")
VERDICTS = ("reproduced", "contradicted", "untestable")
CONVERGED_ONLY = ("convergence_time_s", "phase_deviation")  # eq. 15-16 need the crossing


class ClaimsError(ConfigError):
    """A claims file that cannot be used; the message names the claim and the bad value."""


@dataclass
class Claim:
    """One claim of a paper and how our tables test it (fields: see conf/paper/pm_pr.yaml)."""

    id: str
    figure: str
    claim: str
    paper: str
    test: str
    table: str
    metric: Any = None                 # a column, or {cv: [columns]} (spread across columns)
    select: dict = field(default_factory=dict)
    a: dict = field(default_factory=dict)      # compare: group A (claimed less/greater than B)
    b: dict = field(default_factory=dict)
    direction: str = "less"
    stat: str = "mean"
    low: float | None = None
    high: float | None = None
    per: str | None = None             # rate/extreme: the column that makes the groups
    min_rate: float | None = None
    max_rate: float | None = None
    expect: Any = None                 # extreme: the group the paper names
    extreme: str = "min"
    column: str = "success"            # rate: the boolean column counted
    other: str | None = None           # correlation: the second column
    trials: str = "success"
    n: int = 5
    alpha: float = 0.05
    note: str = ""


@dataclass
class ClaimsFile:
    paper: str
    title: str
    kind: str                          # studies (quadruped) | training (learners)
    runs: dict
    tables: dict
    claims: list[Claim]
    figures: list[dict]
    quick: dict
    paper_values: dict
    beside: list[dict]
    path: Path


def _fail(where: str, message: str) -> None:
    raise ClaimsError(f"{where}: {message}")


def load_claims(path: Path) -> ClaimsFile:
    """Read and check a claims file; any problem is one ClaimsError line naming it."""
    path = Path(path)
    if not path.is_file():
        _fail(str(path), "claims file not found")
    try:
        raw = OmegaConf.to_container(OmegaConf.load(path), resolve=True)
    except Exception as exc:  # not YAML
        _fail(str(path), f"not a claims file ({' '.join(str(exc).split())})")
    if not isinstance(raw, dict):
        _fail(str(path), "not a mapping")
    for key in ("paper", "title", "kind", "runs", "tables", "claims"):
        if key not in raw:
            _fail(str(path), f"missing key {key!r}")
    top = {"paper", "title", "kind", "runs", "tables", "claims", "defaults", "figures", "quick",
           "paper_values", "beside"}
    if set(raw) - top:
        _fail(str(path), f"unknown key(s) {sorted(set(raw) - top)}; valid: {', '.join(sorted(top))}")
    if raw["kind"] not in ("studies", "training"):
        _fail(str(path), f"kind={raw['kind']!r} is unknown; valid: studies, training")
    defaults = raw.get("defaults", {}) or {}
    known = set(Claim.__dataclass_fields__)
    claims, seen = [], set()
    for index, entry in enumerate(raw["claims"]):
        where = f"{path.name} claim {entry.get('id', index) if isinstance(entry, dict) else index}"
        if not isinstance(entry, dict):
            _fail(where, "each claim is a mapping")
        merged = {**defaults, **entry}
        unknown = sorted(set(merged) - known)
        if unknown:
            _fail(where, f"unknown key(s) {unknown}; valid: {', '.join(sorted(known))}")
        missing = [k for k in ("id", "figure", "claim", "paper", "test", "table") if k not in merged]
        if missing:
            _fail(where, f"missing {missing}")
        claim = Claim(**merged)
        _check_claim(claim, where, raw["tables"])
        if claim.id in seen:
            _fail(where, f"id {claim.id!r} is used twice")
        seen.add(claim.id)
        claims.append(claim)
    return ClaimsFile(raw["paper"], raw["title"], raw["kind"], raw["runs"], raw["tables"], claims,
                      list(raw.get("figures", []) or []), dict(raw.get("quick", {}) or {}),
                      dict(raw.get("paper_values", {}) or {}), list(raw.get("beside", []) or []),
                      path)


def _check_claim(c: Claim, where: str, tables: dict) -> None:
    def choice(name: str, valid: tuple) -> None:
        if getattr(c, name) not in valid:
            _fail(where, f"{name}={getattr(c, name)!r} is unknown; valid: {', '.join(valid)}")

    choice("test", TESTS)
    choice("trials", TRIAL_SETS)
    choice("direction", DIRECTIONS)
    choice("stat", STATS)
    choice("extreme", ("min", "max"))
    if c.table not in tables:
        _fail(where, f"table={c.table!r} is unknown; valid: {', '.join(tables)}")
    if not isinstance(c.n, int) or c.n < 1:
        _fail(where, f"n={c.n!r} must be an integer >= 1")
    if not (isinstance(c.alpha, (int, float)) and 0 < c.alpha < 1):
        _fail(where, f"alpha={c.alpha!r} must lie in (0, 1)")
    for name in ("select", "a", "b"):
        if not isinstance(getattr(c, name), dict):
            _fail(where, f"{name} must be a mapping of column: value")
    needs = {"compare": ("metric", "a", "b"), "value": ("metric",), "rate": (),
             "extreme": ("metric", "per", "expect"), "correlation": ("metric", "other")}
    for name in needs[c.test]:
        if getattr(c, name) in (None, {}, ""):
            _fail(where, f"test={c.test} needs {name}")
    if c.test == "value" and c.low is None and c.high is None:
        _fail(where, "test=value needs low and/or high")
    if c.test == "rate" and c.min_rate is None and c.max_rate is None:
        _fail(where, "test=rate needs min_rate and/or max_rate")
    for name in ("min_rate", "max_rate"):
        value = getattr(c, name)
        if value is not None and not 0 <= value <= 1:
            _fail(where, f"{name}={value!r} must lie in [0, 1]")
    if isinstance(c.metric, dict) and set(c.metric) != {"cv"}:
        _fail(where, f"metric={c.metric!r}: a mapping metric must be {{cv: [columns]}}")


# --------------------------------------------------------------------------- tables
def read_tables(folder: Path, spec: dict) -> dict[str, pd.DataFrame]:
    """Each named table of a run folder: a CSV, or every file a glob finds concatenated (a
    `run` column names the folder it came from; a JSON file becomes one flattened row)."""
    tables = {}
    for name, pattern in spec.items():
        parts = []
        for file in sorted(glob.glob(str(Path(folder) / pattern))):
            file = Path(file)
            frame = (pd.DataFrame([_flatten(json.loads(file.read_text()))]) if file.suffix == ".json"
                     else _read_csv(file))
            if frame is not None:
                parts.append(frame.assign(run=file.parent.name))
        tables[name] = pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()
    return tables


def _read_csv(file: Path) -> pd.DataFrame | None:
    try:
        return pd.read_csv(file, dtype=dict.fromkeys(TEXT_COLUMNS, str))  # a commit 596900: text
    except pd.errors.EmptyDataError:
        return None


def _flatten(data: dict, prefix: str = "") -> dict:
    """{'theta': [1, 2]} -> {'theta_1': 1, 'theta_2': 2}; nested dicts joined with '.'."""
    out: dict = {}
    for key, value in data.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(_flatten(value, f"{name}."))
        elif isinstance(value, list) and all(not isinstance(v, (list, dict)) for v in value):
            out.update({f"{name}_{i + 1}": v for i, v in enumerate(value)})
        elif not isinstance(value, list):
            out[name] = value
    return out


def truthy(values: pd.Series) -> pd.Series:
    return values.astype(str).str.lower().isin(("true", "1", "1.0"))


def _matches(values: pd.Series, wanted: Any) -> pd.Series:
    """A selector: a value, a list of values, {between: [a, b]} or {outside: [a, b]}."""
    if isinstance(wanted, dict):
        (kind, (low, high)), = wanted.items()
        numbers = pd.to_numeric(values, errors="coerce")
        inside = (numbers >= low - 1e-9) & (numbers <= high + 1e-9)
        return inside if kind == "between" else numbers.notna() & ~inside
    options = wanted if isinstance(wanted, list) else [wanted]
    numbers = pd.to_numeric(values, errors="coerce")
    hit = pd.Series(False, index=values.index)
    for option in options:
        if isinstance(option, (int, float)) and not isinstance(option, bool):
            hit |= (numbers - option).abs() < 1e-9
        else:
            hit |= values.astype(str) == str(option)
    return hit


def select(table: pd.DataFrame, selector: dict) -> pd.DataFrame:
    for column, wanted in selector.items():
        if column not in table:
            raise KeyError(column)
        table = table[_matches(table[column], wanted)]
    return table


def trial_set(table: pd.DataFrame, which: str, metric: str | None) -> pd.DataFrame:
    """success: trials that formed a gait (the authors kept only those in Fig. 7-9);
    defined: trials the metric is defined on (T, φ^s need convergence; all need status ok)."""
    if which == "all" or table.empty:
        return table
    if which == "success":
        return table[truthy(table["success"])]
    ok = table[table["status"] == "ok"] if "status" in table else table
    if metric in CONVERGED_ONLY and "converged" in ok:
        ok = ok[truthy(ok["converged"])]
    return ok


def metric_values(table: pd.DataFrame, metric: Any) -> pd.Series:
    if isinstance(metric, dict):  # spread across columns, e.g. per-leg GRFs
        columns = metric["cv"]
        missing = [c for c in columns if c not in table]
        if missing:
            raise KeyError(missing[0])
        values = table[columns].apply(pd.to_numeric, errors="coerce")
        return (values.std(axis=1, ddof=0) / values.mean(axis=1)).dropna()
    if metric not in table:
        raise KeyError(metric)
    values = pd.to_numeric(table[metric], errors="coerce")
    return values[np.isfinite(values)]


def metric_name(metric: Any) -> str:
    return f"cv({', '.join(metric['cv'])})" if isinstance(metric, dict) else str(metric)


# --------------------------------------------------------------------------- verdicts
@dataclass
class Result:
    claim: Claim
    verdict: str
    ours: str
    statistic: str = "—"
    p: float = math.nan
    reason: str = ""


def describe(values: pd.Series) -> str:
    """median [IQR], n: how every 'ours' cell reads."""
    if len(values) == 0:
        return "n = 0"
    q1, med, q3 = np.percentile(values, [25, 50, 75])
    return f"{med:.3g} [{q1:.3g}, {q3:.3g}], n = {len(values)}"


def _stat(values: pd.Series, stat: str) -> float:
    if stat == "std":
        return float(values.std(ddof=1)) if len(values) > 1 else math.nan
    return float(getattr(values, stat)())


def _label(selector: dict) -> str:
    return ", ".join(f"{k}={v}" for k, v in selector.items()) or "all"


def evaluate(claim: Claim, tables: dict[str, pd.DataFrame]) -> Result:
    """One claim against our tables."""
    table = tables.get(claim.table)
    if table is None or table.empty:
        return Result(claim, "untestable", "no rows", reason=f"table {claim.table!r} is empty")
    try:
        return TEST_FUNCTIONS[claim.test](claim, table)
    except KeyError as exc:
        return Result(claim, "untestable", "—", reason=f"column {exc.args[0]!r} is not in "
                                                       f"table {claim.table!r}")


def _group(claim: Claim, table: pd.DataFrame, selector: dict) -> pd.Series:
    metric = claim.metric if isinstance(claim.metric, str) else None
    rows = trial_set(select(table, {**claim.select, **selector}), claim.trials, metric)
    return metric_values(rows, claim.metric)


def _too_few(claim: Claim, groups: dict[str, pd.Series]) -> str:
    short = [f"{name}: n = {len(v)}" for name, v in groups.items() if len(v) < claim.n]
    return (f"too few {claim.trials} trials ({'; '.join(short)}; need {claim.n})" if short else "")


def judge_compare(claim: Claim, table: pd.DataFrame) -> Result:
    """A's values less (greater) than B's: one-sided Mann-Whitney U at alpha."""
    from scipy.stats import mannwhitneyu

    a, b = _group(claim, table, claim.a), _group(claim, table, claim.b)
    ours = f"A {describe(a)}; B {describe(b)}"
    short = _too_few(claim, {_label(claim.a): a, _label(claim.b): b})
    if short:
        return Result(claim, "untestable", ours, reason=short)
    test = mannwhitneyu(a, b, alternative=claim.direction)
    opposite = mannwhitneyu(a, b, alternative="greater" if claim.direction == "less" else "less")
    stat = f"U = {test.statistic:.1f}"
    if test.pvalue < claim.alpha:
        return Result(claim, "reproduced", ours, stat, test.pvalue,
                      f"A {claim.direction} than B (one-sided p < {claim.alpha:g})")
    why = ("the opposite holds" if opposite.pvalue < claim.alpha
           else "no significant difference")
    return Result(claim, "contradicted", ours, stat, test.pvalue,
                  f"{why} (one-sided p for the claim {test.pvalue:.3g}, against it "
                  f"{opposite.pvalue:.3g}; alpha {claim.alpha:g})")


def _bounds(low: float | None, high: float | None) -> str:
    return (f"[{low:g}, {high:g}]" if low is not None and high is not None
            else f">= {low:g}" if low is not None else f"<= {high:g}")


def judge_value(claim: Claim, table: pd.DataFrame) -> Result:
    """A statistic of the selected values lies in [low, high]."""
    values = _group(claim, table, {})
    short = _too_few(claim, {_label(claim.select): values})
    if short:
        return Result(claim, "untestable", describe(values), reason=short)
    value = _stat(values, claim.stat)
    inside = ((claim.low is None or value >= claim.low) and
              (claim.high is None or value <= claim.high))
    return Result(claim, "reproduced" if inside else "contradicted", describe(values),
                  f"{claim.stat} = {value:.3g}",
                  reason=f"{claim.stat} {value:.3g} {'in' if inside else 'outside'} "
                         f"{_bounds(claim.low, claim.high)}")


def judge_rate(claim: Claim, table: pd.DataFrame) -> Result:
    """The share of `column` true, per group of `per` (or over all selected rows), must lie
    within [min_rate, max_rate] in every group."""
    rows = trial_set(select(table, claim.select), claim.trials, None)
    if claim.column not in rows:
        raise KeyError(claim.column)
    groups = ({"all": rows} if claim.per is None
              else {str(k): g for k, g in rows.groupby(claim.per, sort=True)})
    counts = {name: (int(truthy(g[claim.column]).sum()), len(g)) for name, g in groups.items()}
    shown = "; ".join(f"{name}: {k}/{n}" if claim.per else f"{k}/{n}"
                      for name, (k, n) in counts.items())
    if not counts:
        return Result(claim, "untestable", "n = 0", reason="no trials selected")
    short = [name for name, (_, n) in counts.items() if n < claim.n]
    if short:
        return Result(claim, "untestable", shown,
                      reason=f"fewer than {claim.n} trials at {', '.join(short)}")
    bad = [name for name, (k, n) in counts.items()
           if (claim.min_rate is not None and k / n < claim.min_rate - 1e-12)
           or (claim.max_rate is not None and k / n > claim.max_rate + 1e-12)]
    rates = [k / n for k, n in counts.values()]
    stat = f"rate {min(rates):.2f}-{max(rates):.2f}" if len(rates) > 1 else f"rate {rates[0]:.2f}"
    wanted = _bounds(claim.min_rate, claim.max_rate)
    if bad:
        return Result(claim, "contradicted", shown, stat,
                      reason=f"rate outside {wanted} at {', '.join(bad)}")
    return Result(claim, "reproduced", shown, stat, reason=f"every rate in {wanted}")


def judge_extreme(claim: Claim, table: pd.DataFrame) -> Result:
    """The group of `per` with the smallest (largest) statistic is the one the paper names,
    among groups with at least n values (and, if set, a success rate of at least min_rate)."""
    rows = select(table, claim.select)
    if claim.per not in rows:
        raise KeyError(claim.per)
    stats, shown = {}, []
    for key, group in rows.groupby(claim.per, sort=True):
        if claim.min_rate is not None and truthy(group["success"]).mean() < claim.min_rate:
            continue
        values = metric_values(trial_set(group, claim.trials, claim.metric
                                         if isinstance(claim.metric, str) else None), claim.metric)
        if len(values) >= claim.n:
            stats[key] = _stat(values, claim.stat)
            shown.append(f"{key}: {stats[key]:.3g} (n = {len(values)})")
    expected = [k for k in stats if _matches(pd.Series([k]), claim.expect).iloc[0]]
    ours = "; ".join(shown) or "no group"
    if len(stats) < 2 or not expected:
        return Result(claim, "untestable", ours,
                      reason=f"need the named group {claim.expect!r} and another with n >= {claim.n}"
                             + (f" and success rate >= {claim.min_rate:g}" if claim.min_rate else ""))
    values = pd.Series(stats).dropna()
    best = values.idxmin() if claim.extreme == "min" else values.idxmax()
    stat = f"{claim.extreme} {claim.stat} at {best}"
    if best == expected[0]:
        return Result(claim, "reproduced", ours, stat, reason=f"{best} is the {claim.extreme}")
    return Result(claim, "contradicted", ours, stat,
                  reason=f"the {claim.extreme} is at {best}, not {claim.expect}")


def judge_correlation(claim: Claim, table: pd.DataFrame) -> Result:
    """Spearman's rank correlation of metric and other, one-sided in `direction`
    (less: negative, greater: positive), over the selected trials."""
    from scipy.stats import spearmanr

    rows = trial_set(select(table, claim.select), claim.trials, claim.metric)
    x, y = metric_values(rows, claim.metric), metric_values(rows, claim.other)
    both = pd.concat([x, y], axis=1, join="inner").dropna()
    ours = f"n = {len(both)}"
    if len(both) < claim.n:
        return Result(claim, "untestable", ours, reason=f"{len(both)} trials with both (need {claim.n})")
    rho, p = spearmanr(both.iloc[:, 0], both.iloc[:, 1], alternative=claim.direction)
    verdict = "reproduced" if p < claim.alpha else "contradicted"
    sign = "negative" if claim.direction == "less" else "positive"
    return Result(claim, verdict, ours + f", ρ = {rho:.2f}", f"ρ = {rho:.2f}", p,
                  f"{sign} correlation {'significant' if p < claim.alpha else 'not significant'} "
                  f"at alpha {claim.alpha:g}")


TEST_FUNCTIONS = {"compare": judge_compare, "value": judge_value, "rate": judge_rate,
                  "extreme": judge_extreme, "correlation": judge_correlation}


def evaluate_all(claims: ClaimsFile, folder: Path) -> list[Result]:
    tables = read_tables(folder, claims.tables)
    return [evaluate(claim, tables) for claim in claims.claims]
