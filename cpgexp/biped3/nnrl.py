"""Neural-network actor-critic (NNRL) walking control of the 3-link biped (paper biped-3link-nnrl.md).

Read top to bottom: controller (eq. 6) → the two perceptrons → one episode → train() →
summary; the config is cpgexp.schema.NnrlConfig. Figures: cpgexp.biped3.figures draws them from the
CSVs this module logs.

Controller (eq. 6). u = −P(θ − θ_d) − K(θ̇ − θ̇_d) with P = diag(0, p_swing, p_torso) and
K = diag(0, k_swing, k_torso): the unactuated stance angle θ1 gets no gain, as in the paper's
diag(0, 0, p2, p3). The result is a generalized force on (θ2, θ3); the two motor torques that
produce exactly it are u2 = Q2 (on the swing leg) and u1 = −Q3 − Q2 (the torso reacts to both).
θ̇_d = 0.

Actor. A three-layer perceptron (input, tanh hidden, tanh output) maps the post-impact state
to its decision for that walking step, held until the next heel strike (the paper's agent
"alternates the control constants in each step"):
- learn_gains=false: the desired angles (θ2_d, θ3_d) = max_target_rad · a, fixed gains;
- learn_gains=true: the four gains (p_swing, k_swing, p_torso, k_torso), each its nominal
  value times softplus(GAIN_SLOPE · a)/ln 2, bounded by max_gain_factor (a = 0 gives the
  nominal gains), together with θ_d (learn_targets=true) or with θ_d held at
  fixed_targets_rad.
Exploration adds Gaussian noise of std σ to the tanh output μ (schedule: decay_fraction).
An untrained actor outputs μ ≈ 0 — swing leg vertical, torso upright — which never puts the
swing foot ahead, so the robot falls.

Schedule (the defaults), from the mechanism that stopped learner seeds 3 and 4: an actor
rate of 0.1 times TD errors of about 2 at falls the critic did not yet predict jumped the
policy into a region where it always falls; there the critic predicted the fall, |δ| and
the episode-count σ shrank, and learning froze. So: a lower actor rate (0.03), a critic
warm-up (only the critic learns for the first episodes), σ held until a noise-free check
episode walks every step (then decaying, and restored if walking is lost), and training
until stable — a run of full checks — with a cap.

Critic. A three-layer perceptron (tanh hidden, linear output) learns V(s) by TD(0); its TD
error δ = r + γ V(s') − V(s) updates both nets online after every walking step. The actor
follows δ (a − μ) = δ σ² ∇_μ log π(a|s): the plain policy gradient, scaled by σ² so the step
size does not grow as σ decays (with the unscaled 1/σ² it did, and the learned gait
collapsed). That scaled gradient is the natural gradient with respect to the mean action μ
(the Gaussian's Fisher information in μ is I/σ²), not with respect to the network weights,
so this is not a natural-gradient method. One walking step is one decision, so credit need
not travel through hundreds of control ticks.

Objective (learner.objective).
- torso (default, the paper's: "minimize the angle between the torso and the vertical"):
  every control tick earns −θ3², averaged over the step's ticks, so a step's reward is
  −(rms θ3 over the step)²; a fall ends the episode with −fall_penalty. Averaging, not
  summing: an episode is a number of steps, and a sum (or ∫θ3² dt) over it pays for fewer
  ticks when the steps are shorter, so it rewards walking fast — measured (seed 0), the
  summed objective learned to lean the torso 0.51 rad, the bound of θ_d. A fall must cost
  more than walking on does (without the penalty, ending the episode early would be the
  best way to stop paying): 2 is more than 30 steps at a 0.25 rad lean cost.
- survival (the earlier reward, kept for comparison): per completed step
  1 − (rms θ3 / torso_scale_rad)², a fall −fall_penalty. The +1 per step dominates, so the
  learned gait leans as far as walking likes.
A step only counts when the swing leg is ahead and the stance leg past min_step_rad, so
every counted step moves the robot forward.
"""

from __future__ import annotations

import copy
import dataclasses
import math
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from cpgexp.biped3.world import Biped3Robot, make_biped3
from cpgexp.learning import EVALUATION_STREAM, CsvLog, episode_streams
from cpgexp.schema import NNRL_GAINS as GAINS
from cpgexp.schema import NnrlConfig

if TYPE_CHECKING:
    from cpgexp.config import ExperimentConfig

ROBOT = "biped3"
GAIN_SLOPE = 2.0  # softplus(2a)/ln 2: a = ±1 gives 3.1 / 0.18 times the nominal gain
# Typical magnitudes of the post-impact state, so the nets see inputs of order one.
STATE_SCALE = np.array([0.3, 0.3, 0.3, 1.0, 1.0, 1.0])


# --------------------------------------------------------------------------- controller
def decision(a: np.ndarray, cfg: NnrlConfig) -> tuple[np.ndarray, np.ndarray]:
    """The actor's output a as (gains (p_swing, k_swing, p_torso, k_torso), θ_d (swing, torso))."""
    nominal = np.array([getattr(cfg, g) for g in GAINS])
    if not cfg.learn_gains:
        return nominal, cfg.max_target_rad * a
    factor = np.logaddexp(0.0, GAIN_SLOPE * a[:4]) / math.log(2.0)
    gains = nominal * np.minimum(factor, cfg.max_gain_factor)
    target = cfg.max_target_rad * a[4:6] if cfg.learn_targets else np.asarray(cfg.fixed_targets_rad)
    return gains, target


def pd_torques(x: np.ndarray, target: np.ndarray, gains: np.ndarray) -> np.ndarray:
    """Eq. 6 on (θ2, θ3) with θ̇_d = 0, as motor torques (u1, u2)."""
    p2, k2, p3, k3 = gains
    q2 = -p2 * (x[1] - target[0]) - k2 * x[4]
    q3 = -p3 * (x[2] - target[1]) - k3 * x[5]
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
def _flat(net: MLP) -> np.ndarray:
    return np.concatenate([v.ravel() for v in net.params.values()])


def run_episode(robot: Biped3Robot, actor: MLP, cfg: NnrlConfig, seed: int, max_steps: int,
                rng: np.random.Generator | None = None, sigma: float = 0.0,
                critic: MLP | None = None, record: bool = False, learn_actor: bool = True) -> dict:
    """Walk until a fall or max_steps heel strikes; learn online if a critic is given
    (the actor too unless learn_actor is false: the critic's warm-up).

    Returns the episode's numbers; with record=True also every control tick (torques as
    applied, after clipping) and every post-impact state (the Poincaré section).
    """
    obs = robot.reset(seed)
    x = obs.state
    ret = disc = 0.0
    n_decisions = 0
    deltas: list[float] = []
    decisions: list[np.ndarray] = []
    ticks: list[list[float]] = []
    posts = [x.copy()]
    torso_sq_all, n_all = 0.0, 0
    max_torso = abs(x[2])
    actor_before = _flat(actor)
    critic_before = _flat(critic) if critic is not None else None
    while obs.steps < max_steps and not obs.fallen:
        s = _features(x)
        mu, a_cache = actor.forward(s)
        a = mu + sigma * rng.standard_normal(mu.shape) if sigma > 0 else mu
        gains, target = decision(a, cfg)
        decisions.append(np.concatenate([gains, target]))
        torso_sq, n_ticks = 0.0, 0
        while True:
            obs = robot.step(pd_torques(x, target, gains))
            x = obs.state
            if record:
                ticks.append([obs.time_s, obs.steps, obs.stance_foot_x, *x, *obs.torques])
            if obs.fallen:
                break
            torso_sq += x[2] ** 2
            n_ticks += 1
            max_torso = max(max_torso, abs(x[2]))
            if obs.impact:
                break
        torso_sq_all += torso_sq
        n_all += n_ticks
        mean_sq = torso_sq / max(n_ticks, 1)
        if obs.fallen:
            r = -cfg.fall_penalty - (mean_sq if cfg.objective == "torso" else 0.0)
        elif cfg.objective == "torso":
            r = -mean_sq
        else:
            r = 1.0 - mean_sq / cfg.torso_scale_rad**2
        if not obs.fallen:
            posts.append(x.copy())
        disc += cfg.gamma**n_decisions * r
        ret += r
        n_decisions += 1
        if critic is not None:
            v, c_cache = critic.forward(s)
            v_next = 0.0 if obs.fallen else critic.forward(_features(x))[0][0]
            delta = r + cfg.gamma * v_next - v[0]
            critic.ascend(critic.backward(c_cache, np.array([delta])), cfg.critic_lr)
            if learn_actor:
                actor.ascend(actor.backward(a_cache, delta * (a - mu)), cfg.actor_lr)
            deltas.append(abs(delta))
    chosen = np.mean(decisions, axis=0)
    out = {"return": ret, "discounted_return": disc, "steps_walked": obs.steps,
           "fell": obs.fallen, "rms_torso_rad": math.sqrt(torso_sq_all / max(n_all, 1)),
           "max_abs_torso_rad": max_torso, "distance_m": obs.stance_foot_x,
           "walk_time_s": obs.time_s,
           **{f"mean_{g}": float(v) for g, v in zip(GAINS, chosen[:4])},
           "mean_swing_target_rad": float(chosen[4]), "mean_torso_target_rad": float(chosen[5]),
           "mean_abs_td_error": float(np.mean(deltas)) if deltas else 0.0,
           "actor_dw": float(np.linalg.norm(_flat(actor) - actor_before)),
           "critic_dw": (float(np.linalg.norm(_flat(critic) - critic_before))
                         if critic is not None else 0.0)}
    if record:
        out["ticks"], out["posts"] = ticks, posts
    return out


# --------------------------------------------------------------------------- training
EVALUATION_COLUMNS = ("steps_walked", "fell", "rms_torso_rad", "max_abs_torso_rad", "distance_m",
                      "walk_time_s")
TICK_COLUMNS = ("t_s", "step", "stance_foot_x", "theta1", "theta2", "theta3", "dtheta1",
                "dtheta2", "dtheta3", "u1", "u2")


def train(cfg: ExperimentConfig, out_dir: Path, log: CsvLog, video: Path | None = None) -> dict:
    """Train on cfg.robot.model, evaluate before/after on learner.eval_models; log every table.

    Tables: learning_curve (one row per episode: returns, steps, torso statistics, the mean
    decision, ‖Δw‖ of actor and critic), evaluation, poincare, trajectory (one evaluation
    seed per phase and model, torques as applied). params.npz holds the trained nets.
    video: the final evaluation episode (the last model and start, after training).
    """
    robot_cfg, lc = cfg.robot, cfg.learner
    max_steps = robot_cfg.max_steps
    # --- seeding: the only place randomness enters (see cpgexp.learning) ----------------
    init_rng = np.random.default_rng(cfg.seed)                     # initial weights
    train_streams = lambda k: episode_streams(cfg.seed, k)         # noqa: E731 world seed, noise
    eval_streams = lambda e: episode_streams(EVALUATION_STREAM, e)  # noqa: E731
    # ------------------------------------------------------------------------------------
    actor = MLP(6, lc.hidden, lc.outputs, init_rng, out_tanh=True, out_scale=lc.init_weight_scale)
    critic = MLP(6, lc.hidden, 1, init_rng, out_tanh=False)
    untrained = copy.deepcopy(actor)

    curve: list[dict] = []
    checks: list[float] = []
    first_full: int | None = None
    robot = make_biped3(robot_cfg)
    try:
        for k in range(lc.episodes):
            decayed = decay_fraction(lc, k, first_full)
            sigma = lc.exploration_std + decayed * (lc.exploration_std_final - lc.exploration_std)
            world_seed, noise = train_streams(k)
            ep = run_episode(robot, actor, lc, world_seed, max_steps, noise, sigma, critic,
                             learn_actor=k >= lc.critic_warmup_episodes)
            check = math.nan
            if lc.check_every and (k + 1) % lc.check_every == 0:
                check = float(_full(run_episode(robot, actor, lc, world_seed, max_steps), max_steps))
                checks.append(check)
            row = {"episode": k + 1, **ep, "exploration_std": sigma, "check_full": check}
            curve.append(row)
            log("learning_curve", **row)
            if first_full is None and check == 1.0:
                first_full = k
            elif check == 0.0:  # walking lost: explore again (σ back to its start value)
                first_full = None
            if decayed >= 1.0 and _stable(checks, lc.stable_checks):
                break
    finally:
        robot.close()
    np.savez(Path(out_dir) / "params.npz", **{f"actor_{k}": v for k, v in actor.params.items()},
             **{f"critic_{k}": v for k, v in critic.params.items()},
             state_scale=STATE_SCALE, max_target_rad=lc.max_target_rad)

    evaluation, poincare = [], []
    for model in lc.eval_models:
        robot = make_biped3(dataclasses.replace(robot_cfg, model=model))
        try:
            for phase, net in (("before", untrained), ("after", actor)):
                for e in range(lc.evaluation_seeds):
                    ep = run_episode(robot, net, lc, eval_streams(e)[0], max_steps, record=True)
                    row = {"phase": phase, "model": model, "seed": e,
                           **{k: ep[k] for k in EVALUATION_COLUMNS}}
                    evaluation.append(row)
                    log("evaluation", **row)
                    if phase == "after":
                        for p in _poincare_rows(model, e, ep["posts"]):
                            poincare.append(p)
                            log("poincare", **p)
                    if e == 0:
                        for t in ep["ticks"]:
                            log("trajectory", phase=phase, model=model, seed=e,
                                **dict(zip(TICK_COLUMNS, t)))
                final = (model, e, ep["ticks"])
        finally:
            robot.close()
    if video is not None:
        from cpgexp.biped3.video import write_biped_video

        model, e, ticks = final
        write_biped_video(video, ticks, robot_cfg,
                          f"after training, learner seed {cfg.seed}, {model}, start {e}")
    return _summary(curve, evaluation, poincare, lc, max_steps)


def decay_fraction(cfg: NnrlConfig, episode: int, first_full: int | None) -> float:
    """How far σ has decayed (0 → 1) at 0-based training episode `episode`.

    episodes: linearly over all episodes (the earlier schedule: σ shrinks on a policy that
    still always falls, and with it the actor's step, which froze learning). check: σ is
    held until the noise-free check after episode `first_full` walked every step, then
    decays over exploration_decay_episodes while the checks keep walking (a failed check
    resets first_full), so exploration lasts until walking is found and kept (a noisy
    episode need not walk all steps for that: σ = 0.15 alone can trip the robot)."""
    if cfg.exploration_schedule == "episodes":
        return episode / max(cfg.episodes - 1, 1)
    if first_full is None:
        return 0.0
    return min((episode - first_full) / cfg.exploration_decay_episodes, 1.0)


def _full(ep: dict, max_steps: int) -> bool:
    return ep["steps_walked"] >= max_steps and not ep["fell"]


def _stable(checks: list[float], window: int) -> bool:
    """Train until stable (the paper: learning continues until the robot retains its
    stability): the last `window` noise-free checks all walked every step; 0 never stops."""
    return window > 0 and len(checks) >= window and all(c == 1.0 for c in checks[-window:])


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
    """The numbers the issue's 'Done when' asks for; `walked` = walk_steps (capped by the
    episode's max_steps) without a fall, so a --quick run's 10-step episodes can count.

    A number that cannot be read is NaN, never left out: first_full_episode when no training
    episode walked them all, the Poincaré ratio when no evaluation episode walked (a falling
    episode's few post-impact states say nothing about a limit cycle)."""
    walk_steps = min(cfg.walk_steps, max_steps)
    last = curve[-10:]
    out: dict = {"objective": cfg.objective, "learn_gains": cfg.learn_gains,
                 "episodes": len(curve), "walk_steps": walk_steps,
                 "stable": _stable([r["check_full"] for r in curve
                                    if not math.isnan(r["check_full"])], cfg.stable_checks),
                 "first_full_check_episode": next((r["episode"] for r in curve
                                                   if r["check_full"] == 1.0), math.nan),
                 "first_full_episode": next((r["episode"] for r in curve if _full(r, max_steps)),
                                            math.nan),
                 "final_return_mean10": float(np.mean([r["return"] for r in last])),
                 "final_discounted_return_mean10": float(np.mean([r["discounted_return"]
                                                                  for r in last])),
                 "final_steps_mean10": float(np.mean([r["steps_walked"] for r in last]))}
    for model in cfg.eval_models:
        walking = set()
        for phase in ("before", "after"):
            rows = [e for e in evaluation if e["model"] == model and e["phase"] == phase]
            key = f"{phase}_{model}"
            walks = [e["steps_walked"] >= walk_steps and not e["fell"] for e in rows]
            out[f"{key}_walked"] = sum(walks)
            out[f"{key}_fell"] = sum(e["fell"] for e in rows)
            out[f"{key}_steps"] = [e["steps_walked"] for e in rows]
            out[f"{key}_rms_torso_rad"] = float(np.mean([e["rms_torso_rad"] for e in rows]))
            out[f"{key}_max_abs_torso_rad"] = float(max(e["max_abs_torso_rad"] for e in rows))
            if phase == "after":
                walking = {e["seed"] for e, w in zip(rows, walks) if w}
        d = [[p["dist_prev"] for p in poincare if p["model"] == model and p["seed"] == s
              and p["step"] > 0] for s in sorted(walking)]
        ratios = [b / a for ds in d for a, b in zip(ds[:-1], ds[1:]) if a > 1e-12]
        out[f"poincare_{model}_median_ratio"] = float(np.median(ratios)) if ratios else math.nan
        out[f"poincare_{model}_episodes"] = len(walking)
    return out
