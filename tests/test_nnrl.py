"""NNRL learner: gradients, controller, and a quick training run that writes everything."""

import dataclasses

import numpy as np
import pandas as pd
import pytest

from cpgexp.biped3.nnrl import MLP, NnrlConfig, pd_torques, train
from cpgexp.biped3.world import Biped3Config
from cpgexp.biped3.analytic import B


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
    q = B @ pd_torques(x, target, cfg)
    assert q[1] == pytest.approx(-cfg.p_swing * (x[1] - target[0]) - cfg.k_swing * x[4])
    assert q[2] == pytest.approx(-cfg.p_torso * (x[2] - target[1]) - cfg.k_torso * x[5])


def test_config_validation_names_field_and_range():
    with pytest.raises(ValueError, match=r"gamma.*valid"):
        NnrlConfig(gamma=1.5)
    with pytest.raises(ValueError, match="eval_models"):
        NnrlConfig(eval_models=["gazebo"])


def test_quick_train_writes_all_files_and_is_deterministic(tmp_path):
    robot, learner = Biped3Config(), NnrlConfig()
    seen = []
    summary = train(robot, learner, seed=0, out_dir=tmp_path / "a", quick=True,
                    on_iteration=lambda i, row: seen.append(i))
    assert seen == list(range(learner.quick_iterations))
    for name in ("learning_curve.csv", "params.npz", "evaluation.csv", "poincare.csv",
                 "figures/learning_curve.png", "figures/torso_portrait.png",
                 "figures/stick_figures.png"):
        assert (tmp_path / "a" / name).is_file(), name
    ev = pd.read_csv(tmp_path / "a" / "evaluation.csv")
    assert {"phase", "seed", "steps_walked", "fell", "max_abs_torso_rad"} <= set(ev.columns)
    assert set(ev["phase"]) == {"before", "after"} and set(ev["model"]) == {"analytic", "pybullet"}
    assert ev.groupby(["phase", "model"]).size().min() >= 5
    curve = pd.read_csv(tmp_path / "a" / "learning_curve.csv")
    assert {"iteration", "return", "steps_walked"} <= set(curve.columns)
    assert summary["wall_s"] < 30

    analytic_only = dataclasses.replace(learner, eval_models=["analytic"])
    s1 = train(robot, analytic_only, seed=0, out_dir=tmp_path / "b", quick=True)
    s2 = train(robot, analytic_only, seed=0, out_dir=tmp_path / "c", quick=True)
    for f in ("learning_curve.csv", "evaluation.csv", "poincare.csv"):
        assert (tmp_path / "b" / f).read_bytes() == (tmp_path / "c" / f).read_bytes()
    assert s1["after_analytic_steps"] == s2["after_analytic_steps"]
    first = pd.read_csv(tmp_path / "a" / "learning_curve.csv")
    assert first.equals(pd.read_csv(tmp_path / "b" / "learning_curve.csv"))
