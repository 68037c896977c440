"""Figures drawn from saved CSVs only, so any figure can be redrawn without re-simulating."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from omegaconf import OmegaConf  # noqa: E402

from cpgexp.results import read_trials  # noqa: E402
from cpgexp.schema import LEGS, MetricsConfig  # noqa: E402


def _numeric(values: pd.Series) -> bool:
    return pd.to_numeric(values, errors="coerce").notna().all()


AXIS_LABELS = {  # a column or config key -> its symbol and unit, as a paper prints them
    "feedback.gain": "PM gain γ",
    "feedback.threshold": "PR threshold F_t [mg/4]",
    "feedback.sigma": "Tegotae σ [rad/s per mg]",
    "convergence_time_s": "convergence time T [s]",
    "convergence_time_std_s": "convergence time T (φ^std, eq. 15) [s]",
    "convergence_time_distance_s": "convergence time T (distance to trot) [s]",
    "phase_deviation": "phase stability φ^s [1/rad]",
    "cot": "cost of transport COT",
    "speed_mps": "forward speed [m/s]",
    "distance_m": "forward distance [m]",
    "target_distance": "distance of φ to the target gait [rad]",
}
MECHANISMS = {"pm": "PM", "pr": "PR", "tegotae": "Tegotae", "none": "no feedback"}
MEAN_STYLE = {"linestyle": "--", "color": "black", "linewidth": 1.2}  # on every box plot
MEDIAN_STYLE = {"color": "black", "linewidth": 1.2}


def axis_label(key: str) -> str:
    """The printed label of a column or config key (the key itself if it has none)."""
    return AXIS_LABELS.get(key, key)


def _box_legend(ax: plt.Axes, colours: dict[str, str], paper: bool = False) -> None:
    """Legend of a box plot: one patch per coloured group, what the lines and whiskers are,
    and the paper's marks when drawn."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    handles = [Patch(facecolor=c, edgecolor="black", label=name) for name, c in colours.items()]
    handles += [Line2D([], [], **MEDIAN_STYLE, label="median"),
                Line2D([], [], **MEAN_STYLE, label="mean"),
                Patch(facecolor="none", edgecolor="none",
                      label="box: quartiles; whiskers: 1.5 IQR")]
    if paper:
        handles += [Line2D([], [], marker="^", color="red", linestyle="none",
                           markerfacecolor="none", label="paper: mean above"),
                    Line2D([], [], marker="v", color="red", linestyle="none",
                           markerfacecolor="none", label="paper: mean below"),
                    Line2D([], [], marker="D", color="red", linestyle="none",
                           label="paper: median")]
    ax.legend(handles=handles, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0),
              borderaxespad=0.0)


def sweep_figure(summary: pd.DataFrame, key: str, path: Path, tolerance: float,
                 hue: list[str] | None = None) -> Path:
    """Fig. 4/5 style against a swept value: T (mean ± std over successful trials) and success
    rate above; the distance of the final phase differences to the target gait below, so a
    sweep where nothing succeeds still shows how close it came. One line per `hue` group."""
    data = summary.copy()
    data[key] = pd.to_numeric(data[key])
    groups = list(data.groupby(hue, sort=True)) if hue else [((), data)]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9.0, 5.6), sharex=True)
    twin = top.twinx()
    for i, (name, part) in enumerate(groups):
        part = part.sort_values(key)
        label = " ".join(str(v) for v in (name if isinstance(name, tuple) else (name,)))
        color = f"C{i}"
        top.errorbar(part[key], part["T_mean"], yerr=part["T_std"].fillna(0), fmt="o",
                     color=color, capsize=3,
                     label=f"T {label}, mean ± std of converged trials".replace("  ", " "))
        twin.plot(part[key], 100 * part["success_rate"], "s--", color=color, alpha=0.6,
                  label=f"success rate {label}".strip())
        bottom.errorbar(part[key], part["target_distance_mean"],
                        yerr=part["target_distance_std"].fillna(0), fmt="o-", color=color,
                        capsize=3, label=f"{label} mean ± std of all trials".strip())
    top.set_ylabel("T [s]")
    twin.set_ylabel("success rate [%]")
    twin.set_ylim(-5, 105)
    top.set_title(f"{int(data['n'].iloc[0])} trials per point", fontsize=10)
    lines, names = top.get_legend_handles_labels()
    more, more_names = twin.get_legend_handles_labels()
    top.legend(lines + more, names + more_names, fontsize=7, loc="upper left",
               bbox_to_anchor=(1.12, 1.0), borderaxespad=0.0)
    bottom.axhline(tolerance, color="red", linestyle=":", linewidth=0.8,
                   label=f"success tolerance {tolerance:g} rad")
    bottom.set_ylabel(axis_label("target_distance"))
    bottom.set_xlabel(axis_label(key))
    bottom.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.12, 1.0), borderaxespad=0.0)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


SCENARIO_ORDER = ["normal", "noise", "damage", "load"]
BOX_METRICS = {m: axis_label(m) for m in ("convergence_time_s", "phase_deviation", "cot")}


def comparison_figure(trials: pd.DataFrame, metric: str, label: str, path: Path) -> Path:
    """Fig. 7-9 style: one box per (scenario, mechanism), PM beside PR, over the trials the
    metric is defined on (studies.metric_rows)."""
    from cpgexp.studies.summary import metric_rows

    ok = metric_rows(trials, metric)
    scenarios = [s for s in SCENARIO_ORDER if s in set(trials["scenario"])] + \
        sorted(set(trials["scenario"]) - set(SCENARIO_ORDER))
    colours = {"pm": "tab:green", "pr": "tab:orange"}
    fig, ax = plt.subplots(figsize=(8.4, 3.8))
    for i, scenario in enumerate(scenarios):
        for j, (mechanism, color) in enumerate(colours.items()):
            values = pd.to_numeric(ok.loc[(ok["scenario"] == scenario) & (ok["feedback"] == mechanism),
                                          metric], errors="coerce").dropna()
            if len(values):
                box = ax.boxplot(values, positions=[3 * i + j], widths=0.8, patch_artist=True,
                                 showmeans=True, meanline=True, meanprops=MEAN_STYLE,
                                 medianprops=MEDIAN_STYLE)
                for patch in box["boxes"]:
                    patch.set_facecolor(color)
            ax.text(3 * i + j, 0.01, f"n={len(values)}", transform=ax.get_xaxis_transform(),
                    ha="center", fontsize=7)
    ax.set_xticks([3 * i + 0.5 for i in range(len(scenarios))],
                  [_group_label(s) for s in scenarios])
    ax.set_xlim(-1, 3 * len(scenarios) - 1)  # every group's label inside the axes
    ax.set_ylabel(label)
    _box_legend(ax, {MECHANISMS[m]: c for m, c in colours.items()})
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
        ax.boxplot(data, tick_labels=legs, medianprops=MEDIAN_STYLE)
        ax.set_title(f"{_group_label(scenario)} (n={len(data[0])})", fontsize=9)
        ax.set_xlabel("leg")
    axes[0][0].set_ylabel(f"mean GRF, last {last_s:g} s [N]")
    fig.suptitle(f"GRF per leg under {MECHANISMS.get(mechanism, mechanism)} (box: quartiles "
                 "over trials; whiskers: 1.5 IQR)", fontsize=10)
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
    trials, _ = read_trials(folder / "trials.csv")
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
                 load_last_s: float | None = None, cycles: int = 6) -> Path:
    """Paper Fig. 3C-D style: the gait diagram of the last `cycles` CPG cycles (stance per
    leg from the foot force; 40 s of them would be a grey block), the phase differences φ12,
    φ13, φ14 and φ^std over the whole trial (how they converge) with that window shaded, and
    the load phases of the last `load_last_s` (default: the run's metrics.load_last_s):
    each leg's GRF fundamental at its lag behind RF on a circle of one cycle (a trot puts RH
    and LF opposite RF, LH on it), one radius per leg so coinciding legs stay apart.
    Stance: force above `stance_fraction` of the trial's 95th-percentile force, so the
    diagram needs no robot constants."""
    from cpgexp.quadruped.metrics import cpg_period, load_phases, phase_differences, phase_std_sum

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
    period = cpg_period(outputs[-recent:])
    load = load_phases(force[-recent:], period)
    shown = slice(max(0, len(t) - int(round(cycles * period))) if np.isfinite(period) else 0, None)
    threshold = stance_fraction * np.percentile(force, 95)
    fig = plt.figure(figsize=(11, 5.4))
    grid = fig.add_gridspec(2, 2, width_ratios=[3.2, 1], height_ratios=[1, 1.6])
    top = fig.add_subplot(grid[0, 0])
    bottom = fig.add_subplot(grid[1, 0])
    wheel = fig.add_subplot(grid[:, 1], projection="polar")
    for k in range(len(legs)):
        on = force[shown, k] > threshold
        top.fill_between(t[shown], k - 0.4, k + 0.4, where=on, step="mid", color="black",
                         linewidth=0)
    top.set_yticks(range(len(legs)), legs)
    top.set_ylim(-0.6, len(legs) - 0.4)
    top.invert_yaxis()
    top.set_xlim(t[shown][0], t[-1])
    top.set_xlabel("time after release [s]")
    top.set_title(f"gait diagram, last {cycles} cycles (black: stance, foot force above "
                  f"{100 * stance_fraction:g} % of its 95th percentile)", fontsize=9)
    for j, name in enumerate(("φ12", "φ13", "φ14")):
        bottom.plot(t, phi[:, j], label=name, linewidth=1)
    bottom.plot(t, phi_std, color="grey", linewidth=0.8, label="φ^std (eq. 14)")
    bottom.axhline(metrics.threshold, color="red", linestyle=":", linewidth=0.8,
                   label=f"φ^std threshold {metrics.threshold:g} rad (eq. 15)")
    bottom.axvspan(t[shown][0], t[-1], color="C7", alpha=0.15, label="gait diagram window")
    bottom.set_yticks([0, np.pi / 2, np.pi], ["0", "π/2", "π"])
    bottom.set_xlabel("time after release [s]")
    bottom.set_ylabel("phase difference [rad]")
    bottom.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=6, fontsize=8)
    for k, (leg, lag) in enumerate(zip(legs, (0.0,) + load.phases)):
        wheel.plot([2 * np.pi * lag], [1.0 - 0.15 * k], "o", markersize=8, label=leg)
    wheel.set_ylim(0, 1.1)
    wheel.set_yticks([])
    wheel.set_xticks(np.radians([0, 90, 180, 270]), ["0", "¼", "½", "¾"])
    wheel.legend(loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=4, fontsize=8)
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


# --------------------------------------------------------------------------- paper figures
def _gait_trials(rows: pd.DataFrame) -> tuple[pd.DataFrame, str]:
    """The trials that formed a gait (as the paper plotted), or every upright trial when none
    did, so a figure still shows what happened; the second value says which."""
    from cpgexp.paper.claims import truthy

    if "success" not in rows:
        return rows, "all runs"
    good = rows[truthy(rows["success"])]
    if len(good):
        return good, "successful trials"
    upright = rows[rows["status"] == "ok"] if "status" in rows else rows
    return upright, "no trial succeeded: all upright trials"


def _paper_sweep(spec: dict, table: pd.DataFrame, path: Path) -> Path:
    """Fig. 4/5: success rate and mean ± std T of successful trials against the swept
    value, the paper's success ranges shaded and its stated points marked."""
    from cpgexp.paper.claims import truthy

    x = spec["x"]
    data = table.assign(_x=pd.to_numeric(table[x], errors="coerce"))
    fig, ax = plt.subplots(figsize=(9.4, 4))
    twin = ax.twinx()
    for i, shade in enumerate(spec.get("shade", [])):
        low, high = shade["range"]
        ax.axvspan(low, high, color=f"C{i + 2}", alpha=0.15 if i == 0 else 0.08,
                   label=shade.get("label"))
    groups = data.groupby("_x", sort=True)
    rate = groups["success"].apply(lambda s: 100 * truthy(s).mean())
    good = data[truthy(data["success"])]
    times = pd.to_numeric(good[spec.get("metric", "convergence_time_s")], errors="coerce")
    stats = times.groupby(good["_x"]).agg(["mean", "std", "count"])
    twin.plot(rate.index, rate.values, "s--", color="tab:blue", label="ours: success rate")
    ax.errorbar(stats.index, stats["mean"], yerr=stats["std"].fillna(0), fmt="o",
                color="tab:green", capsize=3,
                label="ours: T, mean ± std of the\nsuccessful trials (no bar: n = 1)")
    for point in spec.get("points", []):
        ax.plot(point["x"], point["y"], "*", color="red", markersize=12, label=point.get("label"))
    ax.set_xlabel(axis_label(x))
    ax.set_ylabel(axis_label(spec.get("metric", "convergence_time_s")))
    twin.set_ylabel("success rate [%]")
    twin.set_ylim(-5, 105)
    n = int(groups.size().max()) if len(data) else 0
    ax.set_title(f"{spec.get('title', x)} ({n} trials per point)", fontsize=10)
    handles = ax.get_legend_handles_labels()
    more = twin.get_legend_handles_labels()
    ax.legend(handles[0] + more[0], handles[1] + more[1], fontsize=7, loc="upper left",
              bbox_to_anchor=(1.1, 1.0), borderaxespad=0.0)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


# --------------------------------------------------------------------------- learners
def _learner_kind(curve: pd.DataFrame) -> str:
    """Which learner logged this curve: the biped's has steps, the looper's has θ."""
    return "nnrl" if "steps_walked" in curve.columns else "cpg_actor_critic"


def _save(fig: plt.Figure, path: Path) -> Path:
    """Lay out, write at the learner figures' resolution, and free the figure."""
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def _ordered(values: pd.Series, order: list | None) -> list:
    present = list(dict.fromkeys(values.astype(str)))
    return [o for o in (order or []) if o in present] + sorted(set(present) - set(order or []))


def _paper_box(spec: dict, table: pd.DataFrame, results: list, paper_values: dict,
               path: Path) -> Path:
    """Fig. 7-9: one box per (group, hue) over the successful trials; the bounds the paper's
    text states (its `value` claims) drawn as triangles pointing to the claimed side, its
    medians (paper_values) as red diamonds."""
    metric, by, hue = spec["metric"], spec["by"], spec.get("hue")
    rows, which = _gait_trials(table)
    groups = _ordered(table[by], spec.get("order"))
    hues = _ordered(table[hue], None) if hue else [None]
    width = len(hues) + 1
    fig, ax = plt.subplots(figsize=(max(6, 1.6 * len(groups) * len(hues)), 4))
    medians = paper_values.get(spec["name"], {})
    marked = False  # any of the paper's values drawn
    for i, group in enumerate(groups):
        for j, h in enumerate(hues):
            pos = width * i + j
            part = rows[rows[by].astype(str) == group]
            if h is not None:
                part = part[part[hue].astype(str) == h]
            values = pd.to_numeric(part[metric], errors="coerce").dropna()
            if len(values):
                box = ax.boxplot(values, positions=[pos], widths=0.7, patch_artist=True,
                                 showmeans=True, meanline=True, meanprops=MEAN_STYLE,
                                 medianprops=MEDIAN_STYLE)
                box["boxes"][0].set_facecolor(f"C{j}")
            ax.text(pos, 0.01, f"n={len(values)}", transform=ax.get_xaxis_transform(),
                    ha="center", fontsize=7)
            paper = (medians.get(h, {}) if h is not None else medians).get(group)
            if paper is not None:
                ax.plot(pos, paper, "D", color="red", markersize=7)
                marked = True
            for result in results:
                c = result.claim
                if (c.test == "value" and c.table == spec["table"] and c.metric == metric
                        and str(c.select.get(by)) == group
                        and (h is None or str(c.select.get(hue)) == h)):
                    for bound, marker in ((c.low, "^"), (c.high, "v")):
                        if bound is not None and c.stat in ("mean", "median"):
                            ax.plot(pos, bound, marker, color="red", markersize=8,
                                    markerfacecolor="none")
                            marked = True
    ax.set_xticks([width * i + (len(hues) - 1) / 2 for i in range(len(groups))],
                  [_group_label(g) for g in groups])
    ax.set_xlim(-1, width * len(groups) - 1)
    ax.set_title(f"{spec.get('title', metric)}: {which}", fontsize=10)
    ax.set_ylabel(axis_label(metric))
    _box_legend(ax, {MECHANISMS.get(h, h): f"C{j}" for j, h in enumerate(hues) if h is not None},
                paper=marked)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def _group_label(group: str) -> str:
    """'load' -> 'S4 load': the paper's situation numbers on the situations' names."""
    return f"S{SCENARIO_ORDER.index(group) + 1} {group}" if group in SCENARIO_ORDER else group


def _paper_legs(spec: dict, table: pd.DataFrame, path: Path) -> Path:
    """Fig. 10-11: per group, the distribution over trials of each leg's mean GRF."""
    from cpgexp.paper.claims import select

    rows, which = _gait_trials(select(table, spec.get("select", {})))
    groups = _ordered(table[spec["by"]], spec.get("order"))
    columns = spec["columns"]
    fig, axes = plt.subplots(1, len(groups), figsize=(2.6 * len(groups), 3.2), sharey=True,
                             squeeze=False)
    for ax, group in zip(axes[0], groups):
        part = rows[rows[spec["by"]].astype(str) == group]
        data = [pd.to_numeric(part[c], errors="coerce").dropna() for c in columns]
        ax.boxplot(data, tick_labels=[c.split("_")[-1] for c in columns],
                   medianprops=MEDIAN_STYLE)
        ax.set_title(f"{_group_label(group)} (n={len(part)})", fontsize=9)
        ax.set_xlabel("leg")
    axes[0][0].set_ylabel("mean GRF [N]")
    fig.suptitle(f"{spec.get('title', '')}: {which} (box: quartiles; whiskers: 1.5 IQR)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def _paper_curve(spec: dict, table: pd.DataFrame, path: Path) -> Path:
    """A learning curve per learner seed (thin) and their mean (thick)."""
    x, y = spec["x"], spec["y"]
    fig, ax = plt.subplots(figsize=(6.5, 3.6))
    for run, part in table.groupby("run", sort=True):
        ax.plot(part[x], pd.to_numeric(part[y], errors="coerce"), linewidth=0.8, alpha=0.6,
                label=run)
    mean = table.assign(_y=pd.to_numeric(table[y], errors="coerce")).groupby(x)["_y"].mean()
    ax.plot(mean.index, mean.values, color="black", linewidth=2, label="mean over seeds")
    window = spec.get("smooth")
    if window:
        ax.plot(mean.index, mean.rolling(int(window), center=True, min_periods=1).mean(),
                color="red", linewidth=1.2, label=f"moving average ({window})")
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.set_title(spec.get("title", y), fontsize=10)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def paper_figures(figures: list[dict], tables: dict[str, pd.DataFrame], results: list,
                  paper_values: dict, out_dir: Path) -> list[tuple[dict, Path]]:
    """Every figure a claims file asks for, from the tables alone (a missing table or column
    skips its figure)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    drawn = []
    for spec in figures:
        table = tables.get(spec["table"], pd.DataFrame())
        path = out_dir / f"{spec['name']}.png"
        try:
            if table.empty:
                continue
            if spec["kind"] == "sweep":
                drawn.append((spec, _paper_sweep(spec, table, path)))
            elif spec["kind"] == "box":
                drawn.append((spec, _paper_box(spec, table, results, paper_values, path)))
            elif spec["kind"] == "legs":
                drawn.append((spec, _paper_legs(spec, table, path)))
            elif spec["kind"] == "curve":
                drawn.append((spec, _paper_curve(spec, table, path)))
        except KeyError:
            plt.close("all")
    return drawn


def _trailing(values: pd.Series, window: int = 5) -> pd.Series:
    return values.rolling(window, min_periods=1).mean()


def draw_learner(folder: Path) -> list[Path]:
    """Every figure of one `cpgexp train` folder, from its CSVs (and config.yaml for the biped's
    geometry)."""
    folder = Path(folder)
    figures = folder / "figures"
    figures.mkdir(exist_ok=True)
    curve = pd.read_csv(folder / "learning_curve.csv")
    if _learner_kind(curve) == "nnrl":
        return _draw_biped(folder, curve, figures)
    return _draw_looper(folder, curve, figures)


def _draw_looper(folder: Path, curve: pd.DataFrame, figures: Path) -> list[Path]:
    """Fig. 3 style learning curve (raw, trailing 5, centred 30 as the paper's) and Fig. 4 style x1."""
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(curve["episode"], curve["mean_reward"], ".", color="0.6", label="episode (raw)")
    ax.plot(curve["episode"], _trailing(curve["mean_reward"]), color="C1",
            label="trailing 5-episode mean (plateau read-off)")
    ax.plot(curve["episode"], curve["mean_reward"].rolling(30, center=True, min_periods=1).mean(),
            color="C0", label="centred 30-episode mean (the paper's line)")
    ax.set_xlabel("learning episode")
    ax.set_ylabel("average reward (m/s)")
    ax.legend(fontsize=8)
    drawn = [_save(fig, figures / "learning_curve.png")]
    trace = pd.read_csv(folder / "evaluation_x1.csv")
    fig, ax = plt.subplots(figsize=(6, 4))
    for (phase, seed), group in trace.groupby(["phase", "seed"]):
        label = f"{phase} learning" if seed == trace["seed"].min() else None
        ax.plot(group["time_s"], group["x1_m"], color="C3" if phase == "before" else "C0",
                alpha=0.8, label=label)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("x1, centre link (m)")
    ax.legend()
    return drawn + [_save(fig, figures / "x1_before_after.png")]


def _draw_biped(folder: Path, curve: pd.DataFrame, figures: Path) -> list[Path]:
    """Fig. 4 style learning curve, Fig. 5 style torso portrait, stick figures after training."""
    from cpgexp.biped3.analytic import points
    from cpgexp.biped3.world import biped_params
    from cpgexp.schema import Biped3Config

    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(curve["episode"], curve["discounted_return"], label="discounted return")
    ax.plot(curve["episode"], curve["return"], alpha=0.6, label="return")
    ax.set_xlabel("episode")
    ax.set_ylabel("reward")
    ax2 = ax.twinx()
    ax2.plot(curve["episode"], curve["steps_walked"], color="grey", lw=0.8, ls=":")
    ax2.set_ylabel("steps walked", color="grey")
    ax.legend(loc="lower right")
    _save(fig, figures / "learning_curve.png")

    traj = pd.read_csv(folder / "trajectory.csv")
    fig, ax = plt.subplots(figsize=(5, 4))
    for (phase, model), g in traj.groupby(["phase", "model"]):
        ax.plot(g["theta3"], g["dtheta3"], lw=0.8, alpha=1.0 if phase == "after" else 0.4,
                label=f"{phase}, {model}")
    ax.set_xlabel("torso angle θ3 [rad]")
    ax.set_ylabel("torso rate θ̇3 [rad/s]")
    ax.legend(fontsize=8)
    _save(fig, figures / "torso_portrait.png")

    saved = OmegaConf.load(folder / "config.yaml") if (folder / "config.yaml").is_file() else None
    robot = Biped3Config(**OmegaConf.to_container(saved.robot)) if saved else Biped3Config()
    walk = traj[traj["phase"] == "after"]
    walk = walk[walk["model"] == walk["model"].iloc[0]] if len(walk) else walk
    fig, ax = plt.subplots(figsize=(10, 2.8))
    for i in range(0, len(walk), 20):
        row = walk.iloc[i]
        th = row[["theta1", "theta2", "theta3"]].to_numpy(dtype=float)
        pts = points(biped_params(robot), th, foot=np.array([row["stance_foot_x"], 0.0]))
        for a, b, color in (("stance_foot", "hip", "C0"), ("hip", "swing_foot", "C1"),
                            ("hip", "torso", "k")):
            ax.plot([pts[a][0], pts[b][0]], [pts[a][1], pts[b][1]], color=color, lw=0.8)
    ax.axhline(0.0, color="grey", lw=0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_title("after training (stance leg blue, swing leg orange, torso black)")
    _save(fig, figures / "stick_figures.png")
    return [figures / n for n in ("learning_curve.png", "torso_portrait.png", "stick_figures.png")]


def learner_seed_table(folder: Path) -> pd.DataFrame:
    """One row per `cpgexp train` subfolder: its summary.json's scalar numbers, plus the
    largest |θ| learned (looper)."""
    import json

    rows = []
    for run in sorted(p.parent for p in Path(folder).glob("*/summary.json")):
        summary = json.loads((run / "summary.json").read_text())
        row = {"run": run.name, **{k: v for k, v in summary.items()
                                   if isinstance(v, (int, float, str, bool)) or v is None}}
        if "theta_learned" in summary:
            row["max_abs_theta"] = max(abs(t) for t in summary["theta_learned"])
            row["theta_learned"] = " ".join(f"{t:.3g}" for t in summary["theta_learned"])
        rows.append(row)
    return pd.DataFrame(rows)


def draw_learner_seeds(folder: Path, out: Path | None = None) -> list[Path]:
    """Learning curves over the learner seeds of a folder of `cpgexp train` runs (one
    subfolder each): every seed's raw curve, their median, and the weight-change norms.
    Also writes seeds_summary.csv (learner_seed_table) next to them."""
    folder = Path(folder)
    table = learner_seed_table(folder)
    if len(table):
        table.to_csv(folder / "seeds_summary.csv", index=False)
    out = Path(out) if out is not None else folder / "figures"
    out.mkdir(parents=True, exist_ok=True)
    runs = sorted(p.parent for p in folder.glob("*/learning_curve.csv"))
    curves = {run.name: pd.read_csv(run / "learning_curve.csv") for run in runs}
    kinds = {name: _learner_kind(c) for name, c in curves.items()}
    if len(set(kinds.values())) > 1:
        raise ValueError(f"{folder} mixes runs of different learners ({kinds}); "
                         "valid: a folder of runs of one learner")
    kind = next(iter(kinds.values()))
    panels = ([("steps_walked", "steps walked"), ("rms_torso_rad", "rms torso angle θ3 [rad]"),
               ("actor_dw", "‖Δw‖ actor"), ("critic_dw", "‖Δw‖ critic")] if kind == "nnrl" else
              [("mean_reward", "average reward (m/s)"), ("distance_m", "distance per episode (m)"),
               ("theta_dw", "‖Δθ‖ per episode")])
    fig, axes = plt.subplots(len(panels), 1, figsize=(6.4, 2.3 * len(panels)), sharex=True)
    for ax, (column, label) in zip(axes, panels):
        stacked = pd.concat([c.set_index("episode")[column] for c in curves.values()], axis=1)
        for i, (name, c) in enumerate(curves.items()):
            ax.plot(c["episode"], c[column], lw=0.7, alpha=0.5, color=f"C{i}", label=name)
        ax.plot(stacked.index, stacked.median(axis=1), color="k", lw=1.4, label="median")
        if column.endswith("_dw"):
            ax.set_yscale("log")
        ax.set_ylabel(label, fontsize=8)
    axes[0].legend(fontsize=6, ncol=3)
    axes[-1].set_xlabel("episode")
    axes[0].set_title(f"{folder.name}: {len(curves)} learner seeds (raw curves)")
    fig.tight_layout()
    path = out / f"{folder.name}_curves.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return [path]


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
