"""Synthetic tables with the papers' effects (as read by cpgexp.paper.claims.read_tables), for the
claims' null and power tests: cheap, seeded, no simulator."""

from __future__ import annotations

import numpy as np
import pandas as pd

SITUATIONS = ("normal", "noise", "damage", "load")
LEGS = ("grf_RF", "grf_RH", "grf_LF", "grf_LH")
# (mean, sd) per mechanism and situation as Figs. 7-11 describe them: T [s], φ^s, COT, and
# the relative spread of the legs' mean GRF (symmetric in S1-S2, asymmetric in S3-S4)
T = {"pm": [(2.5, 0.25), (2.0, 0.75), (1.2, 0.05), (1.8, 0.2)],
     "pr": [(1.0, 0.2), (4.0, 1.5), (0.8, 0.1), (1.0, 0.15)]}
PHI_S = {"pm": [3.0, 2.5, 1.3, 1.35], "pr": [1.55, 1.2, 2.2, 2.1]}
COT = {"pm": [0.6, 0.7, 1.4, 1.1], "pr": [0.8, 1.6, 1.0, 0.9]}
GRF_SPREAD = [0.03, 0.04, 0.3, 0.2]
RUNS = [f"learn-seed{s}" for s in range(5)]


def situations(rng: np.random.Generator, trials: int = 15) -> pd.DataFrame:
    rows = []
    for fb in ("pm", "pr"):
        for i, sc in enumerate(SITUATIONS):
            t, t_sd = T[fb][i]
            for _ in range(trials):
                legs = 6.25 * (1 + GRF_SPREAD[i] * rng.standard_normal(4))
                rows.append({"feedback": fb, "scenario": sc, "status": "ok", "converged": True,
                             "success": True, "convergence_time_s": max(0.1, rng.normal(t, t_sd)),
                             "phase_deviation": rng.normal(PHI_S[fb][i], 0.08),
                             "cot": rng.normal(COT[fb][i], 0.05), **dict(zip(LEGS, legs))})
    return pd.DataFrame(rows)


def sweep(rng: np.random.Generator, column: str, successes: dict, times: dict,
          trials: int = 15) -> pd.DataFrame:
    """A parameter sweep: per value, `successes` of `trials` form a gait, with T ~ N(times)."""
    rows = []
    for value, k in successes.items():
        mean, sd = times.get(value, (5.0, 0.5))
        for i in range(trials):
            ok = i < k
            rows.append({column: value, "status": "ok", "converged": ok, "success": ok,
                         "convergence_time_s": max(0.1, rng.normal(mean, sd)) if ok else np.nan})
    return pd.DataFrame(rows)


def fig4(rng: np.random.Generator) -> pd.DataFrame:
    gains = [round(g, 2) for g in np.arange(0, 1.0001, 0.04)]
    successes = {g: 15 if 0.12 <= g <= 0.36 else 10 if g == 0.4 else 0 for g in gains}
    times = {0.12: (11, 0.5), 0.16: (10, 0.5), 0.2: (9.5, 0.5), 0.24: (9, 0.5), 0.28: (8, 0.5),
             0.32: (7.5, 0.5), 0.36: (6, 0.5), 0.4: (9, 0.5)}
    return sweep(rng, "feedback.gain", successes, times)


def fig5(rng: np.random.Generator) -> pd.DataFrame:
    thresholds = [0, 0.09, 0.18, 0.27, 0.36, 0.45, 0.55, 0.64, 0.73, 0.82, 0.91, 1.0, 1.1, 1.2,
                  1.3, 1.4, 1.5]
    successes = {f: 15 if f == 0.64 else 10 if 0.09 <= f <= 0.91 else 0 for f in thresholds}
    return sweep(rng, "feedback.threshold", successes, {0.64: (1.0, 0.2)} | {
        f: (2.5, 0.5) for f in thresholds if f != 0.64})


def pm_pr(rng: np.random.Generator) -> dict[str, pd.DataFrame]:
    return {"fig4": fig4(rng), "fig5": fig5(rng), "situations": situations(rng)}


def _curve(rng: np.random.Generator, column: str, episodes: int, top: float, low: float,
           noise: float) -> pd.DataFrame:
    """A learning curve per seed rising from `low` to `top` within ~10 episodes."""
    rows = [{"run": run, "episode": e, column: low + (top - low) * (1 - np.exp(-e / 4))
             + rng.normal(0, noise)} for run in RUNS for e in range(1, episodes + 1)]
    return pd.DataFrame(rows)


def looper(rng: np.random.Generator) -> dict[str, pd.DataFrame]:
    before = [{"run": RUNS[0], "phase": "before", "seed": e, "distance_m": rng.normal(0.0, 0.8)}
              for e in range(10)]  # one policy: identical across seeds, so read once
    after = [{"run": run, "phase": "after", "seed": e, "distance_m": rng.normal(1.6, 0.1)}
             for run in RUNS for e in range(10)]
    summary = pd.DataFrame({"run": RUNS, "episode_90pct_plateau": rng.integers(6, 14, 5)})
    return {"curve": _curve(rng, "mean_reward", 100, 0.035, 0.0, 0.005),
            "evaluation": pd.DataFrame(before + after), "summary": summary}


def biped(rng: np.random.Generator) -> dict[str, pd.DataFrame]:
    rows = []
    for run in RUNS:
        for phase, steps in (("before", (0, 3)), ("after", (28, 31))):
            for e in range(5):
                walked = int(rng.integers(*steps))
                rows.append({"run": run, "phase": phase, "model": "analytic", "seed": e,
                             "steps_walked": walked, "fell": walked < 20})
    summary = pd.DataFrame({"run": RUNS, "first_full_episode": rng.integers(3, 10, 5),
                            "poincare_analytic_median_ratio": rng.uniform(0.4, 0.7, 5)})
    return {"curve": _curve(rng, "discounted_return", 150, -0.5, -3.0, 0.2),
            "evaluation": pd.DataFrame(rows), "summary": summary}
