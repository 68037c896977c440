"""`cpgexp robustness` and the new groups on the command line (short --quick trials)."""

import csv

import pytest
from typer.testing import CliRunner

from cpgexp.cli import app

runner = CliRunner()


@pytest.mark.parametrize("args, word", [
    (["run", "perturbation=push", "perturbation.impulse_ns=-1"], "perturbation.impulse_ns=-1.0"),
    (["run", "terrain=slope", "terrain.slope_deg=45"], "terrain.slope_deg=45.0"),
    (["run", "terrain=rough", "terrain.amplitude_m=-0.01"], "terrain.amplitude_m=-0.01"),
    (["run", "perturbation=lock", "perturbation.leg=XX"], "perturbation.leg='XX'"),
    (["run", "feedback=tegotae", "robot.stance_phase_deg=null"], "feedback=tegotae"),
    (["robustness", "perturbation=lock"], "exactly one of"),
    (["robustness", "feedback=pm"], "exactly one of"),
    (["prc", "cpg=hopf"], "cpg=hopf"),
])
def test_bad_values_exit_2_with_one_line_and_no_folder(tmp_path, args, word):
    out = tmp_path / "never"
    result = runner.invoke(app, [args[0], "--out", str(out), *args[1:]])
    assert result.exit_code == 2, result.output
    assert word in result.output and "Traceback" not in result.output
    assert len(result.output.strip().splitlines()) == 1
    assert not out.exists()


def test_a_quick_push_study_writes_margins_and_figures_and_resumes(tmp_path):
    out = tmp_path / "push"
    args = ["robustness", "--quick", "--trials", "2", "--jobs", "1", "--out", str(out),
            "perturbation=push", "perturbation.t_s=1", "perturbation.interval_s=2",
            "perturbation.impulse_ns=0,1", "feedback=pm,pr"]
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    rows = list(csv.DictReader((out / "trials.csv").open()))
    assert len(rows) == 8
    assert {r["perturbation_size"] for r in rows} == {"0.0", "1.0"}
    assert all(r["fault_s"] == "1.0" and r["fell_after"] in ("True", "False") for r in rows)
    margins = list(csv.DictReader((out / "margins.csv").open()))
    assert {(m["feedback"], m["criterion"]) for m in margins} == {
        (f, c) for f in ("pm", "pr") for c in ("success", "upright", "trot by load")}
    assert (out / "figures" / "robustness_success.png").is_file()
    assert (out / "figures" / "robustness_recovery.png").is_file()
    again = runner.invoke(app, ["robustness", "--resume", str(out), "--jobs", "1"])
    assert again.exit_code == 0, again.output
    assert "8 already done" in again.output
    assert len(list(csv.DictReader((out / "trials.csv").open()))) == 8
