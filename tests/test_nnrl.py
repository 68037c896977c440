"""NNRL learner: gradients, controller, and a quick training run that writes everything."""

import numpy as np
import pandas as pd
import pytest

from cpgexp.biped3.analytic import B
from cpgexp.biped3.nnrl import MLP, decision, pd_torques, train
from cpgexp.learning import CsvLog
from cpgexp.schema import NnrlConfig
from cpgexp.studies.train import training_config


@pytest.mark.parametrize("out_tanh", [True, False])
def test_mlp_gradient_matches_finite_differences(out_tanh):
    rng = np.random.default_rng(1)
    net = MLP(6, 5, 2, rng, out_tanh=out_tanh)
    x, dy = rng.normal(size=6), rng.normal(size=2)
    _, cache = net.forward(x)
    grads = net.backward(cache, dy)
    eps = 1e-6
    for name, w in net.params.items():
        for idx in np.ndindex(w.shape):
            old = w[idx]
            w[idx] = old + eps
            up = dy @ net.forward(x)[0]
            w[idx] = old - eps
            down = dy @ net.forward(x)[0]
            w[idx] = old
            assert grads[name][idx] == pytest.approx((up - down) / (2 * eps), abs=1e-7)


def test_pd_torques_realize_eq6_on_swing_leg_and_torso():
    cfg = NnrlConfig()
    x = np.array([0.1, -0.2, 0.3, 1.0, -0.4, 0.5])
    target = np.array([-0.25, 0.1])
    gains, _ = decision(np.zeros(2), cfg)
    q = B @ pd_torques(x, target, gains)
    assert q[1] == pytest.approx(-cfg.p_swing * (x[1] - target[0]) - cfg.k_swing * x[4])
    assert q[2] == pytest.approx(-cfg.p_torso * (x[2] - target[1]) - cfg.k_torso * x[5])


def test_learned_gains_are_softplus_bounded_and_nominal_at_zero():
    cfg = NnrlConfig(learn_gains=True)
    assert cfg.outputs == 6
    gains, target = decision(np.zeros(6), cfg)
    np.testing.assert_allclose(gains, [cfg.p_swing, cfg.k_swing, cfg.p_torso, cfg.k_torso])
    np.testing.assert_allclose(target, 0.0)
    high, _ = decision(np.full(6, 5.0), cfg)
    low, _ = decision(np.full(6, -5.0), cfg)
    assert np.all(high == cfg.max_gain_factor * gains) and np.all((low > 0) & (low < 0.01 * gains))
    fixed = NnrlConfig(learn_gains=True, learn_targets=False)
    assert fixed.outputs == 4
    np.testing.assert_allclose(decision(np.zeros(4), fixed)[1], fixed.fixed_targets_rad)


def test_config_validation_names_field_and_range():
    with pytest.raises(ValueError, match=r"gamma.*valid"):
        NnrlConfig(gamma=1.5)
    with pytest.raises(ValueError, match="eval_models"):
        NnrlConfig(eval_models=["gazebo"])
    with pytest.raises(ValueError, match=r"objective.*torso, survival"):
        NnrlConfig(objective="speed")


def _quick(tmp_path, name, *overrides):
    cfg = training_config(["robot=biped3", "learner=nnrl", *overrides], quick=True)
    with CsvLog(tmp_path / name) as log:
        summary = train(cfg, tmp_path / name, log)
    return cfg, summary


def test_quick_training_learns_to_walk(tmp_path):
    """`cpgexp train --quick robot=biped3 learner=nnrl` (seed 0): the trained actor walks more
    steps than the untrained one on every evaluation seed. With the learning update replaced
    by a no-op the two actors are the same and this fails."""
    cfg, summary = _quick(tmp_path, "a")
    ev = pd.read_csv(tmp_path / "a" / "evaluation.csv")
    steps = ev.pivot(index="seed", columns="phase", values="steps_walked")
    assert (steps["after"] > steps["before"]).all(), steps
    assert summary["after_analytic_walked"] > summary["before_analytic_walked"]
    curve = pd.read_csv(tmp_path / "a" / "learning_curve.csv")
    assert len(curve) == cfg.learner.episodes
    assert {"rms_torso_rad", "actor_dw", "critic_dw", "mean_p_swing"} <= set(curve.columns)
    traj = pd.read_csv(tmp_path / "a" / "trajectory.csv")
    assert traj[["u1", "u2"]].abs().max().max() <= cfg.robot.torque_limit_nm


def test_training_repeats_exactly(tmp_path):
    _quick(tmp_path, "b", "learner.episodes=5")
    _quick(tmp_path, "c", "learner.episodes=5")
    for f in ("learning_curve.csv", "evaluation.csv", "poincare.csv", "trajectory.csv"):
        assert (tmp_path / "b" / f).read_bytes() == (tmp_path / "c" / f).read_bytes()
    _quick(tmp_path, "d", "learner.episodes=5", "seed=1")
    assert (tmp_path / "b" / "learning_curve.csv").read_bytes() != \
        (tmp_path / "d" / "learning_curve.csv").read_bytes()
