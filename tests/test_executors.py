"""The executors without a simulator: a worker that dies costs only its own trial, under fork
and spawn; the row schema check on a small typed row; the executor settings as a config group."""

import dataclasses
import os
import signal
from pathlib import Path

import pytest

from cpgexp.config import ConfigError, compose_executor, split_executor
from cpgexp.executors import LocalExecutor, SlurmExecutor, run_local
from cpgexp.results import column_types, row_problem


def square(spec):
    """A trial that kills its own process when told to: the first time only with `once`."""
    if spec.get("die"):
        marker = Path(spec["die"])
        if not spec.get("once") or not marker.exists():
            marker.touch()
            os.kill(os.getpid(), signal.SIGKILL)
    if spec.get("raise"):
        raise RuntimeError("boom")
    return {"i": spec["i"], "value": spec["i"] ** 2}


def lost(spec, why):
    return {"i": spec["i"], "error": why}


@pytest.mark.parametrize("method", ["fork", "spawn"])
def test_a_worker_killed_once_reruns_its_trial_and_the_others_go_on(tmp_path, method):
    specs = [{"i": i} for i in range(6)]
    specs[2].update(die=str(tmp_path / "died"), once=True)
    got = list(run_local(square, specs, jobs=2, failed=lost,
                         settings=LocalExecutor(start_method=method)))
    assert sorted(r["i"] for r in got) == list(range(6))
    assert all(r["value"] == r["i"] ** 2 for r in got)
    assert (tmp_path / "died").exists()


def test_a_trial_that_kills_every_worker_becomes_the_failed_row(tmp_path):
    specs = [{"i": i} for i in range(4)]
    specs[1]["die"] = str(tmp_path / "died")
    specs[3]["raise"] = True
    got = {r["i"]: r for r in run_local(square, specs, jobs=2, failed=lost,
                                        settings=LocalExecutor(retries=1))}
    assert sorted(got) == [0, 1, 2, 3]
    assert "worker process died (exit code -9) 2 times" in got[1]["error"]
    assert got[3]["error"] == "RuntimeError: boom"
    assert got[0]["value"] == 0 and got[2]["value"] == 4


@dataclasses.dataclass
class SmallRow:
    trial_key: str
    status: str
    seed: int
    cot: float | None
    success: bool


@pytest.mark.parametrize("schema", [SmallRow, {"trial_key": str, "status": str, "seed": int,
                                               "cot": float, "success": bool}])
def test_the_row_schema_check_takes_a_dataclass_or_a_mapping(schema):
    types = column_types(schema)
    assert types == {"trial_key": str, "status": str, "seed": int, "cot": float, "success": bool}
    good = {"trial_key": "0123456789ab", "status": "ok", "seed": "3", "cot": "", "success": "True"}
    assert row_problem(good, types) is None  # an empty cell is a missing value
    for column, value, words in (("cot", "abc", "not a number"), ("seed", "1.5", "not an integer"),
                                 ("success", "maybe", "not True/False"),
                                 ("status", "great", "not one of ok"),
                                 ("trial_key", "xyz", "not a trial key")):
        problem = row_problem({**good, column: value}, types)
        assert problem is not None and words in problem and repr(value) in problem


def test_the_executor_is_a_config_group_apart_from_the_trial_config():
    trial, executor = split_executor(["feedback=pr", "executor=slurm", "executor.partition=cpu",
                                      "executor.setup=[module load python]"])
    assert trial == ["feedback=pr"]
    settings = compose_executor(None, executor)
    assert isinstance(settings, SlurmExecutor)
    assert (settings.partition, settings.setup) == ("cpu", ["module load python"])
    assert compose_executor("slurm", []).cluster == "slurm"
    assert isinstance(compose_executor(None, []), LocalExecutor)
    for name, overrides, words in ((None, ["executor.partition=x"], "key of executor=slurm"),
                                   (None, ["executor=slurm", "executor.time_min=0"], "time_min=0"),
                                   ("local", ["executor=slurm"], "disagree"),
                                   (None, ["executor=pbs"], "valid: local, slurm")):
        with pytest.raises(ConfigError, match=words):
            compose_executor(name, overrides)
