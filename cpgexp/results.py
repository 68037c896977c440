"""Results folders and tables: rows appended and flushed as trials finish, never overwritten."""

from __future__ import annotations

import csv
import math
import subprocess
import time
from pathlib import Path
from typing import Iterable

from cpgexp.resources import source_checkout

CORE_COLUMNS = [
    "study", "trial_key", "seed", "robot", "cpg", "feedback", "feedback_param", "scenario",
    "status", "error", "converged", "convergence_time_s", "success", "phase_deviation", "cot",
    "distance_m", "speed_mps", "phi12", "phi13", "phi14", "gait", "wall_s", "version", "commit",
]
EXTRA_COLUMNS = ["metrics_profile", "not_converged_why", "touch_s", "orbit_offset_max",
                 "forward_m", "target_distance_rad", "cpg_period_s", "load_phase_RH",
                 "load_phase_LF", "load_phase_LH", "load_coherence", "gait_load",
                 "grf_RF", "grf_RH", "grf_LF", "grf_LH"]
RESULT_FILES = ("trials.csv", "config.yaml", "summary.csv")


class ResultsError(ValueError):
    """A results folder that cannot be used as asked; the message is for the user."""


def git_commit() -> str:
    checkout = source_checkout()
    if checkout is None:
        return ""
    try:
        out = subprocess.run(["git", "-C", str(checkout), "rev-parse", "--short", "HEAD"],
                             capture_output=True, text=True, timeout=5)
        return out.stdout.strip() if out.returncode == 0 else ""
    except (OSError, subprocess.SubprocessError):
        return ""


def new_run_dir(command: str, out: Path | None, tag: str) -> Path:
    """The folder a command writes to: `out` exactly, or results/<command>/<time>-<tag>/.

    Refuses a folder that already holds results, so nothing is silently overwritten.
    """
    if out is None:
        stamp = time.strftime("%Y%m%d-%H%M%S")
        out = Path("results") / command / f"{stamp}-{tag}"
        suffix = 1
        while out.exists():
            out = Path("results") / command / f"{stamp}-{tag}-{suffix}"
            suffix += 1
    if out.exists() and any((out / name).exists() for name in RESULT_FILES):
        raise ResultsError(f"--out {out} already holds results; choose a new folder "
                           f"or continue it with --resume {out}")
    out.mkdir(parents=True, exist_ok=True)
    return out


def columns_for(swept: Iterable[str] = ()) -> list[str]:
    return CORE_COLUMNS + [key for key in swept if key not in CORE_COLUMNS] + EXTRA_COLUMNS


def _cell(value: object) -> object:
    if isinstance(value, float) and math.isnan(value):
        return ""
    return value


def drop_partial_last_line(path: Path) -> None:
    """A study killed mid-write (SIGKILL, power loss) can leave half a row: cut it off, so the
    table stays valid and a resume reruns that trial."""
    if not path.exists() or path.stat().st_size == 0:
        return
    data = path.read_bytes()
    if not data.endswith(b"\n"):
        path.write_bytes(data[: data.rfind(b"\n") + 1])


class TrialTable:
    """trials.csv with a fixed header; each row is flushed to disk as soon as it is added."""

    def __init__(self, path: Path, columns: list[str]) -> None:
        self.path = path
        self.columns = columns
        drop_partial_last_line(path)
        new = not path.exists() or path.stat().st_size == 0
        self._file = path.open("a", newline="")
        self._writer = csv.DictWriter(self._file, fieldnames=columns, extrasaction="ignore")
        if new:
            self._writer.writeheader()
            self._file.flush()

    def add(self, row: dict) -> None:
        self._writer.writerow({k: _cell(row.get(k, "")) for k in self.columns})
        self._file.flush()

    def close(self) -> None:
        self._file.close()

    def __enter__(self) -> "TrialTable":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
