"""PyBullet world with the looper-like robot of urdf/looper.urdf (Makino et al.).

The robot moves only by alternating clamps: with the tail pads pressed, expanding the body
pushes the head forward; with the head pads pressed, contracting it pulls the tail after.
Pressing a pad lifts that end off its wheels and holds it by the pad's friction; otherwise
every link rolls on passive wheels, so an unclamped body just oscillates about its centre
of mass. Which direction the robot goes is therefore set entirely by the phase of the two
leg oscillators relative to the body oscillator, which is what the learner tunes.

The world contract: `reset(seed) -> LooperObs`, `step(commands) -> LooperObs`, `close()`.
`step` takes the three binary actuator commands of the paper's experiment (body, front legs,
hind legs) and holds them for one control period of `physics_substeps` physics steps. The
obs carries the true positions and velocities of the centre, head and tail links (paper
x_1, x_2, x_3), for evaluation, and what a camera above the field sees of their x, for the
learner: the paper's robot "possesses no sensors to measure its position", a USB camera
does. The camera takes a frame every control period (camera_hz = 0) or at camera_hz, adds
Gaussian noise of std obs_noise_m to each position, and delivers it obs_delay_steps control
periods late; its velocities are differences of consecutive frames, as a camera's must be.
With the defaults (0, 0, 0) it sees the true positions at once.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cpgexp.engines.pybullet_session import PyBulletSession, pybullet
from cpgexp.resources import urdf_dir
from cpgexp.schema import LooperConfig
from cpgexp.world import GRAVITY

URDF_PATH = urdf_dir() / "looper.urdf"

BODY_JOINTS = ("body_front", "body_rear")
FRONT_PAD_JOINTS = ("head_pad_left", "head_pad_right")
HIND_PAD_JOINTS = ("tail_pad_left", "tail_pad_right")
LINK_JOINTS = {"head": "body_front", "tail": "body_rear"}  # the base link is the centre
WHEEL_RADIUS_M = 0.03  # as in the URDF: the axle height when resting on the wheels


@dataclass
class LooperObs:
    """What one control period ends with; rows/entries in paper order (centre, head, tail)."""

    time_s: float
    xyz: np.ndarray        # (3, 3) true positions [m]
    velocity: np.ndarray   # (3, 3) true velocities [m/s]
    camera_x: np.ndarray   # (3,) x as the camera reports it now [m]
    camera_v: np.ndarray   # (3,) frame-to-frame velocity of camera_x [m/s]
    truncated: bool        # the world's time limit is reached


class Camera:
    """Noisy, delayed, frame-rate-limited x positions (see the module docstring)."""

    def __init__(self, cfg: LooperConfig, rng: np.random.Generator, x: np.ndarray) -> None:
        self.cfg, self.rng, self.ticks = cfg, rng, 0
        frame = self._frame(x)
        self.frames = deque([(frame, np.zeros(3))] * (cfg.obs_delay_steps + 1),
                            maxlen=cfg.obs_delay_steps + 1)

    def _frame(self, x: np.ndarray) -> np.ndarray:
        noise = self.rng.normal(0.0, self.cfg.obs_noise_m, 3) if self.cfg.obs_noise_m > 0 else 0.0
        return x + noise

    def see(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Advance one control period with true x; return the delivered (position, velocity)."""
        self.ticks += 1
        last, velocity = self.frames[-1]
        if self.ticks % self.cfg.frame_every == 0:
            frame = self._frame(x)
            velocity = (frame - last) / (self.cfg.frame_every * self.cfg.control_dt)
            last = frame
        self.frames.append((last, velocity))
        return self.frames[0]


class LooperWorld:
    """One PyBullet DIRECT client with a ground plane and the looper robot."""

    def __init__(self, config: LooperConfig, urdf_path: Path = URDF_PATH) -> None:
        if not Path(urdf_path).is_file():
            raise FileNotFoundError(f"looper URDF not found: {urdf_path}")
        self.config = config
        self.urdf_path = Path(urdf_path)
        # no EGL plugin (render=False): the resetSimulation of every reset crashes PyBullet
        # with it loaded; render() draws with the TinyRenderer
        self.session = PyBulletSession()
        self.client = self.session.client
        self._build()
        self.joints = {
            self.client.getJointInfo(self.robot, j)[1].decode(): j
            for j in range(self.client.getNumJoints(self.robot))
        }
        self.link_index = {link: self.joints[joint] for link, joint in LINK_JOINTS.items()}
        self._configure_dynamics()
        # centre-to-head distance at zero extension, read from the model (0.13 m)
        info = self.client.getJointInfo(self.robot, self.joints["body_front"])
        self.body_min_length_m = float(info[14][0])
        self.time_s = 0.0

    def _build(self) -> None:
        """A fresh simulation: ground plane and robot, nothing cached from earlier episodes.

        Rebuilding on every reset (a few ms) keeps an episode a function of its seed alone;
        re-posing the old bodies would keep the solver's warm-started contacts.
        """
        cfg, c = self.config, self.client
        c.resetSimulation()
        c.setPhysicsEngineParameter(fixedTimeStep=cfg.control_dt / cfg.physics_substeps)
        c.setGravity(0.0, 0.0, -GRAVITY)
        plane = c.createCollisionShape(pybullet.GEOM_PLANE)
        self.ground = c.createMultiBody(baseMass=0.0, baseCollisionShapeIndex=plane)
        c.changeDynamics(self.ground, -1, lateralFriction=cfg.ground_friction)
        start = (0.0, 0.0, WHEEL_RADIUS_M + 1e-4)
        self.robot = c.loadURDF(str(self.urdf_path), basePosition=start)

    @property
    def mean_head_tail_length_m(self) -> float:
        """l of eq. 5: head-to-tail distance at half stroke, the centre of the oscillation."""
        return 2.0 * (self.body_min_length_m + 0.5 * self.config.body_stroke_m)

    @property
    def total_mass_kg(self) -> float:
        links = range(-1, self.client.getNumJoints(self.robot))
        return float(sum(self.client.getDynamicsInfo(self.robot, j)[0] for j in links))

    def _configure_dynamics(self) -> None:
        """Masses, friction and free wheels from the config; no artificial damping."""
        cfg, c = self.config, self.client
        for link in range(-1, c.getNumJoints(self.robot)):
            c.changeDynamics(self.robot, link, linearDamping=0.0, angularDamping=0.0)
        for link in (-1, self.link_index["head"], self.link_index["tail"]):
            c.changeDynamics(self.robot, link, mass=cfg.link_mass_kg)
        for name, j in self.joints.items():
            if "wheel" in name:
                c.changeDynamics(
                    self.robot, j, lateralFriction=cfg.wheel_friction,
                    rollingFriction=cfg.wheel_rolling_friction, spinningFriction=0.0,
                )
                c.setJointMotorControl2(self.robot, j, pybullet.VELOCITY_CONTROL, force=0.0)
            elif "pad" in name:
                c.changeDynamics(self.robot, j, lateralFriction=cfg.pad_friction)

    def reset(self, seed: int) -> LooperObs:
        """Robot at rest on its wheels at the origin, pads up, body at a seeded extension.

        The same seed also drives the camera's noise."""
        cfg, c = self.config, self.client
        rng = np.random.default_rng(seed)
        extension = cfg.body_stroke_m * (0.5 + cfg.initial_extension_jitter * (rng.random() - 0.5))
        self._build()
        self._configure_dynamics()
        for name, j in self.joints.items():
            c.resetJointState(self.robot, j, extension if name in BODY_JOINTS else 0.0, 0.0)
        self.time_s = 0.0
        self._command(np.array([extension / cfg.body_stroke_m, 0.0, 0.0]))
        xyz, velocity = self._measure()
        self.camera = Camera(cfg, rng, xyz[:, 0])
        position, camera_v = self.camera.frames[0]
        return self._obs(xyz, velocity, position, camera_v)

    def _command(self, commands: np.ndarray) -> None:
        """Position targets: body at commands[0] of its stroke, pads at commands[1:] of theirs."""
        cfg, c = self.config, self.client
        groups = (
            (BODY_JOINTS, commands[0] * cfg.body_stroke_m, cfg.body_force_n, cfg.body_speed_mps),
            (FRONT_PAD_JOINTS, commands[1] * cfg.pad_press_m, cfg.pad_force_n, cfg.pad_speed_mps),
            (HIND_PAD_JOINTS, commands[2] * cfg.pad_press_m, cfg.pad_force_n, cfg.pad_speed_mps),
        )
        for names, target, force, speed in groups:
            for name in names:
                c.setJointMotorControl2(
                    self.robot, self.joints[name], pybullet.POSITION_CONTROL,
                    targetPosition=float(target), force=force, maxVelocity=speed,
                )

    def step(self, actuator_commands: np.ndarray) -> LooperObs:
        """Hold (tau_body, tau_front, tau_hind) in {0, 1} for one control period; observe."""
        commands = np.asarray(actuator_commands, dtype=float)
        if commands.shape != (3,):
            raise ValueError(f"actuator_commands must have shape (3,), got {commands.shape}")
        self._command(np.clip(commands, 0.0, 1.0))
        for _ in range(self.config.physics_substeps):
            self.client.stepSimulation()
        self.time_s += self.config.control_dt
        xyz, velocity = self._measure()
        return self._obs(xyz, velocity, *self.camera.see(xyz[:, 0]))

    def _obs(self, xyz: np.ndarray, velocity: np.ndarray, camera_x: np.ndarray,
             camera_v: np.ndarray) -> LooperObs:
        truncated = self.time_s >= self.config.episode_s - 0.5 * self.config.control_dt
        return LooperObs(self.time_s, xyz, velocity, camera_x.copy(), camera_v.copy(), truncated)

    def _measure(self) -> tuple[np.ndarray, np.ndarray]:
        """True world positions and velocities, rows in paper order (centre, head, tail)."""
        c = self.client
        centre_xyz, _ = c.getBasePositionAndOrientation(self.robot)
        centre_velocity, _ = c.getBaseVelocity(self.robot)
        xyz, velocity = [centre_xyz], [centre_velocity]
        for name in LINK_JOINTS:
            state = c.getLinkState(self.robot, self.link_index[name], computeLinkVelocity=1)
            xyz.append(state[0])
            velocity.append(state[6])
        return np.array(xyz, dtype=float), np.array(velocity, dtype=float)

    def render(self, width: int, height: int) -> np.ndarray:
        """A camera image (height, width, 3) that follows the centre link, from the side."""
        centre, _ = self.client.getBasePositionAndOrientation(self.robot)
        return self.session.render(np.array([centre[0], centre[1], 0.03]), width, height,
                                   distance=0.6, yaw_deg=20.0, pitch_deg=-30.0)

    def close(self) -> None:
        """Disconnect the client (safe to call twice)."""
        self.session.close()

