"""CPG-actor-critic with the natural policy gradient (Makino et al., eq. 1-5), on the looper.

The CPG-coupled system is the robot plus three fixed two-neuron oscillators (body, front legs,
hind legs). The actor is the linear stochastic policy of eq. 5,

    u_1 = θ1 X1 + θ2 X2 + ε1,   X = (x2 − x3 − l, ẋ2 − ẋ3)
    u_2 = θ3 y1 + θ4 y2 + ε2
    u_3 = θ5 y1 + θ6 y2 + ε3,   ε ~ N(0, σ² I),

so θ3..θ6 couple the leg oscillators to the body oscillator and set their phase lag, which
decides whether clamping and stretching add up to forward motion; θ1, θ2 feed the body's
measured stretch back into its own oscillator.

Critic (eq. 3-4): Q(s, u) ≈ w·ψ(s, u) + v·φ(s), with the compatible features
ψ = ∂ ln π/∂θ and a state-value baseline on 49 basis functions. w and v are the LSTD-Q(λ)
solution of the Bellman equation r_t + γ v·φ(s_{t+1}) ≈ w·ψ_t + v·φ(s_t) over one episode
(Peters et al.'s natural actor-critic); w is then the natural policy gradient and θ ← θ + η w.
The reward is ẋ1, the centre link's velocity, measured as its displacement per control period.

How the printed 49-basis-function formula is read:
    φ_{16(i−2)+j}(s) = exp(−3 cos(ω_i − ω_1 + π/16 j) − 1),  i = 2, 3, 4,  j = 1..16,  φ_49 = 1.
Printed literally, the 16 centres are spaced π/16 and cover only half the circle, and each bump
peaks (at e²) where the cosine is −1. We read it as von Mises bumps of concentration 3 with peak
1 tiling the whole circle, φ = exp(3 (cos(ω_i − ω_1 − 2π j/16) − 1)): the same shape, centres
2π/16 apart. ω_1..ω_3 are the oscillators' angles atan2(y_{2i}, y_{2i−1}) (arctan(y_{2i}/y_{2i−1})
as printed, extended to the full circle). The printed ω_4 = arctan((ẋ3 − ẋ2)/(x3 − x2)) has no
offset and stays near 0 (a velocity over a 0.31 m length), so it is read as the phase of the
body's stretch, ω_4 = atan2(X2/Ω, X1), with the same X as the actor and Ω = 2π/2.475 s the
oscillators' angular frequency, which makes a sinusoidal stretch turn at the oscillator's rate
and in its sense (ω_4 − ω_1 is then the stretch's phase lag behind the body oscillator).
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from cpgexp.config import check_range
from cpgexp.cpg.two_neuron import TwoNeuronOscillators, actuator_commands, phases
from cpgexp.looper.world import LooperConfig, LooperWorld

PAPER_INITIAL_THETA = (0.0006, 0.0001, 0.0012, -0.0005, -0.0004, 0.0011)
PAPER_LEARNED_THETA = (0.0007, -0.0064, -0.0027, -0.0011, -0.0102, 0.0017)
OSCILLATOR_PERIOD_S = 2.475  # measured limit cycle of eq. 1 (see cpg/two_neuron.py)
EVALUATION_STREAM = 10_000  # seed-sequence key that keeps evaluation episodes apart from training


@dataclass
class CpgActorCriticConfig:
    """Hyper-parameters of the learner (defaults: the paper's protocol where it gives one)."""

    name: str = "cpg_actor_critic"
    episodes: int = 100
    episode_s: float = 45.0
    learning_rate: float = 1.0
    noise_std: float = 0.1
    discount: float = 0.99
    trace_decay: float = 0.0
    basis_functions: int = 49
    basis_concentration: float = 3.0
    ridge: float = 1e-3
    initial_theta: tuple[float, ...] = PAPER_INITIAL_THETA
    initial_state_std: float = 0.1
    evaluation_seeds: int = 10
    moving_average_episodes: int = 30
    quick_episodes: int = 4
    quick_episode_s: float = 4.0
    quick_evaluation_seeds: int = 5

    def __post_init__(self) -> None:
        self.initial_theta = tuple(float(t) for t in self.initial_theta)
        check_range(self, "episodes", 1, 100_000)
        check_range(self, "episode_s", 0.5, 3600.0)
        check_range(self, "learning_rate", 0.0, 1e3)
        check_range(self, "noise_std", 1e-6, 10.0)
        check_range(self, "discount", 0.0, 1.0)
        check_range(self, "trace_decay", 0.0, 1.0)
        check_range(self, "basis_concentration", 0.01, 100.0)
        check_range(self, "ridge", 0.0, 1e3)
        check_range(self, "initial_state_std", 0.0, 1.0)
        check_range(self, "evaluation_seeds", 1, 1000)
        check_range(self, "moving_average_episodes", 1, 1000)
        check_range(self, "quick_episodes", 1, 100_000)
        check_range(self, "quick_episode_s", 0.5, 3600.0)
        check_range(self, "quick_evaluation_seeds", 1, 1000)
        if self.basis_functions < 4 or (self.basis_functions - 1) % 3 != 0:
            raise ValueError(
                f"learner.basis_functions = {self.basis_functions!r} is invalid; valid: 3k + 1 "
                "for k >= 1 bumps per phase difference (the paper: 49 = 3 x 16 + 1)"
            )
        if len(self.initial_theta) != 6:
            raise ValueError(
                f"learner.initial_theta has {len(self.initial_theta)} values; valid: exactly 6"
            )


# --- actor (eq. 5) -------------------------------------------------------------------------


def actor_features(stretch: np.ndarray, body_oscillator: np.ndarray) -> np.ndarray:
    """The inputs each θ multiplies: (X1, X2, y1, y2, y1, y2)."""
    y1, y2 = body_oscillator
    return np.array([stretch[0], stretch[1], y1, y2, y1, y2], dtype=float)


def policy_mean(theta: np.ndarray, features: np.ndarray) -> np.ndarray:
    """Mean inputs (u1, u2, u3): each oscillator's pair of θ times its pair of features."""
    return (np.asarray(theta) * features).reshape(3, 2).sum(axis=1)


def log_policy(u: np.ndarray, theta: np.ndarray, features: np.ndarray, noise_std: float) -> float:
    """ln π_θ(u | s) of the Gaussian policy."""
    residual = np.asarray(u) - policy_mean(theta, features)
    return float(
        -0.5 * np.sum(residual**2) / noise_std**2 - residual.size * math.log(noise_std * math.sqrt(2 * math.pi))
    )


def compatible_features(
    u: np.ndarray, theta: np.ndarray, features: np.ndarray, noise_std: float
) -> np.ndarray:
    """ψ = ∂ ln π/∂θ: each input's noise ε_k / σ² times the feature its θ multiplies."""
    residual = np.asarray(u) - policy_mean(theta, features)
    return np.repeat(residual, 2) * features / noise_std**2


# --- critic basis (the 49 functions) -------------------------------------------------------


def stretch_state(observation: dict, mean_length_m: float) -> np.ndarray:
    """X = (x2 − x3 − l, ẋ2 − ẋ3) from the measured head (row 1) and tail (row 2) positions."""
    x, v = observation["xyz"][:, 0], observation["velocity"][:, 0]
    return np.array([x[1] - x[2] - mean_length_m, v[1] - v[2]])


def state_phases(oscillator_states: np.ndarray, stretch: np.ndarray) -> np.ndarray:
    """(ω1, ω2, ω3, ω4): the three oscillators' angles and the phase of the body's stretch."""
    frequency = 2.0 * math.pi / OSCILLATOR_PERIOD_S
    robot_phase = math.atan2(stretch[1] / frequency, stretch[0])
    return np.append(phases(oscillator_states), robot_phase)


def basis_functions(omega: np.ndarray, count: int, concentration: float) -> np.ndarray:
    """φ(s): von Mises bumps on ω_i − ω_1 (i = 2, 3, 4) at evenly spaced centres, then 1."""
    bumps = (count - 1) // 3
    centres = 2.0 * math.pi * np.arange(1, bumps + 1) / bumps
    differences = omega[1:4] - omega[0]
    values = np.exp(concentration * (np.cos(differences[:, None] - centres[None, :]) - 1.0))
    return np.append(values.ravel(), 1.0)


# --- natural gradient (eq. 3-4) ------------------------------------------------------------


def lstd_natural_gradient(
    psi: np.ndarray,
    phi: np.ndarray,
    phi_next: np.ndarray,
    rewards: np.ndarray,
    discount: float,
    trace_decay: float,
    ridge: float,
) -> tuple[np.ndarray, np.ndarray]:
    """(w, v) from LSTD-Q(λ) with features [ψ_t, φ(s_t)] and bootstrap γ φ(s_{t+1}).

    Solves Σ_t z_t ([ψ_t, φ_t] − γ [0, φ_{t+1}])ᵀ [w; v] = Σ_t z_t r_t, with eligibility
    z_t = γλ z_{t−1} + [ψ_t, φ_t] and a ridge term (per sample) that settles the near-collinear
    bumps (16 evenly spaced bumps sum to nearly a constant). With γ = 0 this is ordinary least
    squares of r on [ψ, φ], whose w is the natural gradient of a one-step problem.
    """
    samples, n_actor = psi.shape
    current = np.hstack([psi, phi])
    following = np.hstack([np.zeros_like(psi), phi_next])
    traces = np.empty_like(current)
    trace = np.zeros(current.shape[1])
    for t in range(samples):
        trace = discount * trace_decay * trace + current[t]
        traces[t] = trace
    a = traces.T @ (current - discount * following) / samples
    b = traces.T @ rewards / samples
    solution = np.linalg.solve(a + ridge * np.eye(a.shape[0]), b)
    return solution[:n_actor], solution[n_actor:]


# --- episodes ------------------------------------------------------------------------------


@dataclass
class Episode:
    """What one episode measured, and the samples the critic needs."""

    rewards: np.ndarray
    centre_x: np.ndarray  # x1 at t = 0, dt, ..., T
    psi: np.ndarray
    phi: np.ndarray
    phi_next: np.ndarray

    @property
    def distance_m(self) -> float:
        return float(self.centre_x[-1] - self.centre_x[0])

    @property
    def mean_reward(self) -> float:
        return float(np.mean(self.rewards))


def run_episode(
    world: LooperWorld,
    theta: np.ndarray,
    learner_cfg: CpgActorCriticConfig,
    steps: int,
    seed_sequence: np.random.SeedSequence,
) -> Episode:
    """One episode of the stochastic policy π_θ from a seeded random small CPG state."""
    cfg = learner_cfg
    world_seed, cpg_seed = seed_sequence.spawn(2)
    rng = np.random.default_rng(cpg_seed)
    observation = world.reset(int(world_seed.generate_state(1)[0]))
    dt = world.config.control_dt
    oscillators = TwoNeuronOscillators(rng.normal(0.0, cfg.initial_state_std, size=(2, 3)), dt)
    length = world.mean_head_tail_length_m

    rewards, centre_x = np.empty(steps), np.empty(steps + 1)
    psi = np.empty((steps, 6))
    phi = np.empty((steps, cfg.basis_functions))
    phi_next = np.empty_like(phi)
    centre_x[0] = observation["xyz"][0, 0]
    stretch = stretch_state(observation, length)
    features_now = basis_functions(
        state_phases(oscillators.states, stretch), cfg.basis_functions, cfg.basis_concentration
    )
    for t in range(steps):
        features = actor_features(stretch, oscillators.states[:, 0])
        u = policy_mean(theta, features) + rng.normal(0.0, cfg.noise_std, size=3)
        psi[t] = compatible_features(u, theta, features, cfg.noise_std)
        phi[t] = features_now
        observation = world.step(actuator_commands(oscillators.step(u)))
        centre_x[t + 1] = observation["xyz"][0, 0]
        rewards[t] = (centre_x[t + 1] - centre_x[t]) / dt
        stretch = stretch_state(observation, length)
        features_now = basis_functions(
            state_phases(oscillators.states, stretch), cfg.basis_functions, cfg.basis_concentration
        )
        phi_next[t] = features_now
    return Episode(rewards, centre_x, psi, phi, phi_next)


# --- summaries and files -------------------------------------------------------------------


def centred_moving_average(values: np.ndarray, window: int) -> np.ndarray:
    """Mean over a window centred on each episode (shrunk at the ends).

    Centred, not trailing, so the smoothed curve does not lag the raw one by half a window
    when we read off when learning happened.
    """
    values = np.asarray(values, dtype=float)
    half_before, half_after = (window - 1) // 2, window // 2
    cumulative = np.concatenate([[0.0], np.cumsum(values)])
    index = np.arange(values.size)
    low = np.maximum(index - half_before, 0)
    high = np.minimum(index + half_after + 1, values.size)
    return (cumulative[high] - cumulative[low]) / (high - low)


def episode_reaching_fraction_of_plateau(smoothed: np.ndarray, fraction: float = 0.9) -> int | None:
    """First episode (1-based) where the smoothed curve reaches `fraction` of its plateau.

    Plateau: mean of the last 10 smoothed values. None if the plateau is not positive
    (no forward progress to reach a fraction of).
    """
    plateau = float(np.mean(smoothed[-10:]))
    if plateau <= 0.0:
        return None
    return int(np.flatnonzero(smoothed >= fraction * plateau)[0]) + 1


def _write_figures(out_dir: Path, curve_csv: Path, trace_csv: Path, window: int) -> None:
    """Fig. 3 and Fig. 4 style figures, drawn from the saved CSVs only."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pandas as pd

    figures = out_dir / "figures"
    figures.mkdir(parents=True, exist_ok=True)

    curve = pd.read_csv(curve_csv)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(curve["episode"], curve["mean_reward"], ".", color="0.6", label="episode")
    smoothed = centred_moving_average(curve["mean_reward"].to_numpy(), window)
    ax.plot(curve["episode"], smoothed, color="C0", label=f"{window}-episode moving average")
    ax.set_xlabel("learning episode")
    ax.set_ylabel("average reward (m/s)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(figures / "learning_curve.png", dpi=120)
    plt.close(fig)

    trace = pd.read_csv(trace_csv)
    fig, ax = plt.subplots(figsize=(6, 4))
    for (phase, seed), group in trace.groupby(["phase", "seed"]):
        color = "C3" if phase == "before" else "C0"
        label = f"{phase} learning" if seed == trace["seed"].min() else None
        ax.plot(group["time_s"], group["x1_m"], color=color, alpha=0.8, label=label)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("x1, centre link (m)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(figures / "x1_before_after.png", dpi=120)
    plt.close(fig)


def _write_csv(path: Path, header: list[str], rows: list[list]) -> None:
    with path.open("w") as f:
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(repr(v) if isinstance(v, float) else str(v) for v in row) + "\n")


# --- training ------------------------------------------------------------------------------


def train(
    robot_cfg: LooperConfig,
    learner_cfg: CpgActorCriticConfig,
    seed: int,
    out_dir: Path,
    quick: bool = False,
    on_episode: Callable[[int, dict], None] | None = None,
) -> dict:
    """Learn θ for `episodes` episodes, evaluate π_θ before and after, write results to out_dir.

    Evaluation runs the stochastic policy π_θ that was trained (noise on), so its rewards are
    comparable with the learning curve. Training episode k uses seed sequence (seed, k); evaluation seed e uses
    (EVALUATION_STREAM, e) for both policies, so before and after face the same starts and
    every learner seed is evaluated on the same ones. `quick` caps the run at the config's
    quick_episodes episodes of quick_episode_s s and quick_evaluation_seeds, for smoke tests.
    """
    if learner_cfg.episode_s > robot_cfg.episode_s:
        raise ValueError(
            f"learner.episode_s = {learner_cfg.episode_s} exceeds robot.episode_s = "
            f"{robot_cfg.episode_s}, the world's time limit"
        )
    episodes, episode_s, evaluation_seeds = (
        learner_cfg.episodes, learner_cfg.episode_s, learner_cfg.evaluation_seeds
    )
    if quick:
        episodes = min(episodes, learner_cfg.quick_episodes)
        episode_s = min(episode_s, learner_cfg.quick_episode_s)
        evaluation_seeds = min(evaluation_seeds, learner_cfg.quick_evaluation_seeds)
    steps = int(round(episode_s * robot_cfg.control_hz))
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)

    world = LooperWorld(robot_cfg)
    try:
        theta = np.array(learner_cfg.initial_theta, dtype=float)
        curve_rows = []
        for episode in range(episodes):
            result = run_episode(world, theta, learner_cfg, steps, np.random.SeedSequence([seed, episode]))
            w, _ = lstd_natural_gradient(
                result.psi, result.phi, result.phi_next, result.rewards,
                learner_cfg.discount, learner_cfg.trace_decay, learner_cfg.ridge,
            )
            row = {"episode": episode + 1, "mean_reward": result.mean_reward, "distance_m": result.distance_m}
            row.update({f"theta_{i + 1}": float(t) for i, t in enumerate(theta)})
            curve_rows.append(row)
            theta = theta + learner_cfg.learning_rate * w
            if on_episode is not None:
                on_episode(episode, row)

        evaluation_rows, trace_rows = [], []
        for phase, policy in (("before", np.array(learner_cfg.initial_theta)), ("after", theta)):
            for e in range(evaluation_seeds):
                result = run_episode(
                    world, policy, learner_cfg, steps, np.random.SeedSequence([EVALUATION_STREAM, e])
                )
                evaluation_rows.append([phase, e, result.distance_m, result.mean_reward])
                times = np.arange(steps + 1) * robot_cfg.control_dt
                trace_rows += [[phase, e, float(t), float(x)] for t, x in zip(times, result.centre_x)]
    finally:
        world.close()

    curve_header = ["episode", "mean_reward", "distance_m"] + [f"theta_{i}" for i in range(1, 7)]
    _write_csv(out_dir / "learning_curve.csv", curve_header, [[r[k] for k in curve_header] for r in curve_rows])
    _write_csv(out_dir / "evaluation.csv", ["phase", "seed", "distance_m", "mean_reward"], evaluation_rows)
    _write_csv(out_dir / "evaluation_x1.csv", ["phase", "seed", "time_s", "x1_m"], trace_rows)

    rewards = np.array([r["mean_reward"] for r in curve_rows])
    smoothed = centred_moving_average(rewards, learner_cfg.moving_average_episodes)
    distances = {p: [r[2] for r in evaluation_rows if r[0] == p] for p in ("before", "after")}
    summary = {
        "seed": seed,
        "quick": quick,
        "episodes": episodes,
        "episode_s": episode_s,
        "theta_initial": list(learner_cfg.initial_theta),
        "theta_learned": theta.tolist(),
        "theta_paper_learned": list(PAPER_LEARNED_THETA),
        "mean_reward_first_10": float(np.mean(rewards[:10])),
        "mean_reward_last_10": float(np.mean(rewards[-10:])),
        "episode_90pct_plateau": episode_reaching_fraction_of_plateau(smoothed),
        "evaluation_distance_before_m": float(np.mean(distances["before"])),
        "evaluation_distance_after_m": float(np.mean(distances["after"])),
    }
    params = {
        **summary,
        "robot": dataclasses.asdict(robot_cfg),
        "learner": {**dataclasses.asdict(learner_cfg), "initial_theta": list(learner_cfg.initial_theta)},
    }
    (out_dir / "params.json").write_text(json.dumps(params, indent=2) + "\n")
    _write_figures(out_dir, out_dir / "learning_curve.csv", out_dir / "evaluation_x1.csv",
                   learner_cfg.moving_average_episodes)
    return summary
