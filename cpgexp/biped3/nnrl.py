"""Neural-network actor-critic (NNRL) walking control of the 3-link biped (paper biped-3link-nnrl.md).

Read top to bottom: config → controller (eq. 6) → the two perceptrons → one episode →
train() → evaluation, Poincaré map and figures.

Controller (eq. 6). u = −P(θ − θ_d) − K(θ̇ − θ̇_d) with P = diag(0, p_swing, p_torso) and
K = diag(0, k_swing, k_torso): the unactuated stance angle θ1 gets no gain, as in the paper's
diag(0, 0, p2, p3). The result is a generalized force on (θ2, θ3); the two motor torques that
produce exactly it are u2 = Q2 (on the swing leg) and u1 = −Q3 − Q2 (the torso reacts to both).
θ̇_d = 0.

Actor. A three-layer perceptron (input, tanh hidden, tanh output) maps the post-impact state
to the desired angles (θ2_d, θ3_d) = max_target_rad · μ, held for that walking step: the
paper's agent "alternates the control constants in each step". Exploration adds Gaussian
noise of std σ (decaying linearly) to μ. The gains stay fixed: the desired values alone are
enough to walk, and fewer outputs learn faster. An untrained actor outputs μ ≈ 0 — swing leg
vertical, torso upright — which never puts the swing foot ahead, so the robot falls.

Critic. A three-layer perceptron (tanh hidden, linear output) learns V(s) by TD(0); its TD
error δ = r + γ V(s') − V(s) updates both nets online after every walking step, the actor
along δ σ²∇ log π(a|s) = δ (a − μ) (Gaussian policy, natural-gradient scaling). One walking step is one decision, so credit need not
travel through hundreds of control ticks.

Reward (why). Per completed step r = 1 − (rms θ3 over the step / torso_scale_rad)²; a fall
gives −fall_penalty and ends the episode. The paper rewards the torso's closeness to the
vertical; on flat ground, however, an upright torso gives no propulsion (the walker is
powered by leaning the torso forward, which pushes the stance leg on), so a pure torso reward
is maximised by falling early. The +1 per step (survival) makes walking worth it and the
quadratic term keeps the torso as upright as walking allows. torso_scale_rad = 0.8 keeps that
term gentle: with 0.4 (measured, seed 0) it pulled the lean down to the edge where the gait
stops being self-sustaining, and the learned walk collapsed after iteration ~110. No explicit progress term is
needed: a step only counts when the swing foot lands ahead of the stance foot with the stance
leg past min_step_rad, so every rewarded step moves the robot forward.
"""

from __future__ import annotations

import copy
import csv
import dataclasses
import json
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from cpgexp.config import check_range

from cpgexp.biped3.world import MODELS, Biped3Config, Biped3Robot, make_biped3
from cpgexp.biped3.analytic import points

# Typical magnitudes of the post-impact state, so the nets see inputs of order one.
STATE_SCALE = np.array([0.3, 0.3, 0.3, 1.0, 1.0, 1.0])


@dataclass
class NnrlConfig:
    """Actor-critic hyper-parameters, controller gains (eq. 6), reward and evaluation."""

    name: str = "nnrl"
    iterations: int = 150                # training episodes
    quick_iterations: int = 6
    quick_max_steps: int = 8             # walking steps per episode with --quick
    hidden: int = 16                     # hidden units of each perceptron
    actor_lr: float = 0.1
    critic_lr: float = 0.01
    gamma: float = 0.9                   # discount per walking step
    exploration_std: float = 0.15        # σ of the actor's noise at the start (unit outputs)
    exploration_std_final: float = 0.02  # σ at the last iteration (linear decay)
    init_weight_scale: float = 0.1       # actor output-layer init scale: μ starts near 0
    max_target_rad: float = 0.5          # |θ_d| bound
    p_swing: float = 200.0               # N m / rad
    k_swing: float = 20.0                # N m s / rad
    p_torso: float = 500.0
    k_torso: float = 60.0
    torso_scale_rad: float = 0.8         # reward: 1 − (rms torso / this)²
    fall_penalty: float = 2.0
    eval_seeds: int = 5
    eval_seed_offset: int = 1000         # evaluation seeds never seen in training
    eval_models: list[str] = field(default_factory=lambda: ["analytic", "pybullet"])
    walk_steps: int = 20                 # "walks": at least this many steps

    def __post_init__(self) -> None:
        for name, low, high in (("iterations", 1, 1e6), ("quick_iterations", 1, 1e4),
                                ("quick_max_steps", 1, 1e4), ("hidden", 1, 4096),
                                ("eval_seeds", 1, 1000), ("eval_seed_offset", 0, 1e9),
                                ("walk_steps", 1, 1e6)):
            check_range(self, name, low, high)
            if not isinstance(getattr(self, name), int):
                raise ValueError(f"NnrlConfig.{name}={getattr(self, name)!r} must be an integer")
        for name in ("actor_lr", "critic_lr", "exploration_std", "init_weight_scale",
                     "max_target_rad", "torso_scale_rad"):
            check_range(self, name, 0.0, 10.0, low_open=True)
        check_range(self, "gamma", 0.0, 1.0)
        check_range(self, "exploration_std_final", 0.0, self.exploration_std)
        for name in ("p_swing", "k_swing", "p_torso", "k_torso"):
            check_range(self, name, 0.0, 1e5)
        check_range(self, "fall_penalty", 0.0, 1e3)
        bad = [m for m in self.eval_models if m not in MODELS]
        if bad or not self.eval_models:
            raise ValueError(f"NnrlConfig.eval_models={self.eval_models!r} is not valid; "
                             f"valid: a non-empty list of {', '.join(MODELS)}")


# --------------------------------------------------------------------------- controller
def pd_torques(x: np.ndarray, target: np.ndarray, cfg: NnrlConfig) -> np.ndarray:
    """Eq. 6 on (θ2, θ3) with θ̇_d = 0, as motor torques (u1, u2)."""
    q2 = -cfg.p_swing * (x[1] - target[0]) - cfg.k_swing * x[4]
    q3 = -cfg.p_torso * (x[2] - target[1]) - cfg.k_torso * x[5]
    return np.array([-q3 - q2, q2])


# --------------------------------------------------------------------------- perceptrons
class MLP:
    """Three-layer perceptron: input → tanh hidden → output (tanh or linear), manual backprop."""

    def __init__(self, n_in: int, n_hidden: int, n_out: int, rng: np.random.Generator,
                 out_tanh: bool, out_scale: float = 1.0) -> None:
        self.out_tanh = out_tanh
        self.params = {
            "W1": rng.normal(0.0, 1.0 / math.sqrt(n_in), (n_hidden, n_in)),
            "b1": np.zeros(n_hidden),
            "W2": rng.normal(0.0, out_scale / math.sqrt(n_hidden), (n_out, n_hidden)),
            "b2": np.zeros(n_out),
        }

    def forward(self, x: np.ndarray) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray, np.ndarray]]:
        p = self.params
        h = np.tanh(p["W1"] @ x + p["b1"])
        y = p["W2"] @ h + p["b2"]
        if self.out_tanh:
            y = np.tanh(y)
        return y, (x, h, y)

    def backward(self, cache: tuple[np.ndarray, np.ndarray, np.ndarray],
                 dy: np.ndarray) -> dict[str, np.ndarray]:
        """Gradient of dy · y with respect to every parameter."""
        x, h, y = cache
        dz2 = dy * (1.0 - y**2) if self.out_tanh else dy
        dz1 = (self.params["W2"].T @ dz2) * (1.0 - h**2)
        return {"W1": np.outer(dz1, x), "b1": dz1, "W2": np.outer(dz2, h), "b2": dz2}

    def ascend(self, grads: dict[str, np.ndarray], lr: float) -> None:
        for k, g in grads.items():
            self.params[k] += lr * g


def _features(x: np.ndarray) -> np.ndarray:
    return x / STATE_SCALE


# --------------------------------------------------------------------------- one episode
def run_episode(robot: Biped3Robot, actor: MLP, cfg: NnrlConfig, seed: int, max_steps: int,
                rng: np.random.Generator | None = None, sigma: float = 0.0,
                critic: MLP | None = None, record: bool = False) -> dict:
    """Walk until a fall or max_steps heel strikes; learn online if a critic is given.

    Returns the episode's numbers; with record=True also every control tick and every
    post-impact state (the Poincaré section).
    """
    x = robot.reset(seed)
    ret = disc = 0.0
    n_decisions = 0
    deltas: list[float] = []
    targets: list[np.ndarray] = []
    ticks: list[list[float]] = []
    posts = [x.copy()]
    max_torso = abs(x[2])
    fell = False
    while robot.steps < max_steps and not fell:
        s = _features(x)
        mu, a_cache = actor.forward(s)
        a = mu + sigma * rng.standard_normal(mu.shape) if sigma > 0 else mu
        target = cfg.max_target_rad * a
        targets.append(target)
        torso_sq, n_ticks, impact = 0.0, 0, False
        while not impact and not fell:
            u = pd_torques(x, target, cfg)
            if record:
                ticks.append([robot.time_s, robot.steps, robot.stance_foot_x, *x, *u])
            x, impact = robot.step(u)
            torso_sq += x[2] ** 2
            n_ticks += 1
            max_torso = max(max_torso, abs(x[2]))
            fell = robot.fallen
        if fell:
            r = -cfg.fall_penalty
        else:
            r = 1.0 - (torso_sq / n_ticks) / cfg.torso_scale_rad**2
            posts.append(x.copy())
        disc += cfg.gamma**n_decisions * r
        ret += r
        n_decisions += 1
        if critic is not None:
            v, c_cache = critic.forward(s)
            v_next = 0.0 if fell else critic.forward(_features(x))[0][0]
            delta = r + cfg.gamma * v_next - v[0]
            critic.ascend(critic.backward(c_cache, np.array([delta])), cfg.critic_lr)
            # σ² ∇_μ log π = a − μ: the natural gradient of the Gaussian mean, so the step
            # size does not grow as σ decays (with 1/σ² it did, and the learned gait collapsed).
            actor.ascend(actor.backward(a_cache, delta * (a - mu)), cfg.actor_lr)
            deltas.append(abs(delta))
    out = {"return": ret, "discounted_return": disc, "steps_walked": robot.steps,
           "fell": fell, "max_abs_torso_rad": max_torso, "distance_m": robot.stance_foot_x,
           "walk_time_s": robot.time_s,
           "mean_swing_target_rad": float(np.mean([t[0] for t in targets])),
           "mean_torso_target_rad": float(np.mean([t[1] for t in targets])),
           "mean_abs_td_error": float(np.mean(deltas)) if deltas else 0.0}
    if record:
        out["ticks"], out["posts"] = ticks, posts
    return out


# --------------------------------------------------------------------------- training
def train(robot_cfg: Biped3Config, learner_cfg: NnrlConfig, seed: int, out_dir: Path,
          quick: bool = False, on_iteration: Callable[[int, dict], None] | None = None) -> dict:
    """Train on robot_cfg.model, evaluate before/after on learner_cfg.eval_models, write out_dir."""
    t0 = time.perf_counter()
    cfg = learner_cfg
    out_dir = Path(out_dir)
    (out_dir / "figures").mkdir(parents=True, exist_ok=True)
    iterations = cfg.quick_iterations if quick else cfg.iterations
    max_steps = min(robot_cfg.max_steps, cfg.quick_max_steps) if quick else robot_cfg.max_steps

    rng = np.random.default_rng(seed)
    actor = MLP(6, cfg.hidden, 2, rng, out_tanh=True, out_scale=cfg.init_weight_scale)
    critic = MLP(6, cfg.hidden, 1, rng, out_tanh=False)
    untrained = copy.deepcopy(actor)

    curve = []
    robot = make_biped3(robot_cfg)
    try:
        for it in range(iterations):
            frac = it / max(iterations - 1, 1)
            sigma = cfg.exploration_std + frac * (cfg.exploration_std_final - cfg.exploration_std)
            ep = run_episode(robot, actor, cfg, seed=seed * 100_003 + it, max_steps=max_steps,
                             rng=rng, sigma=sigma, critic=critic)
            row = {"iteration": it, **ep, "exploration_std": sigma}
            curve.append(row)
            if on_iteration is not None:
                on_iteration(it, row)
    finally:
        robot.close()
    _write_csv(out_dir / "learning_curve.csv", curve)
    np.savez(out_dir / "params.npz", **{f"actor_{k}": v for k, v in actor.params.items()},
             **{f"critic_{k}": v for k, v in critic.params.items()},
             state_scale=STATE_SCALE, max_target_rad=cfg.max_target_rad)

    evaluation, poincare, trajectory = [], [], []
    eval_seeds = [cfg.eval_seed_offset + i for i in range(cfg.eval_seeds)]
    for model in cfg.eval_models:
        robot = make_biped3(dataclasses.replace(robot_cfg, model=model))
        try:
            for phase, net in (("before", untrained), ("after", actor)):
                for s in eval_seeds:
                    ep = run_episode(robot, net, cfg, seed=s, max_steps=max_steps, record=True)
                    evaluation.append({"phase": phase, "model": model, "seed": s,
                                       **{k: ep[k] for k in ("steps_walked", "fell",
                                                              "max_abs_torso_rad", "distance_m",
                                                              "walk_time_s")}})
                    if phase == "after":
                        poincare += _poincare_rows(model, s, ep["posts"])
                    if s == eval_seeds[0]:
                        trajectory += [[phase, model, s, *t] for t in ep["ticks"]]
        finally:
            robot.close()
    _write_csv(out_dir / "evaluation.csv", evaluation)
    _write_csv(out_dir / "poincare.csv", poincare)
    cols = ["phase", "model", "seed", "t_s", "step", "stance_foot_x", "theta1", "theta2",
            "theta3", "dtheta1", "dtheta2", "dtheta3", "u1", "u2"]
    _write_csv(out_dir / "trajectory.csv", [dict(zip(cols, t)) for t in trajectory])
    plot_figures(out_dir, robot_cfg)

    summary = _summary(curve, evaluation, poincare, cfg, max_steps)
    summary["wall_s"] = time.perf_counter() - t0
    (out_dir / "summary.json").write_text(json.dumps(summary, indent=2))
    return summary


def _poincare_rows(model: str, seed: int, posts: list[np.ndarray]) -> list[dict]:
    """Post-impact states and their distances to the previous and to the last one."""
    last = posts[-1]
    rows = []
    for k, x in enumerate(posts):
        d_prev = float(np.linalg.norm(x - posts[k - 1])) if k else float("nan")
        rows.append({"model": model, "seed": seed, "step": k,
                     **{n: float(v) for n, v in zip(("theta1", "theta2", "theta3", "dtheta1",
                                                      "dtheta2", "dtheta3"), x)},
                     "dist_prev": d_prev, "dist_last": float(np.linalg.norm(x - last))})
    return rows


def _summary(curve: list[dict], evaluation: list[dict], poincare: list[dict],
             cfg: NnrlConfig, max_steps: int) -> dict:
    """The numbers the issue's 'Done when' asks for."""
    out: dict = {"iterations": len(curve),
                 "first_full_episode": next((r["iteration"] for r in curve
                                             if r["steps_walked"] >= max_steps), None),
                 "final_return_mean10": float(np.mean([r["return"] for r in curve[-10:]]))}
    for model in cfg.eval_models:
        for phase in ("before", "after"):
            rows = [e for e in evaluation if e["model"] == model and e["phase"] == phase]
            key = f"{phase}_{model}"
            out[f"{key}_walked"] = sum(e["steps_walked"] >= cfg.walk_steps for e in rows)
            out[f"{key}_fell"] = sum(e["fell"] for e in rows)
            out[f"{key}_steps"] = [e["steps_walked"] for e in rows]
            out[f"{key}_max_abs_torso_rad"] = max(e["max_abs_torso_rad"] for e in rows)
        d = [[p["dist_prev"] for p in poincare if p["model"] == model and p["seed"] == s
              and p["step"] > 0] for s in sorted({p["seed"] for p in poincare})]
        ratios = [b / a for ds in d for a, b in zip(ds[:-1], ds[1:]) if a > 1e-12]
        out[f"poincare_{model}_median_ratio"] = float(np.median(ratios)) if ratios else None
        out[f"poincare_{model}_first_last_dist"] = [[ds[0], ds[-1]] for ds in d if ds]
    return out


def _write_csv(path: Path, rows: list[dict]) -> None:
    with open(path, "w", newline="") as f:
        if not rows:
            return
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


# --------------------------------------------------------------------------- figures
def plot_figures(out_dir: Path, robot_cfg: Biped3Config | None = None) -> None:
    """Learning curve, torso portrait and stick figures, drawn from the CSVs in out_dir."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pandas as pd

    out_dir = Path(out_dir)
    fig_dir = out_dir / "figures"
    fig_dir.mkdir(exist_ok=True)
    p = (robot_cfg or Biped3Config()).params

    curve = pd.read_csv(out_dir / "learning_curve.csv")
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(curve["iteration"], curve["discounted_return"], label="discounted return")
    ax.plot(curve["iteration"], curve["return"], alpha=0.6, label="return")
    ax.set_xlabel("iteration (episode)")
    ax.set_ylabel("reward")
    ax2 = ax.twinx()
    ax2.plot(curve["iteration"], curve["steps_walked"], color="grey", lw=0.8, ls=":")
    ax2.set_ylabel("steps walked", color="grey")
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(fig_dir / "learning_curve.png", dpi=120)
    plt.close(fig)

    traj = pd.read_csv(out_dir / "trajectory.csv")
    fig, ax = plt.subplots(figsize=(5, 4))
    for (phase, model), g in traj.groupby(["phase", "model"]):
        ax.plot(g["theta3"], g["dtheta3"], lw=0.8, alpha=1.0 if phase == "after" else 0.4,
                label=f"{phase}, {model}")
    ax.set_xlabel("torso angle θ3 [rad]")
    ax.set_ylabel("torso rate θ̇3 [rad/s]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(fig_dir / "torso_portrait.png", dpi=120)
    plt.close(fig)

    walk = traj[traj["phase"] == "after"]
    walk = walk[walk["model"] == walk["model"].iloc[0]] if len(walk) else walk
    fig, ax = plt.subplots(figsize=(10, 2.8))
    for i in range(0, len(walk), 20):
        row = walk.iloc[i]
        th = row[["theta1", "theta2", "theta3"]].to_numpy(dtype=float)
        pts = points(p, th, foot=np.array([row["stance_foot_x"], 0.0]))
        for a, b, color in (("stance_foot", "hip", "C0"), ("hip", "swing_foot", "C1"),
                            ("hip", "torso", "k")):
            ax.plot([pts[a][0], pts[b][0]], [pts[a][1], pts[b][1]], color=color, lw=0.8)
    ax.axhline(0.0, color="grey", lw=0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_title("after training (stance leg blue, swing leg orange, torso black)")
    fig.tight_layout()
    fig.savefig(fig_dir / "stick_figures.png", dpi=120)
    plt.close(fig)
