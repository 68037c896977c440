"""PyBullet: the session every PyBullet world opens, and the quadruped's PyBullet world.

PyBulletSession is the one place a PyBullet client is created (with the engine's startup
chatter silenced) and closed; the looper and biped worlds use it too.

QuadrupedWorld is the engine side of the quadruped (cpgexp.quadruped.world.Quadruped puts the
World contract over it): hold_in_air, release, set_joint_positions, step, foot_depth, close,
robot_mass and total_mass, the interface a MuJoCo quadruped world offers as well.

One control update = `physics_substeps` physics steps. Per update the world returns what a
real robot's sensors would give: the GRF of each foot (normal contact force with the
ground; averaged over every substep, or sampled at the update's last substep like a force
sensor read at the control rate, which is enough once the foot pads are compliant and the
contact force no longer spikes between substeps), and the measured torque and velocity of
every joint.
"""

from __future__ import annotations

import math

import numpy as np

from cpgexp.engines import silenced_stdio
from cpgexp.quadruped.model import JOINTS_PER_LEG, Ground, Observation
from cpgexp.quadruped.scenarios import LOCKED_JOINT_TORQUE_NM, locked_joints, payload
from cpgexp.quadruped.variation import FootContacts
from cpgexp.resources import resolve_path
from cpgexp.schema import LEGS, QuadrupedConfig, ScenarioConfig, SimConfig
from cpgexp.world import GRAVITY

with silenced_stdio():  # pybullet prints its build time on import
    import pybullet
    import pybullet_data
    from pybullet_utils.bullet_client import BulletClient


class PyBulletSession:
    """One PyBullet physics client of its own per world (DIRECT, or GUI to watch), so worlds
    in one process never share state; close() disconnects it and is safe to call twice.

    render=True prepares camera images (render()): the EGL plugin is loaded where it loads,
    before any body exists (it only draws bodies created after it), else the TinyRenderer."""

    def __init__(self, gui: bool = False, render: bool = False) -> None:
        with silenced_stdio():
            self.client: BulletClient | None = BulletClient(
                connection_mode=pybullet.GUI if gui else pybullet.DIRECT)
        self.renderer = pybullet.ER_TINY_RENDERER
        if render and not gui:
            self.renderer = self._egl_renderer()

    def _egl_renderer(self) -> int:
        """ER_BULLET_HARDWARE_OPENGL through the EGL plugin, or the TinyRenderer without it."""
        import importlib.util

        spec = importlib.util.find_spec("eglRenderer")
        if spec is None or spec.origin is None:
            return pybullet.ER_TINY_RENDERER
        with silenced_stdio():
            plugin = self.client.loadPlugin(spec.origin, "_eglRendererPlugin")
        return pybullet.ER_BULLET_HARDWARE_OPENGL if plugin >= 0 else pybullet.ER_TINY_RENDERER

    def render(self, target: np.ndarray, width: int, height: int, distance: float,
               yaw_deg: float, pitch_deg: float) -> np.ndarray:
        """An RGB image (height, width, 3) uint8 from a camera aimed at `target` (m)."""
        c = self.client
        view = c.computeViewMatrixFromYawPitchRoll([float(v) for v in target], distance,
                                                   yaw_deg, pitch_deg, 0.0, 2)
        projection = c.computeProjectionMatrixFOV(45.0, width / height, 0.01, 50.0)
        with silenced_stdio():  # the EGL plugin reports its driver on the first image
            image = c.getCameraImage(width, height, view, projection, renderer=self.renderer,
                                     flags=pybullet.ER_NO_SEGMENTATION_MASK)[2]
        return np.asarray(image, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]

    def close(self) -> None:
        if self.client is not None:
            with silenced_stdio():  # and the EGL plugin its teardown
                self.client.disconnect()
            self.client = None


class QuadrupedWorld:
    def __init__(self, robot: QuadrupedConfig, scenario: ScenarioConfig, sim: SimConfig,
                 gui: bool = False, render: bool = False, ground: Ground | None = None,
                 late_payload=None, feet: FootContacts | None = None) -> None:
        urdf = resolve_path(robot.urdf)
        if not urdf.is_file():
            raise FileNotFoundError(f"robot.urdf: no such file: {urdf}")
        self.robot_cfg, self.scenario, self.sim = robot, scenario, sim
        self.session = PyBulletSession(gui, render)
        c = self.client = self.session.client
        self._force_magnitude = robot.grf_sensing == "magnitude"
        c.setAdditionalSearchPath(pybullet_data.getDataPath())
        c.setGravity(*(ground.gravity.tolist() if ground is not None else (0, 0, -GRAVITY)))
        c.setPhysicsEngineParameter(fixedTimeStep=1.0 / (sim.control_hz * sim.physics_substeps),
                                    numSolverIterations=sim.solver_iterations,
                                    deterministicOverlappingPairs=1)
        field = ground.heightfield if ground is not None else None
        self.plane = c.loadURDF("plane.urdf") if field is None else self._load_heightfield(field)
        c.changeDynamics(self.plane, -1, lateralFriction=robot.foot_friction)
        self.body = c.loadURDF(str(urdf), [0, 0, 0.5], flags=pybullet.URDF_USE_INERTIA_FROM_FILE)
        names = {c.getJointInfo(self.body, j)[1].decode(): j for j in range(c.getNumJoints(self.body))}
        try:
            self.joints = np.array([[names[f"{leg}_{j}"] for j in JOINTS_PER_LEG] for leg in LEGS])
        except KeyError as missing:
            raise ValueError(f"robot.urdf {urdf} lacks joint {missing}; needs "
                             f"<leg>_<joint> for legs {LEGS} and joints {JOINTS_PER_LEG}") from None
        self.joint_list = self.joints.ravel().tolist()
        self.foot_links = self.joints[:, 2]  # the shank carries the foot sphere
        n = len(LEGS)
        friction = feet.friction if feet else np.full(n, robot.foot_friction)
        stiffness = feet.stiffness_n_m if feet else np.full(n, robot.foot_stiffness_n_m)
        damping = feet.damping_n_s_m if feet else np.full(n, robot.foot_damping_n_s_m)
        for leg, link in enumerate(self.foot_links):
            c.changeDynamics(self.body, int(link), lateralFriction=float(friction[leg]))
            if robot.foot_stiffness_n_m > 0:  # a rubber foot pad instead of a rigid contact
                c.changeDynamics(self.body, int(link), contactStiffness=float(stiffness[leg]),
                                 contactDamping=float(damping[leg]))
        for joint in self.joint_list:  # the servo's no-load speed bounds every joint
            c.changeDynamics(self.body, joint, maxJointVelocity=robot.max_speed_rad_s)
        self.robot_mass = sum(c.getDynamicsInfo(self.body, j)[0] for j in [-1] + self.joint_list)
        self.payload_mass = 0.0
        self._hold = None
        self._leg_of_link = np.full(c.getNumJoints(self.body) + 1, -1)
        self._leg_of_link[self.foot_links + 1] = np.arange(len(LEGS))
        self._locked = locked_joints(scenario)
        self._payload = payload(scenario)
        if self._payload is not None:
            self._add_payload()
        self._late_payload = late_payload
        self._push: list[float] | None = None
        # BulletClient builds a new partial on every attribute access: bind the per-update
        # calls once (a tenth of the controller's cost otherwise)
        self._step_simulation = c.stepSimulation
        self._contact_points = c.getContactPoints
        self._motor_control = c.setJointMotorControlArray
        self._joint_states = c.getJointStates
        self._base_pose = c.getBasePositionAndOrientation
        self._euler = c.getEulerFromQuaternion
        # PyBullet's positionGain corrects that fraction of the position error per physics
        # step: scale it by the step so the servo's stiffness is a property of the servo,
        # not of the time step (doubling the physics rate would otherwise stiffen it)
        position_gain = robot.servo_gain_per_s / (sim.control_hz * sim.physics_substeps)
        self._gains = ([position_gain] * len(self.joint_list),
                       [robot.velocity_gain] * len(self.joint_list))

    @property
    def total_mass(self) -> float:
        return self.robot_mass + self.payload_mass

    def _add_payload(self) -> None:
        """S4: the payload box, welded to the body at its place."""
        c, load = self.client, self._payload
        half = (np.array(load.size_m) / 2).tolist()
        shape = c.createCollisionShape(pybullet.GEOM_BOX, halfExtents=half)
        visual = c.createVisualShape(pybullet.GEOM_BOX, halfExtents=half, rgbaColor=[0.8, 0.3, 0.2, 1])
        on_top = list(load.centre_m)
        self.payload = c.createMultiBody(load.mass_kg, shape, visual, basePosition=on_top)
        c.createConstraint(self.body, -1, self.payload, -1, pybullet.JOINT_FIXED, [0, 0, 0],
                           on_top, [0, 0, 0])
        self.payload_mass = load.mass_kg

    def _load_heightfield(self, field) -> int:
        """The terrain as a static heightfield body (PyBullet centres the shape on its height
        range, hence the base height)."""
        c, h = self.client, field.heights
        shape = c.createCollisionShape(
            pybullet.GEOM_HEIGHTFIELD, meshScale=[field.spacing, field.spacing, 1.0],
            heightfieldData=h.ravel().tolist(), numHeightfieldRows=h.shape[1],
            numHeightfieldColumns=h.shape[0])
        x, y = field.centre
        return c.createMultiBody(0, shape, basePosition=[x, y, (h.max() + h.min()) / 2])

    def lock_leg(self, leg: int) -> None:
        """From now on, hold the leg's hip2 and knee at the locked pose (S3 mid-gait)."""
        self._locked[leg, 1:] = True

    def attach_payload(self) -> None:
        """Weld the timed payload onto the body where it stands now."""
        c, load = self.client, self._late_payload
        half = (np.array(load.size_m) / 2).tolist()
        shape = c.createCollisionShape(pybullet.GEOM_BOX, halfExtents=half)
        position, orientation = c.getBasePositionAndOrientation(self.body)
        where, _ = c.multiplyTransforms(position, orientation, list(load.centre_m), [0, 0, 0, 1])
        self.payload = c.createMultiBody(load.mass_kg, shape, basePosition=where,
                                         baseOrientation=orientation)
        c.createConstraint(self.body, -1, self.payload, -1, pybullet.JOINT_FIXED, [0, 0, 0],
                           list(load.centre_m), [0, 0, 0])
        self.payload_mass = load.mass_kg

    def set_push(self, force: np.ndarray) -> None:
        """A world-frame force on the body's origin during the next update, N."""
        self._push = force.tolist() if np.any(force) else None

    def hold_in_air(self, height: float,
                    quaternion_xyzw: tuple[float, float, float, float] = (0, 0, 0, 1)) -> None:
        """Fix the body at `height` in this orientation (legs free to move), as the paper's
        initialisation does."""
        c, where, turn = self.client, [0, 0, height], list(quaternion_xyzw)
        c.resetBasePositionAndOrientation(self.body, where, turn)
        if self._payload is not None:
            on_body, _ = c.multiplyTransforms(where, turn, list(self._payload.centre_m), [0, 0, 0, 1])
            c.resetBasePositionAndOrientation(self.payload, on_body, turn)
        self._hold = c.createConstraint(self.body, -1, -1, -1, pybullet.JOINT_FIXED, [0, 0, 0],
                                        [0, 0, 0], where, childFrameOrientation=turn)
        c.changeConstraint(self._hold, maxForce=1e4)

    def release(self) -> None:
        if self._hold is not None:
            self.client.removeConstraint(self._hold)
            self._hold = None

    def set_joint_positions(self, hip2_knee: np.ndarray) -> None:
        """Teleport joints to a pose (2, K) with zero velocity: the start of a trial."""
        targets = self._targets(hip2_knee)
        for joint, angle in zip(self.joint_list, targets.ravel()):
            self.client.resetJointState(self.body, joint, float(angle), 0.0)

    def _targets(self, hip2_knee: np.ndarray) -> np.ndarray:
        targets = np.empty((len(LEGS), 3))
        targets[:, 0] = self.robot_cfg.hip1_rad
        targets[:, 1:] = np.asarray(hip2_knee).T
        return targets

    def step(self, hip2_knee: np.ndarray, locked_pose: np.ndarray | None = None) -> Observation:
        """Command position targets (2, K) for one control update and advance the physics.

        Joints locked by the scenario keep `locked_pose` (2, K) with a stiff, strong motor.
        """
        robot = self.robot_cfg
        targets = self._targets(hip2_knee)
        forces = np.full(targets.shape, robot.max_torque_nm)
        if locked_pose is not None and self._locked.any():
            locked_targets = self._targets(locked_pose)
            targets = np.where(self._locked, locked_targets, targets)
            forces = np.where(self._locked, LOCKED_JOINT_TORQUE_NM, forces)
        self._motor_control(
            self.body, self.joint_list, pybullet.POSITION_CONTROL,
            targetPositions=targets.ravel().tolist(), forces=forces.ravel().tolist(),
            positionGains=self._gains[0], velocityGains=self._gains[1],
        )
        contacts: list[tuple[int, float]] = []  # (link, force) of the sampled substeps
        substeps = self.sim.physics_substeps
        sample_every = 1 if self.sim.grf_every_substep else substeps
        for substep in range(1, substeps + 1):
            if self._push is not None:  # external forces last one physics step
                self.client.applyExternalForce(self.body, -1, self._push,
                                               self._base_pose(self.body)[0], pybullet.WORLD_FRAME)
            self._step_simulation()
            if substep % sample_every == 0:
                points = self._contact_points(self.body, self.plane)
                if self._force_magnitude:  # normal and both friction components
                    contacts.extend((p[3], math.sqrt(p[9] ** 2 + p[10] ** 2 + p[12] ** 2))
                                    for p in points)
                else:
                    contacts.extend((p[3], p[9]) for p in points)
        grf = self._foot_forces(contacts) / (substeps // sample_every)
        states = self._joint_states(self.body, self.joint_list)
        position, orientation = self._base_pose(self.body)
        return Observation(
            grf=grf,
            joint_position=np.array([s[0] for s in states]),
            joint_torque=np.array([s[3] for s in states]),
            joint_velocity=np.array([s[1] for s in states]),
            base_position=np.array(position),
            base_rpy=np.array(self._euler(orientation)),
        )

    def _foot_forces(self, contacts: list[tuple[int, float]]) -> np.ndarray:
        """Summed force per leg of (link, force) pairs; contacts off the feet ignored."""
        if not contacts:
            return np.zeros(len(LEGS))
        contact = np.array(contacts)
        legs = self._leg_of_link[contact[:, 0].astype(int) + 1]
        on_foot = legs >= 0
        return np.bincount(legs[on_foot], weights=contact[on_foot, 1], minlength=len(LEGS))

    def foot_depth(self, hip2_knee: np.ndarray) -> float:
        """Depth of the lowest foot below the base origin in a pose (2, K), body level."""
        c = self.client
        position, orientation = c.getBasePositionAndOrientation(self.body)
        saved = [c.getJointState(self.body, j)[:2] for j in self.joint_list]
        self.set_joint_positions(hip2_knee)
        lowest = min(c.getAABB(self.body, int(link))[0][2] for link in self.foot_links)
        for joint, (q, qd) in zip(self.joint_list, saved):
            c.resetJointState(self.body, joint, q, qd)
        return position[2] - lowest

    def render(self, width: int, height: int) -> np.ndarray:
        """A camera image that follows the body: behind and to the right, looking down."""
        position, _ = self._base_pose(self.body)
        return self.session.render(np.array([position[0], position[1], 0.05]), width, height,
                                   distance=0.75, yaw_deg=40.0, pitch_deg=-22.0)

    def close(self) -> None:
        self.session.close()
