"""Compose, validate and hash experiment configurations.

Hydra's Compose API reads conf/ and applies the override grammar; each composed group is
then merged into the dataclass schema of the chosen option (unknown keys and wrong types
fail there) and instantiated, so `__post_init__` range checks run. Every failure becomes
one ConfigError whose message names the bad value and, where there is a list, the valid
choices.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from dataclasses import dataclass, field
from typing import Any, Optional

from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from cpgexp.resources import conf_dir

LEGS = ("RF", "RH", "LF", "LH")


class ConfigError(ValueError):
    """A bad configuration value; the message is meant for the user, verbatim."""


def check_range(obj: Any, name: str, low: float | None = None, high: float | None = None,
                low_open: bool = False) -> None:
    """Raise ConfigError naming `obj.name` and the valid interval when it lies outside."""
    value = getattr(obj, name)
    if not isinstance(value, (int, float)) or isinstance(value, bool):
        raise ConfigError(f"{type(obj).__name__}.{name}={value!r} is not a number")
    too_low = low is not None and (value <= low if low_open else value < low)
    too_high = high is not None and value > high
    if too_low or too_high:
        lo = "-inf" if low is None else f"{low:g}"
        hi = "inf" if high is None else f"{high:g}"
        bracket = "(" if low_open else "["
        raise ConfigError(f"{type(obj).__name__}.{name}={value!r} is out of range; "
                          f"valid: {bracket}{lo}, {hi}]")


# --------------------------------------------------------------------------- robot
@dataclass
class QuadrupedConfig:
    """Lilibot-like quadruped and its motor mapping θ = α o + β (eq. 3), radians.

    With `stance_phase_deg` set, the map is designed from the foot path instead (stance
    centred at that CPG phase, `stride_m`, `lift_m`, `stance_depth_m`; cpgexp.quadruped.gait_design)
    and the explicit gains and offsets are not used.
    """

    name: str = "quadruped"
    urdf: str = "urdf/quadruped.urdf"
    hip1_rad: float = 0.0
    stance_phase_deg: Optional[float] = None
    stride_m: float = 0.047
    lift_m: float = 0.02
    stance_depth_m: float = 0.134
    front_hip2_gain: float = 0.0
    front_hip2_offset: float = 0.0
    front_knee_gain: float = 0.0
    front_knee_offset: float = 0.0
    hind_hip2_gain: float = 0.0
    hind_hip2_offset: float = 0.0
    hind_knee_gain: float = 0.0
    hind_knee_offset: float = 0.0
    max_torque_nm: float = 4.1
    max_speed_rad_s: float = 4.8
    servo_gain_per_s: float = 20.4
    velocity_gain: float = 1.0
    foot_friction: float = 0.8
    foot_stiffness_n_m: float = 0.0
    foot_damping_n_s_m: float = 0.0
    grf_filter: float = 1.0
    grf_sensing: str = "normal"  # normal: contact normal force; magnitude: |force vector|
    release_height_m: float = 0.02

    def __post_init__(self) -> None:
        if self.stance_phase_deg is not None:
            check_range(self, "stance_phase_deg", -360.0, 360.0)
        check_range(self, "stride_m", 0.0, 0.12, low_open=True)
        check_range(self, "lift_m", 0.0, 0.06)
        check_range(self, "stance_depth_m", 0.05, 0.155)
        check_range(self, "max_torque_nm", 0.0, 50.0, low_open=True)
        check_range(self, "max_speed_rad_s", 0.0, 100.0, low_open=True)
        check_range(self, "servo_gain_per_s", 0.0, 10000.0, low_open=True)
        check_range(self, "velocity_gain", 0.0, 10.0)
        check_range(self, "foot_friction", 0.0, 5.0)
        check_range(self, "foot_stiffness_n_m", 0.0, 1e7)
        check_range(self, "foot_damping_n_s_m", 0.0, 1e5)
        check_range(self, "grf_filter", 0.0, 1.0, low_open=True)
        if self.grf_sensing not in ("normal", "magnitude"):
            raise ConfigError(f"robot.grf_sensing={self.grf_sensing!r} is unknown; "
                              "valid: normal, magnitude")
        if (self.foot_stiffness_n_m > 0) != (self.foot_damping_n_s_m > 0):
            raise ConfigError("robot.foot_stiffness_n_m and robot.foot_damping_n_s_m go together: "
                              "set both > 0 (a compliant foot pad) or both 0 (rigid contact)")
        check_range(self, "release_height_m", 0.0, 0.5)
        for joint in ("hip2", "knee"):
            for end in ("front", "hind"):
                check_range(self, f"{end}_{joint}_gain", -1.5, 1.5)
                check_range(self, f"{end}_{joint}_offset", -2.0, 2.0)


# --------------------------------------------------------------------------- cpg
@dataclass
class SO2Config:
    """W = [[diagonal, base+MI], [-(base+MI), diagonal]], b = bias (eq. 4-5)."""

    name: str = "so2"
    mi: float = 0.08
    base: float = 0.18
    diagonal: float = 1.4
    bias: float = 0.01

    def __post_init__(self) -> None:
        check_range(self, "mi", -0.18, 5.0)
        check_range(self, "diagonal", 0.0, 5.0, low_open=True)


# --------------------------------------------------------------------------- feedback
@dataclass
class PhaseModulationConfig:
    """PM (eq. 6): gain γ, dimensionless."""

    name: str = "pm"
    gain: float = 0.36

    def __post_init__(self) -> None:
        check_range(self, "gain", 0.0, 10.0)


@dataclass
class PhaseResetConfig:
    """PR (eq. 7-8): threshold factor F_t, in units of mg/4."""

    name: str = "pr"
    threshold: float = 0.64

    def __post_init__(self) -> None:
        check_range(self, "threshold", 0.0, 10.0)


@dataclass
class NoFeedbackConfig:
    name: str = "none"


# --------------------------------------------------------------------------- scenario
@dataclass
class ScenarioConfig:
    """S1-S4 as parameters, so they can also be combined or graded by override."""

    name: str = "normal"
    grf_noise_frac: float = 0.0
    locked_leg: str = ""
    payload_kg: float = 0.0
    payload_offset_x_m: float = -0.1

    def __post_init__(self) -> None:
        check_range(self, "grf_noise_frac", 0.0, 5.0)
        check_range(self, "payload_kg", 0.0, 5.0)
        check_range(self, "payload_offset_x_m", -0.15, 0.15)
        if self.locked_leg not in ("",) + LEGS:
            raise ConfigError(f"scenario.locked_leg={self.locked_leg!r} is not a leg; "
                              f"valid: '' (none), {', '.join(LEGS)}")


# --------------------------------------------------------------------------- sim
@dataclass
class SimConfig:
    """Rates, protocol and seeded trial-to-trial jitter."""

    name: str = "pybullet"
    control_hz: float = 60.0
    physics_substeps: int = 4
    solver_iterations: int = 50
    grf_every_substep: bool = True
    hold_updates: int = 270
    duration_s: float = 40.0
    cpg_jitter: float = 0.0
    release_jitter_m: float = 0.0

    def __post_init__(self) -> None:
        check_range(self, "control_hz", 1.0, 1000.0)
        check_range(self, "physics_substeps", 1, 100)
        check_range(self, "solver_iterations", 1, 1000)
        check_range(self, "hold_updates", 0, 100000)
        check_range(self, "duration_s", 0.0, 3600.0, low_open=True)
        check_range(self, "cpg_jitter", 0.0, 0.5)
        check_range(self, "release_jitter_m", 0.0, 0.1)


@dataclass
class MujocoSimConfig(SimConfig):
    """SimConfig for MuJoCo, plus how PyBullet's velocity-constraint servo is emulated
    (docs/engines.md): the rate, in 1/s, at which the servo removes the joint's speed error.
    PyBullet's motor removes it within one step, 240/s at 240 Hz; a fixed rate keeps MuJoCo's
    results independent of the physics rate (capped at one step)."""

    name: str = "mujoco"
    servo_speed_rate_per_s: float = 240.0
    foot_contacts_only: bool = True  # only the feet touch the floor (as measured in PyBullet)

    def __post_init__(self) -> None:
        super().__post_init__()
        check_range(self, "servo_speed_rate_per_s", 0.0, 1e5, low_open=True)


@dataclass
class MetricsConfig:
    """How T, φ^std, φ^s, success and the load-phase gait are measured (docs/metrics.md)."""

    profile: str = "authors"  # authors | raw | printed
    convergence: str = "std"  # std: φ^std crossing (eq. 15); distance: authors' method 2
    window: int = 51  # samples of the trailing φ^std window (the authors' idx-50..idx)
    threshold: float = 0.7  # φ_t^std of eq. 15
    distance_threshold_rad: float = 1.4  # method 2's distance to the target gait
    target_gait: str = "trot"  # trot | pace | bound | pronk
    success_time_s: float = 20.0  # success needs T below this (the authors' rule)
    success_tolerance_rad: float = 1.4  # and the last-seconds mean φ this close to the target
    last_s: float = 5.0  # the phase differences are averaged over the last seconds
    load_last_s: float = 20.0  # the load phases use the last seconds
    load_tolerance_cycles: float = 0.1  # gait_load: per-leg distance to a reference gait

    def __post_init__(self) -> None:
        from cpgexp.metrics import CONVERGENCE_METHODS, GAITS, PROFILES

        for key, valid in (("profile", PROFILES), ("convergence", CONVERGENCE_METHODS),
                           ("target_gait", tuple(GAITS))):
            if getattr(self, key) not in valid:
                raise ConfigError(f"metrics.{key}={getattr(self, key)!r} is unknown; "
                                  f"valid: {', '.join(valid)}")
        check_range(self, "window", 2, 100000)
        check_range(self, "threshold", 0.0, 10.0, low_open=True)
        check_range(self, "distance_threshold_rad", 0.0, 6.0, low_open=True)
        check_range(self, "success_time_s", 0.0, 3600.0, low_open=True)
        check_range(self, "success_tolerance_rad", 0.0, 6.0, low_open=True)
        check_range(self, "last_s", 0.0, 3600.0, low_open=True)
        check_range(self, "load_last_s", 0.0, 3600.0, low_open=True)
        check_range(self, "load_tolerance_cycles", 0.0, 0.5, low_open=True)


def _learner_schemas() -> dict[str, type]:
    schemas: dict[str, type] = {"none": NoLearnerConfig}
    try:
        from cpgexp.looper.cpg_actor_critic import CpgActorCriticConfig
        schemas["cpg_actor_critic"] = CpgActorCriticConfig
    except ImportError:
        pass
    try:
        from cpgexp.biped3.nnrl import NnrlConfig
        schemas["nnrl"] = NnrlConfig
    except ImportError:
        pass
    return schemas


def _robot_schemas() -> dict[str, type]:
    schemas: dict[str, type] = {"quadruped": QuadrupedConfig}
    try:
        from cpgexp.looper.world import LooperConfig
        schemas["looper"] = LooperConfig
    except ImportError:
        pass
    try:
        from cpgexp.biped3.world import Biped3Config
        schemas["biped3"] = Biped3Config
    except ImportError:
        pass
    return schemas


@dataclass
class NoLearnerConfig:
    name: str = "none"


def schemas() -> dict[str, dict[str, type]]:
    """Per group, the schema of each option (keyed by the option's `name:`)."""
    return {
        "robot": _robot_schemas(),
        "cpg": {"so2": SO2Config},
        "feedback": {"pm": PhaseModulationConfig, "pr": PhaseResetConfig, "none": NoFeedbackConfig},
        "scenario": {name: ScenarioConfig for name in ("normal", "noise", "damage", "load")},
        "sim": {"pybullet": SimConfig, "mujoco": MujocoSimConfig},
        "learner": _learner_schemas(),
    }


@dataclass
class ExperimentConfig:
    robot: Any
    cpg: Any
    feedback: Any
    scenario: Any
    sim: Any
    learner: Any
    metrics: MetricsConfig = field(default_factory=MetricsConfig)
    seed: int = 0

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    def to_yaml(self) -> str:
        return OmegaConf.to_yaml(OmegaConf.create(self.to_dict()))

    def key(self) -> str:
        """Hash of the whole config including the seed: one trial's identity."""
        return config_key(self.to_dict())


def config_key(config: dict[str, Any]) -> str:
    """The trial key of a config dictionary (as ExperimentConfig.to_dict gives it)."""
    text = json.dumps(config, sort_keys=True, default=str)
    return hashlib.sha1(text.encode()).hexdigest()[:12]


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split("Config search path")[0].split())
    cause = exc.__cause__
    if cause is not None and str(cause) and str(cause) not in text:
        text += f" ({' '.join(str(cause).split())})"
    return text


def _instantiate(group: str, node: DictConfig) -> Any:
    options = schemas()[group]
    name = node.get("name")
    if name not in options:
        raise ConfigError(f"{group}: option {name!r} has no schema; valid: {', '.join(options)}")
    try:
        merged = OmegaConf.merge(OmegaConf.structured(options[name]), node)
        return OmegaConf.to_object(merged)
    except OmegaConfBaseException as exc:  # unknown key or wrong type (before ValueError:
        key = getattr(exc, "full_key", None) or getattr(exc, "key", None)  # it subclasses it)
        where = f"{group}.{key}" if key else group
        raise ConfigError(f"{where}: {_first_line(exc)}") from None
    except ValueError as exc:  # range checks; name the group the user typed, not the class
        message = " ".join(str(exc).split()).replace(f"{options[name].__name__}.", f"{group}.")
        raise ConfigError(message if message.startswith(group) else f"{group}: {message}") from None


def _first_line(exc: BaseException) -> str:
    return str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__


def from_dict(data: dict[str, Any]) -> ExperimentConfig:
    """Validate a plain (composed or saved) config dictionary."""
    cfg = OmegaConf.create(data)
    parts = {group: _instantiate(group, cfg[group]) for group in schemas()}
    try:
        metrics = OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(MetricsConfig),
                                                      cfg.get("metrics", {})))
        seed = int(cfg.get("seed", 0))
    except OmegaConfBaseException as exc:
        raise ConfigError(f"metrics: {_first_line(exc)}") from None
    except ValueError:
        raise ConfigError(f"seed={cfg.get('seed')!r} is not an integer") from None
    extra = set(cfg.keys()) - set(schemas()) - {"metrics", "seed"}
    if extra:
        raise ConfigError(f"unknown top-level key(s) {sorted(extra)}; valid: "
                          f"{', '.join(list(schemas()) + ['metrics', 'seed'])}")
    return ExperimentConfig(metrics=metrics, seed=seed, **parts)


def compose(overrides: list[str] | tuple[str, ...] = ()) -> ExperimentConfig:
    """conf/config.yaml + Hydra overrides -> validated ExperimentConfig."""
    from hydra import compose as hydra_compose
    from hydra import initialize_config_dir
    from hydra.errors import HydraException
    from omegaconf.errors import OmegaConfBaseException as OmegaError

    try:
        with initialize_config_dir(config_dir=str(conf_dir()), version_base="1.3"):
            raw = hydra_compose(config_name="config", overrides=list(overrides))
    except (HydraException, OmegaError) as exc:
        raise ConfigError(_one_line(exc)) from None
    return from_dict(OmegaConf.to_container(raw, resolve=True))
