"""Figures drawn from saved CSVs only, so any figure can be redrawn without re-simulating."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from omegaconf import OmegaConf  # noqa: E402

from cpgexp.schema import LEGS, MetricsConfig  # noqa: E402


def _numeric(values: pd.Series) -> bool:
    return pd.to_numeric(values, errors="coerce").notna().all()


def sweep_figure(summary: pd.DataFrame, key: str, path: Path, tolerance: float,
                 hue: list[str] | None = None) -> Path:
    """Fig. 4/5 style against a swept value: T (mean ± std over successful trials) and success
    rate above; the distance of the final phase differences to the target gait below, so a
    sweep where nothing succeeds still shows how close it came. One line per `hue` group."""
    data = summary.copy()
    data[key] = pd.to_numeric(data[key])
    groups = list(data.groupby(hue, sort=True)) if hue else [((), data)]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6.6, 5.6), sharex=True)
    twin = top.twinx()
    for i, (name, part) in enumerate(groups):
        part = part.sort_values(key)
        label = " ".join(str(v) for v in (name if isinstance(name, tuple) else (name,)))
        color = f"C{i}"
        top.errorbar(part[key], part["T_mean"], yerr=part["T_std"].fillna(0), fmt="o",
                     color=color, capsize=3, label=f"T {label}".strip())  # converged trials
        twin.plot(part[key], 100 * part["success_rate"], "s--", color=color, alpha=0.6,
                  label=f"success {label}".strip())
        bottom.errorbar(part[key], part["target_distance_mean"],
                        yerr=part["target_distance_std"].fillna(0), fmt="o-", color=color,
                        capsize=3, label=label or None)
    top.set_ylabel("T [s] (dots)")
    twin.set_ylabel("success rate [%] (squares)")
    twin.set_ylim(-5, 105)
    top.set_title(f"{int(data['n'].iloc[0])} trials per point")
    bottom.axhline(tolerance, color="red", linestyle=":", linewidth=0.8)
    bottom.set_ylabel("distance to target gait [rad]")
    bottom.set_xlabel(key)
    if hue:
        bottom.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


SCENARIO_ORDER = ["normal", "noise", "damage", "load"]
BOX_METRICS = {"convergence_time_s": "convergence time T [s]",
               "phase_deviation": "phase deviation φ^s", "cot": "cost of transport"}


def comparison_figure(trials: pd.DataFrame, metric: str, label: str, path: Path) -> Path:
    """Fig. 7-9 style: one box per (scenario, mechanism), PM beside PR, over the trials the
    metric is defined on (studies.metric_rows)."""
    from cpgexp.studies.summary import metric_rows

    ok = metric_rows(trials, metric)
    scenarios = [s for s in SCENARIO_ORDER if s in set(trials["scenario"])] + \
        sorted(set(trials["scenario"]) - set(SCENARIO_ORDER))
    fig, ax = plt.subplots(figsize=(7, 3.6))
    for i, scenario in enumerate(scenarios):
        for j, (mechanism, color) in enumerate((("pm", "tab:green"), ("pr", "tab:orange"))):
            values = pd.to_numeric(ok.loc[(ok["scenario"] == scenario) & (ok["feedback"] == mechanism),
                                          metric], errors="coerce").dropna()
            if len(values):
                box = ax.boxplot(values, positions=[3 * i + j], widths=0.8, patch_artist=True,
                                 showmeans=True, meanline=True)
                for patch in box["boxes"]:
                    patch.set_facecolor(color)
    ax.set_xticks([3 * i + 0.5 for i in range(len(scenarios))],
                  [f"S{SCENARIO_ORDER.index(s) + 1} {s}" if s in SCENARIO_ORDER else s
                   for s in scenarios])
    ax.set_ylabel(label)
    ax.set_title("PM (green) vs PR (orange); dashed: mean")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def grf_figure(trials: pd.DataFrame, mechanism: str, path: Path, last_s: float) -> Path:
    """Fig. 10-11 style: per scenario, the distribution over trials of each leg's mean GRF
    over the last `last_s` seconds."""
    legs = list(LEGS)
    rows = trials[(trials["feedback"] == mechanism) & (trials["status"] == "ok")]
    scenarios = [s for s in SCENARIO_ORDER if s in set(rows["scenario"])]
    fig, axes = plt.subplots(1, max(1, len(scenarios)), figsize=(2.6 * max(1, len(scenarios)), 3),
                             sharey=True, squeeze=False)
    for ax, scenario in zip(axes[0], scenarios):
        data = [pd.to_numeric(rows.loc[rows["scenario"] == scenario, f"grf_{leg}"],
                              errors="coerce").dropna() for leg in legs]
        ax.boxplot(data, tick_labels=legs)
        ax.set_title(scenario)
    axes[0][0].set_ylabel(f"mean GRF, last {last_s:g} s [N]")
    fig.suptitle(f"GRF distribution per leg under {mechanism.upper()}")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def folder_metrics(folder: Path) -> MetricsConfig:
    """The metric settings a results folder was measured with (its config.yaml)."""
    saved = folder / "config.yaml"
    values = OmegaConf.load(saved).get("metrics", {}) if saved.is_file() else {}
    return OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(MetricsConfig), values))


def draw_study(folder: Path) -> list[Path]:
    """Every figure a study folder's CSVs support, with its own metric thresholds."""
    folder = Path(folder)
    metrics = folder_metrics(folder)
    figures = folder / "figures"
    figures.mkdir(exist_ok=True)
    summary = pd.read_csv(folder / "summary.csv")
    trials = pd.read_csv(folder / "trials.csv")
    meta = OmegaConf.load(folder / "study.yaml") if (folder / "study.yaml").exists() else {}
    drawn = []
    swept = list(meta.get("swept", []))
    for key in swept:
        if key in summary and _numeric(summary[key]) and summary[key].nunique() > 1:
            others = [k for k in swept if k != key]
            name = key.replace(".", "_")
            drawn.append(sweep_figure(summary, key, figures / f"sweep_{name}.png",
                                      metrics.success_tolerance_rad, others or None))
    if {"pm", "pr"} <= set(trials["feedback"]) and trials["scenario"].nunique() > 1:
        for metric, label in BOX_METRICS.items():
            drawn.append(comparison_figure(trials, metric, label, figures / f"box_{metric}.png"))
        for mechanism in ("pm", "pr"):
            drawn.append(grf_figure(trials, mechanism, figures / f"grf_{mechanism}.png",
                                    metrics.last_s))
    return drawn


def trace_figure(trace_path: Path, path: Path, stance_fraction: float = 0.1,
                 load_last_s: float | None = None) -> Path:
    """Gait diagram (stance per leg from the foot force) above the phase differences φ12,
    φ13, φ14 and φ^std (paper Fig. 3C-D style), with the load phases of the last
    `load_last_s` (default: the run's metrics.load_last_s) beside the diagram: each leg's GRF fundamental as a point at its lag behind
    RF on a circle of one cycle (a trot puts RH and LF opposite RF, LH on it).
    Stance: force above `stance_fraction` of the trial's 95th-percentile force, so the
    diagram needs no robot constants."""
    from cpgexp.cpg import period_from_zero_crossings
    from cpgexp.metrics import load_phases, phase_differences, phase_std_sum

    metrics = folder_metrics(Path(trace_path).parent)
    load_last_s = metrics.load_last_s if load_last_s is None else load_last_s
    data = np.load(trace_path)
    rate, release = float(data["rate_hz"]), int(data["release"])
    force = data["contact_force"][release:] if "contact_force" in data else data["grf"][release:]
    outputs = data["cpg_outputs"][release:]
    t = np.arange(len(force)) / rate
    phi = phase_differences(outputs)
    phi_std = phase_std_sum(phi, metrics.window, metrics.profile)
    legs = [str(leg) for leg in data["legs"]]
    recent = max(2, int(round(load_last_s * rate)))
    period = np.nanmean([period_from_zero_crossings(outputs[-recent:, 0, k], settle=0.0)[0]
                         for k in range(len(legs))])
    load = load_phases(force[-recent:], period)
    threshold = stance_fraction * np.percentile(force, 95)
    fig = plt.figure(figsize=(10, 5))
    grid = fig.add_gridspec(2, 2, width_ratios=[4, 1], height_ratios=[1, 2])
    top = fig.add_subplot(grid[0, 0])
    bottom = fig.add_subplot(grid[1, 0], sharex=top)
    wheel = fig.add_subplot(grid[:, 1], projection="polar")
    for k in range(len(legs)):
        on = force[:, k] > threshold
        top.fill_between(t, k - 0.4, k + 0.4, where=on, step="mid", color="black", linewidth=0)
    top.set_yticks(range(len(legs)), legs)
    top.set_ylim(-0.6, len(legs) - 0.4)
    top.invert_yaxis()
    top.set_title("gait diagram (black: stance, foot force above 10 % of its 95th percentile)",
                  fontsize=9)
    for j, name in enumerate(("φ12", "φ13", "φ14")):
        bottom.plot(t, phi[:, j], label=name, linewidth=1)
    bottom.plot(t, phi_std, color="grey", linewidth=0.8, label="φ^std (smoothed)")
    bottom.axhline(metrics.threshold, color="red", linestyle=":", linewidth=0.8)
    bottom.set_yticks([0, np.pi / 2, np.pi], ["0", "π/2", "π"])
    bottom.set_xlabel("time after release [s]")
    bottom.set_ylabel("phase difference [rad]")
    bottom.legend(loc="upper right", ncol=4, fontsize=8)
    lags = (0.0,) + load.phases
    for leg, lag in zip(legs, lags):
        wheel.plot([2 * np.pi * lag], [1.0], "o")
        wheel.annotate(leg, (2 * np.pi * lag, 1.0), textcoords="offset points", xytext=(4, 4))
    wheel.set_ylim(0, 1.2)
    wheel.set_yticks([])
    wheel.set_xticks(np.radians([0, 90, 180, 270]), ["0", "¼", "½", "¾"])
    wheel.set_title(f"load phases, last {load_last_s:g} s\n(lag behind RF, cycles)\n"
                    f"gait_load: {load.gait}, coherence {load.coherence:.2f}", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def phase_response_figure(curves: dict[str, tuple[np.ndarray, np.ndarray]], title: str,
                          path: Path) -> Path:
    """PM phase-response curves (degrees of phase shift per update against ψ)."""
    fig, ax = plt.subplots(figsize=(6.4, 3.4))
    for label, (psi, shift) in curves.items():
        ax.plot(np.degrees(psi), np.degrees(shift), label=label)
    ax.axhline(0, color="grey", linewidth=0.8)
    ax.set_xlabel("CPG phase ψ = atan2(o1, o2) [deg]")
    ax.set_ylabel("phase shift per update [deg]")
    ax.set_xticks(range(-180, 181, 45))
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def robustness_figures(table: pd.DataFrame, figures: Path, size_label: str) -> list[Path]:
    """Success (and upright) rate and recovery time against perturbation size, one line per
    mechanism (cpgexp.studies.robustness.per_size)."""
    figures.mkdir(exist_ok=True)
    timed = table["recovery_median_s"].notna().any()
    panels = (("success_rate", "success rate", "robustness_success.png"),
              ("load_gait_rate", "upright with the target load gait", "robustness_load_gait.png"),
              ("recovery_median_s" if timed else "T_median_s",
               "median recovery time [s]" if timed else "median convergence time T [s]",
               "robustness_recovery.png"))
    drawn = []
    for column, label, name in panels:
        fig, ax = plt.subplots(figsize=(5, 3.5))
        for mechanism, g in table.groupby("feedback", sort=True):
            ax.plot(g["size"], g[column], marker="o", label=mechanism)
        if column.endswith("_rate"):
            ax.axhline(0.8, color="grey", lw=0.8, ls="--")
            ax.set_ylim(-0.05, 1.05)
        ax.set_xlabel(size_label)
        ax.set_ylabel(label)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(figures / name, dpi=120)
        plt.close(fig)
        drawn.append(figures / name)
    return drawn
