"""The command line end to end: real PyBullet trials, shortened with --quick."""

import csv

import pytest
from typer.testing import CliRunner

from cpgexp.cli import app
from cpgexp.results import CORE_COLUMNS

runner = CliRunner()


def read_rows(folder):
    with (folder / "trials.csv").open() as f:
        return list(csv.DictReader(f))


def test_quick_run_writes_one_complete_row(tmp_path):
    out = tmp_path / "demo"
    result = runner.invoke(app, ["run", "--quick", "--out", str(out), "--trace",
                                 "feedback=pr", "scenario=damage", "seed=2"])
    assert result.exit_code == 0, result.output
    rows = read_rows(out)
    assert len(rows) == 1
    row = rows[0]
    assert set(CORE_COLUMNS) <= set(row)
    assert row["status"] in ("ok", "fell")
    assert (row["feedback"], row["scenario"], row["seed"]) == ("pr", "damage", "2")
    assert float(row["distance_m"]) >= 0 and float(row["wall_s"]) > 0
    assert (out / "config.yaml").is_file() and (out / "trace.npz").is_file()


def test_same_seed_gives_identical_rows(tmp_path):
    rows = []
    for name in ("a", "b"):
        result = runner.invoke(app, ["run", "--quick", "--out", str(tmp_path / name), "seed=4",
                                     "sim.cpg_jitter=0.05"])
        assert result.exit_code == 0, result.output
        rows.append({k: v for k, v in read_rows(tmp_path / name)[0].items() if k != "wall_s"})
    assert rows[0] == rows[1]


def test_existing_results_folder_is_refused(tmp_path):
    out = tmp_path / "once"
    assert runner.invoke(app, ["run", "--quick", "--out", str(out)]).exit_code == 0
    again = runner.invoke(app, ["run", "--quick", "--out", str(out)])
    assert again.exit_code == 2 and "already holds results" in again.output
    assert len(read_rows(out)) == 1


@pytest.mark.parametrize("override", [
    "feedback=pmx", "feedback.gian=0.1", "feedback.gain=abc", "feedback.gain=-1",
    "scenario.grf_noise_frac=-0.2", "scenario.payload_kg=-1", "robot.urdf=missing.urdf", "foo",
])
def test_bad_input_exits_2_without_traceback_or_folder(tmp_path, override):
    out = tmp_path / "bad"
    result = runner.invoke(app, ["run", "--out", str(out), override])
    assert result.exit_code == 2
    assert "Traceback" not in result.output
    assert "error:" in result.output
    assert not out.exists()


def test_show_config_prints_the_composition():
    result = runner.invoke(app, ["show-config", "feedback=pr", "feedback.threshold=0.5"])
    assert result.exit_code == 0
    assert "threshold: 0.5" in result.output


def test_a_saved_config_reruns_to_the_same_row(tmp_path):
    first, again = tmp_path / "first", tmp_path / "again"
    assert runner.invoke(app, ["run", "--quick", "--out", str(first), "seed=5",
                               "feedback=pr"]).exit_code == 0
    result = runner.invoke(app, ["run", "--out", str(again), "--config",
                                 str(first / "config.yaml")])
    assert result.exit_code == 0, result.output
    strip = lambda row: {k: v for k, v in row.items() if k != "wall_s"}  # noqa: E731
    assert strip(read_rows(first)[0]) == strip(read_rows(again)[0])
    bad = runner.invoke(app, ["run", "--config", str(first / "config.yaml"), "seed=1"])
    assert bad.exit_code == 2 and "drop the overrides" in bad.output


def test_train_refuses_a_robot_or_learner_it_cannot_train(tmp_path):
    for args, words in ((["learner=none"], "cannot train; valid: cpg_actor_critic, nnrl"),
                        (["robot=quadruped", "learner=nnrl"], "trains robot=biped3")):
        out = tmp_path / "x"
        result = runner.invoke(app, ["train", "--out", str(out), *args])
        assert result.exit_code == 2, result.output
        assert words in result.output and len(result.output.strip().splitlines()) == 1
        assert not out.exists()


def test_train_quick_writes_csvs_and_report_redraws_them(tmp_path):
    out = tmp_path / "biped"
    result = runner.invoke(app, ["train", "--quick", "--out", str(out), "robot=biped3",
                                 "learner=nnrl", "learner.episodes=3"])
    assert result.exit_code == 0, result.output
    for name in ("config.yaml", "summary.json", "learning_curve.csv", "evaluation.csv",
                 "trajectory.csv", "poincare.csv", "params.npz"):
        assert (out / name).is_file(), name
    figure = out / "figures" / "learning_curve.png"
    figure.unlink()
    result = runner.invoke(app, ["report", str(out)])
    assert result.exit_code == 0, result.output
    assert figure.is_file()
    result = runner.invoke(app, ["report", str(tmp_path)])  # a folder of runs: seed curves
    assert result.exit_code == 0, result.output
    assert (tmp_path / "figures" / f"{tmp_path.name}_curves.png").is_file()
