"""sim=mujoco against sim=pybullet: the same URDF, the same servo, the same protocol."""

import csv

import numpy as np
import pytest
from typer.testing import CliRunner

from cpgexp.cli import app
from cpgexp.config import ConfigError, compose
from tools.crosscheck import _worlds, mujoco_properties, pybullet_properties, step_response
from cpgexp.quadruped.engines.mujoco import MujocoQuadrupedWorld
from cpgexp.quadruped.motor_map import MotorMap
from cpgexp.quadruped.trial import run_trial, simulate

runner = CliRunner()


@pytest.fixture(scope="module")
def worlds():
    pybullet_world, mujoco_world = _worlds()
    yield pybullet_world, mujoco_world
    pybullet_world.close()
    mujoco_world.close()


def test_both_engines_read_the_same_robot_from_the_urdf(worlds):
    pb, mj = pybullet_properties(worlds[0]), mujoco_properties(worlds[1])
    assert sorted(pb) == sorted(mj) and len(pb) == 13
    scale = max(np.abs(p["com"]).max() for p in pb.values())  # the robot's size
    for name, p in pb.items():
        m = mj[name]
        assert m["mass"] == pytest.approx(p["mass"], rel=0.01), name
        assert np.abs(m["inertia"] - p["inertia"]).max() <= 0.01 * np.abs(p["inertia"]).max(), name
        assert np.abs(m["com"] - p["com"]).max() <= 0.01 * scale, name
        if p["anchor"] is not None:
            assert np.abs(m["anchor"] - p["anchor"]).max() <= 0.01 * scale, name
            assert m["limits"] == pytest.approx(p["limits"], rel=0.01), name
    assert worlds[1].robot_mass == pytest.approx(worlds[0].robot_mass, rel=0.01)


@pytest.mark.parametrize("joint", ["hip2", "knee"])
@pytest.mark.parametrize("step", [0.1, -0.5, 1.0])  # 0.1: first-order; larger: speed limit
def test_servo_step_responses_agree(worlds, joint, step):
    pb = step_response(worlds[0], step, 30, joint=joint)
    mj = step_response(worlds[1], step, 30, joint=joint)
    assert np.abs(mj - pb).max() <= 0.04 * abs(step)
    assert mj[-1] == pytest.approx(step, abs=0.02 * abs(step))


def test_reported_torques_are_the_servo_rows(worlds):
    import mujoco

    world = worlds[1]
    world.hold_in_air(0.5)
    world.step(np.zeros((2, 4)))
    d = world.data
    assert np.all(d.efc_type[:12] == mujoco.mjtConstraint.mjCNSTR_EQUALITY)
    servos = [world.model.equality(f"{leg}_{joint}").id for leg in ("RF", "RH", "LF", "LH")
              for joint in ("hip1", "hip2", "knee")]
    assert np.all(d.efc_id[:12] == servos)  # row i is joint i's servo, in Observation order


def test_both_engines_measure_the_same_foot_depth(worlds):
    cfg = compose()
    motor_map = MotorMap(cfg.robot)
    for phase in np.linspace(0, 2 * np.pi, 7):
        pose = motor_map(np.array([[np.sin(phase)], [np.cos(phase)]]) * 0.9)
        assert worlds[1].foot_depth(pose) == pytest.approx(worlds[0].foot_depth(pose), abs=1e-6)


def test_standing_robot_carries_its_weight_on_its_feet_in_mujoco():
    cfg = compose(["sim=mujoco", "feedback=none", "sim.duration_s=3", "sim.hold_updates=30"])
    trace, facts = simulate(cfg)
    assert trace.grf[-30:].sum(axis=1).mean() == pytest.approx(facts["total_mass"] * 9.81, rel=0.05)
    assert np.all(trace.grf[: trace.release] == 0)  # held in the air: no ground contact
    assert np.all(np.isfinite(trace.joint_torque))


def test_payload_and_locked_leg():
    cfg = compose(["sim=mujoco", "scenario=load"])
    world = MujocoQuadrupedWorld(cfg.robot, cfg.scenario, cfg.sim)
    assert world.total_mass == pytest.approx(world.robot_mass + 0.6)
    cfg = compose(["sim=mujoco", "scenario=damage", "feedback=none", "sim.duration_s=1",
                   "sim.hold_updates=30"])
    trace, _ = simulate(cfg)
    # the locked RF hip2 and knee only yield to the body's motion; the other legs swing
    speed = np.abs(trace.joint_velocity[-30:]).max(axis=0).reshape(4, 3)[:, 1:]
    assert np.all(speed[0] < 0.5 * speed[1:].min(axis=0))


def test_same_seed_same_row_on_mujoco():
    cfg = compose(["sim=mujoco", "sim.duration_s=2", "sim.hold_updates=30", "seed=3"])
    rows = [{k: str(v) for k, v in run_trial(cfg)[0].items() if k != "wall_s"} for _ in range(2)]
    assert rows[0] == rows[1] and rows[0]["status"] in ("ok", "fell")  # str: nan == nan


def test_one_and_two_workers_give_the_same_rows(tmp_path):
    tables = []
    for jobs in (1, 2):
        out = tmp_path / f"jobs{jobs}"
        result = runner.invoke(app, ["sweep", "--quick", "--trials", "2", "--jobs", str(jobs),
                                     "--out", str(out), "sim=mujoco", "sim.duration_s=1",
                                     "feedback=pm", "feedback.gain=0,0.36"])
        assert result.exit_code == 0, result.output
        with (out / "trials.csv").open() as f:
            rows = [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]
        tables.append(sorted(rows, key=lambda r: r["trial_key"]))
    assert len(tables[0]) == 4 and tables[0] == tables[1]


def test_engine_specific_keys_are_validated():
    with pytest.raises(ConfigError, match="servo_speed_rate_per_s"):
        compose(["sim=mujoco", "sim.servo_speed_rate_per_s=0"])
    with pytest.raises(ConfigError, match="servo_speed_rate_per_s"):
        compose(["sim.servo_speed_rate_per_s=0"])  # both engines' servo speed loop


@pytest.mark.parametrize("args", [
    ["run", "--gui", "sim=mujoco"], ["run", "sim=mujoco", "sim.servo_speed_rate_per_s=0"],
    ["run", "sim=mujoco", "robot.urdf=missing.urdf"], ["run", "sim=bullet3"],
    ["bench", "sim=mujoco"],
])
def test_bad_engine_input_exits_2_without_traceback_or_folder(tmp_path, args):
    out = tmp_path / "bad"
    result = runner.invoke(app, [args[0], "--out", str(out), *args[1:]])
    assert result.exit_code == 2 and "error:" in result.output
    assert "Traceback" not in result.output and not out.exists()


def test_force_magnitude_sensing_reads_at_least_the_normal_force():
    runs = {}
    for sensing in ("normal", "magnitude"):
        # 4.7 cm strides, so the feet push with friction enough to measure
        cfg = compose(["sim=mujoco", "feedback=none", "sim.duration_s=2", "sim.hold_updates=30",
                       "robot.stride_m=0.047", "robot.lift_m=0.02", f"robot.grf_sensing={sensing}"])
        runs[sensing] = simulate(cfg)[0].contact_force
    assert np.all(runs["magnitude"] >= runs["normal"] - 1e-9)
    assert runs["magnitude"].sum() > 1.01 * runs["normal"].sum()  # friction adds to the norm
