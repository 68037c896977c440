"""Claim tests on synthetic tables with known answers, the verdict logic, and the claims files."""

import numpy as np
import pandas as pd
import pytest
from omegaconf import OmegaConf
from typer.testing import CliRunner

from cpgexp.claims import Claim, ClaimsError, evaluate, load_claims
from cpgexp.cli import app
from cpgexp.resources import conf_dir

runner = CliRunner()


def situations(pm_t, pr_t, success=True, scenario="normal") -> pd.DataFrame:
    """A table of trials like compare-pm-pr writes: one row per T value."""
    rows = [{"feedback": fb, "scenario": scenario, "status": "ok", "converged": True,
             "success": success, "convergence_time_s": t}
            for fb, values in (("pm", pm_t), ("pr", pr_t)) for t in values]
    return pd.DataFrame(rows)


def claim(**kw) -> Claim:
    base = dict(id="c", figure="Fig. x", claim="words", paper="number", table="t")
    return Claim(**{**base, **kw})


def compare(**kw) -> Claim:
    return claim(test="compare", metric="convergence_time_s", a={"feedback": "pr"},
                 b={"feedback": "pm"}, direction="less", **kw)


FAST, SLOW = list(np.linspace(0.5, 1.5, 10)), list(np.linspace(3.0, 5.0, 10))


def test_compare_reproduced_when_a_is_significantly_less():
    result = evaluate(compare(), {"t": situations(pm_t=SLOW, pr_t=FAST)})
    assert result.verdict == "reproduced" and result.p < 1e-3
    assert result.statistic == "U = 0.0"  # every PR value below every PM value


def test_compare_contradicted_when_the_opposite_holds():
    result = evaluate(compare(), {"t": situations(pm_t=FAST, pr_t=SLOW)})
    assert result.verdict == "contradicted" and "opposite" in result.reason and result.p > 0.99


def test_compare_contradicted_without_a_significant_difference():
    result = evaluate(compare(), {"t": situations(pm_t=FAST, pr_t=FAST)})
    assert result.verdict == "contradicted" and "no significant difference" in result.reason


def test_compare_untestable_below_n_and_says_why():
    result = evaluate(compare(n=11), {"t": situations(pm_t=SLOW, pr_t=FAST)})
    assert result.verdict == "untestable" and "need 11" in result.reason


def test_only_successful_trials_are_judged_by_default():
    table = pd.concat([situations(pm_t=SLOW, pr_t=FAST),
                       situations(pm_t=[0.1] * 30, pr_t=[9.0] * 30, success=False)])
    assert evaluate(compare(), {"t": table}).verdict == "reproduced"
    assert evaluate(compare(trials="defined"), {"t": table}).verdict == "contradicted"


@pytest.mark.parametrize("low, high, verdict", [(0.9, 1.1, "reproduced"), (None, 0.9, "contradicted"),
                                                (1.2, None, "contradicted")])
def test_value_in_range(low, high, verdict):
    c = claim(test="value", metric="convergence_time_s", select={"feedback": "pr"}, low=low, high=high)
    result = evaluate(c, {"t": situations(pm_t=SLOW, pr_t=FAST)})
    assert result.verdict == verdict and result.statistic == "mean = 1"
    assert result.ours.startswith("1 [0.75, 1.25], n = 10")


def sweep(successes: dict) -> pd.DataFrame:
    return pd.DataFrame([{"feedback.gain": g, "success": i < k, "status": "ok"}
                         for g, k in successes.items() for i in range(15)])


def test_rate_per_point_names_the_failing_point():
    c = claim(test="rate", per="feedback.gain", select={"feedback.gain": {"between": [0.1, 0.4]}},
              min_rate=1.0, trials="all", n=15)
    table = sweep({0.0: 0, 0.12: 15, 0.36: 14, 0.6: 15})
    result = evaluate(c, {"t": table})
    assert result.verdict == "contradicted" and result.reason.endswith("at 0.36")
    assert result.ours == "0.12: 15/15; 0.36: 14/15"
    c.min_rate = 0.9
    assert evaluate(c, {"t": table}).verdict == "reproduced"


def test_rate_outside_selects_the_complement_and_needs_n():
    c = claim(test="rate", per="feedback.gain", select={"feedback.gain": {"outside": [0.1, 0.4]}},
              max_rate=0.0, trials="all", n=15)
    assert evaluate(c, {"t": sweep({0.0: 0, 0.12: 15, 0.6: 0})}).verdict == "reproduced"
    assert evaluate(c, {"t": sweep({0.0: 0, 0.6: 1})}).verdict == "contradicted"
    c.n = 16
    assert evaluate(c, {"t": sweep({0.0: 0})}).verdict == "untestable"


def test_extreme_finds_the_group_and_skips_thin_ones():
    table = pd.concat([situations(pm_t=[2.0] * 5, pr_t=[], scenario="normal"),
                       situations(pm_t=[1.0] * 5, pr_t=[], scenario="damage"),
                       situations(pm_t=[0.1] * 2, pr_t=[], scenario="load")])
    c = claim(test="extreme", metric="convergence_time_s", per="scenario", expect="damage",
              extreme="min", select={"feedback": "pm"})
    result = evaluate(c, {"t": table})
    assert result.verdict == "reproduced"  # load is faster but has only 2 trials (< n = 5)
    c.expect = "normal"
    assert evaluate(c, {"t": table}).verdict == "contradicted"
    c.expect = "load"
    assert evaluate(c, {"t": table}).verdict == "untestable"


def test_correlation_sign():
    x = np.arange(12.0)
    table = pd.DataFrame({"success": True, "status": "ok", "converged": True,
                          "phase_deviation": x, "cot": 10 - x})
    c = claim(test="correlation", metric="phase_deviation", other="cot", direction="less", n=10)
    assert evaluate(c, {"t": table}).verdict == "reproduced"
    c.direction = "greater"
    assert evaluate(c, {"t": table}).verdict == "contradicted"


def test_cv_metric_measures_the_spread_across_legs():
    legs = ["grf_RF", "grf_RH", "grf_LF", "grf_LH"]
    even = [{"scenario": "normal", "success": True, **dict(zip(legs, [6.0, 6.1, 5.9, 6.0]))}] * 6
    odd = [{"scenario": "damage", "success": True, **dict(zip(legs, [1.0, 9.0, 6.0, 8.0]))}] * 6
    c = claim(test="compare", metric={"cv": legs}, a={"scenario": "damage"},
              b={"scenario": "normal"}, direction="greater")
    assert evaluate(c, {"t": pd.DataFrame(even + odd)}).verdict == "reproduced"


def test_a_missing_column_or_table_is_untestable():
    assert "not in table" in evaluate(claim(test="value", metric="nope", high=1.0),
                                      {"t": situations(FAST, FAST)}).reason
    assert evaluate(compare(), {"t": pd.DataFrame()}).verdict == "untestable"


@pytest.mark.parametrize("paper", ["pm_pr", "looper", "biped"])
def test_the_shipped_claims_files_load(paper):
    claims = load_claims(conf_dir() / "paper" / f"{paper}.yaml")
    assert claims.claims and {c.table for c in claims.claims} <= set(claims.tables)


def test_pm_pr_covers_every_figure():
    claims = load_claims(conf_dir() / "paper" / "pm_pr.yaml")
    figures = " ".join(c.figure for c in claims.claims)
    for fig in ("Fig. 4", "Fig. 5", "Fig. 7", "Fig. 8", "Fig. 9", "Fig. 10", "Fig. 11"):
        assert fig in figures


@pytest.mark.parametrize("edit, words", [
    ({"test": "median"}, "test='median' is unknown; valid: compare"),
    ({"table": "nope"}, "table='nope' is unknown"),
    ({"thresh": 1}, "unknown key(s) ['thresh']"),
    ({"min_rate": 1.5}, "min_rate=1.5 must lie in [0, 1]"),
])
def test_a_bad_claim_is_one_line_naming_it(tmp_path, edit, words):
    data = OmegaConf.to_container(OmegaConf.load(conf_dir() / "paper" / "pm_pr.yaml"))
    data["claims"][0].update(edit)
    path = tmp_path / "bad.yaml"
    path.write_text(OmegaConf.to_yaml(OmegaConf.create(data)))
    with pytest.raises(ClaimsError) as info:
        load_claims(path)
    assert words in str(info.value) and "f4_range_all" in str(info.value)
    assert "\n" not in str(info.value)


def fake_reproduction(folder):
    """A reproduction folder with a synthetic situations table and no simulation."""
    folder.mkdir()
    (folder / "situations").mkdir()
    table = situations(pm_t=[2.0, 2.5, 2.8, 2.9, 3.5, 2.2], pr_t=FAST)
    table.to_csv(folder / "situations" / "trials.csv", index=False)
    meta = {"paper": "pm-pr", "claims": "", "overrides": [], "trials": None, "quick": False,
            "commit": "", "plan": {"runs": {}, "quick": {}}, "invocations": []}
    (folder / "reproduce.yaml").write_text(OmegaConf.to_yaml(OmegaConf.create(meta)))


def verdict_of(report, claim_id):
    line = next(line for line in report.read_text().splitlines() if line.startswith(f"| {claim_id} |"))
    return line.rsplit("|", 2)[-2].strip().split("**")[1]


def test_editing_a_threshold_changes_the_verdict_without_simulating(tmp_path):
    folder = tmp_path / "run"
    fake_reproduction(folder)
    result = runner.invoke(app, ["report", str(folder)])  # the shipped claims file
    assert result.exit_code == 0, result.output
    assert verdict_of(folder / "report.md", "f7_pm_T_S1") == "reproduced"  # mean 2.65 < 3
    assert verdict_of(folder / "report.md", "f7_pr_faster_S1") == "reproduced"
    data = OmegaConf.to_container(OmegaConf.load(conf_dir() / "paper" / "pm_pr.yaml"))
    next(c for c in data["claims"] if c["id"] == "f7_pm_T_S1")["high"] = 2.5
    edited = tmp_path / "edited.yaml"
    edited.write_text(OmegaConf.to_yaml(OmegaConf.create(data)))
    before = (folder / "situations" / "trials.csv").read_bytes()
    result = runner.invoke(app, ["report", str(folder), "--claims", str(edited)])
    assert result.exit_code == 0, result.output
    assert verdict_of(folder / "report.md", "f7_pm_T_S1") == "contradicted"
    assert (folder / "situations" / "trials.csv").read_bytes() == before
    assert (folder / "figures" / "fig7_convergence_time.png").is_file()
