"""The looper world: configuration checks, sensors, clamping, and gait direction by phase."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from cpgexp.looper.world import URDF_PATH, LooperConfig, LooperWorld

PERIOD_S = 2.475  # the CPG's limit-cycle period (tests/test_two_neuron.py)


@pytest.fixture
def world():
    w = LooperWorld(LooperConfig())
    yield w
    w.close()


def drive(world: LooperWorld, front_lag: float, hind_lag: float, seconds: float) -> float:
    """Open-loop square waves at the CPG period, legs lagging the body by the given phases."""
    start = world.reset(0).xyz[0, 0]
    dt = world.config.control_dt
    for k in range(int(round(seconds / dt))):
        phase = 2 * np.pi * (k + 1) * dt / PERIOD_S
        commands = np.cos([phase, phase - front_lag, phase - hind_lag]) > 0
        observation = world.step(commands.astype(float))
    return float(observation.xyz[0, 0] - start)


def test_config_errors_name_the_field_and_the_range() -> None:
    with pytest.raises(ValueError, match=r"LooperConfig\.body_stroke_m=0\.1 .*valid: \[0\.005, 0\.05\]"):
        LooperConfig(body_stroke_m=0.1)
    with pytest.raises(ValueError, match=r"LooperConfig\.control_hz"):
        LooperConfig(control_hz=0.0)
    with pytest.raises(ValueError, match=r"physics_substeps"):
        LooperConfig(physics_substeps=2.5)


def test_missing_urdf_names_the_path(tmp_path: Path) -> None:
    missing = tmp_path / "nowhere" / "looper.urdf"
    with pytest.raises(FileNotFoundError, match="nowhere"):
        LooperWorld(LooperConfig(), urdf_path=missing)
    assert URDF_PATH.is_file()


def test_reset_puts_the_robot_at_rest_on_its_wheels(world: LooperWorld) -> None:
    observation = world.reset(3)
    assert observation.xyz.shape == (3, 3) and observation.velocity.shape == (3, 3)
    assert world.total_mass_kg == pytest.approx(3 * 0.30 + 6 * 0.02 + 4 * 0.02)
    for _ in range(20):  # one second with the body held still
        observation = world.step(np.array([0.5, 0.0, 0.0]))
    np.testing.assert_allclose(observation.xyz[:, 2], 0.03, atol=1e-3)
    np.testing.assert_allclose(observation.velocity, 0.0, atol=1e-3)
    head_minus_tail = observation.xyz[1, 0] - observation.xyz[2, 0]
    assert 0.26 <= head_minus_tail <= 0.36  # two gaps of 13-18 cm


def test_reset_is_a_function_of_the_seed(world: LooperWorld) -> None:
    def run(seed: int) -> np.ndarray:
        world.reset(seed)
        for k in range(30):
            observation = world.step(np.array([k % 10 < 5, 1.0, 0.0], dtype=float))
        return observation.xyz

    first = run(1)
    run(2)
    np.testing.assert_array_equal(first, run(1))


def test_pressed_tail_pads_clamp_the_tail_while_the_body_expands(world: LooperWorld) -> None:
    world.reset(0)
    for _ in range(10):  # contract fully with the pads up
        observation = world.step(np.array([0.0, 0.0, 0.0]))
    for _ in range(10):  # press the tail pads
        observation = world.step(np.array([0.0, 0.0, 1.0]))
    before = observation.xyz.copy()
    assert before[2, 2] > before[1, 2] + 0.01  # the tail is lifted off its wheels
    for _ in range(20):
        observation = world.step(np.array([1.0, 0.0, 1.0]))
    moved = observation.xyz[:, 0] - before[:, 0]
    assert abs(moved[2]) < 0.002  # tail held by its pads
    assert moved[1] > 0.09  # the head took both gaps' 5 cm strokes


def test_without_clamping_the_body_only_oscillates_in_place(world: LooperWorld) -> None:
    start = world.reset(0).xyz[0, 0]
    for k in range(200):
        observation = world.step(np.array([(k // 25) % 2, 0.0, 0.0], dtype=float))
    assert abs(observation.xyz[0, 0] - start) < 0.01


def test_the_legs_phase_lag_sets_the_direction_of_travel(world: LooperWorld) -> None:
    # front legs pressed while the body contracts, hind legs while it expands (+ actuator lag)
    forward = drive(world, 2.36, 2.36 + np.pi, seconds=10.0)
    backward = drive(world, 2.36 + np.pi, 2.36, seconds=10.0)
    assert forward > 0.3
    assert backward < -0.3


def test_ideal_camera_sees_the_true_positions(world: LooperWorld) -> None:
    world.reset(0)
    for k in range(5):
        observation = world.step(np.array([k % 2, 0.0, 1.0], dtype=float))
    np.testing.assert_array_equal(observation.camera_x, observation.xyz[:, 0])


def test_camera_noise_delay_and_frame_rate() -> None:
    """A 10 Hz camera on a 20 Hz loop, 2 periods late, with 3 mm noise: each delivered
    frame is held for 2 periods, lags the truth by 2 periods and differs from it by ~3 mm."""
    cfg = LooperConfig(obs_noise_m=0.003, obs_delay_steps=2, camera_hz=10.0)
    world = LooperWorld(cfg)
    try:
        world.reset(0)
        truth, seen = [], []
        for k in range(200):
            observation = world.step(np.array([(k // 25) % 2, 0.0, 0.0], dtype=float))
            truth.append(observation.xyz[:, 0])
            seen.append(observation.camera_x)
    finally:
        world.close()
    truth, seen = np.array(truth), np.array(seen)
    assert np.all(seen[3:-1:2] == seen[4::2])  # frames (taken at odd k) held for two periods
    error = seen[3::2] - truth[1:-2:2]  # the frame taken at step k is delivered at k + 2
    assert 0.002 < error.std() < 0.004
    with pytest.raises(ValueError, match="camera_hz"):
        LooperConfig(camera_hz=7.0)
