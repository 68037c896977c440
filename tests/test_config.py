import pytest

from cpgexp.config import ConfigError, compose


def test_default_config_composes():
    cfg = compose()
    assert (cfg.robot.name, cfg.cpg.name, cfg.feedback.name, cfg.scenario.name) == \
        ("quadruped", "so2", "pm", "normal")
    assert cfg.feedback.gain == pytest.approx(0.36)
    assert cfg.cpg.mi == pytest.approx(0.14)  # conf/cpg/so2.yaml


def test_key_depends_on_seed_and_values():
    assert compose(["seed=1"]).key() != compose(["seed=2"]).key()
    assert compose(["seed=1"]).key() == compose(["seed=1"]).key()
    assert compose(["feedback.gain=0.2"]).key() != compose().key()


@pytest.mark.parametrize("override, words", [
    ("feedback=pmx", ["feedback/pmx", "none", "pm", "pr"]),
    ("feedback.gian=0.1", ["feedback.gian"]),
    ("feedback.gain=abc", ["feedback.gain", "abc"]),
    ("feedback.gain=-1", ["feedback.gain=-1.0", "valid"]),
    ("scenario=noise scenario.grf_noise_frac=-0.1", ["scenario.grf_noise_frac"]),
    ("scenario=load scenario.payload_kg=-0.6", ["scenario.payload_kg"]),
    ("scenario.locked_leg=XY", ["XY", "RF"]),
    ("seed=abc", ["seed", "abc"]),
])
def test_bad_input_names_the_value(override, words):
    with pytest.raises(ConfigError) as info:
        compose(override.split())
    message = str(info.value)
    assert "\n" not in message
    for word in words:
        assert word in message
