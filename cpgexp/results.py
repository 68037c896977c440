"""Results folders and tables: rows appended and flushed as trials finish, never overwritten."""

from __future__ import annotations

import csv
import fcntl
import io
import math
import os
import re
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
EXTRA_COLUMNS = ["metrics_profile", "convergence_time_std_s", "convergence_time_distance_s",
                 "sustained", "not_converged_why", "touch_s", "orbit_offset_max",
                 "forward_m", "target_distance_rad", "cpg_period_s", "load_phase_RH",
                 "load_phase_LF", "load_phase_LH", "load_coherence", "gait_load",
                 "grf_RF", "grf_RH", "grf_LF", "grf_LH"]
# written only by studies with a perturbation or terrain (older tables keep their header)
ROBUSTNESS_COLUMNS = ["perturbation", "terrain", "perturbation_size", "fault_s", "recovery_s",
                      "recovered", "fell_after", "distance_after_m", "gait_after"]
RESULT_FILES = ("trials.csv", "config.yaml", "summary.csv")
LOCK_FILE = ".lock"
STATUSES = ("ok", "fell", "diverged", "error")
TRIAL_KEY = re.compile(r"[0-9a-f]{12}")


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
    check_new_folder(out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ResultsError(f"--out {out}: cannot create this folder ({exc.strerror})") from None
    if not os.access(out, os.W_OK):
        raise ResultsError(f"--out {out}: this folder is not writable")
    return out


def check_new_folder(out: Path) -> None:
    """Refuse a folder that already holds results (nothing is silently overwritten) or a
    path that cannot be a folder, before anything is written."""
    if out.exists() and not out.is_dir():
        raise ResultsError(f"--out {out}: exists and is not a folder")
    if out.is_dir() and any((out / name).exists() for name in RESULT_FILES):
        raise ResultsError(f"--out {out} already holds results; choose a new folder "
                           f"or continue it with --resume {out}")


def read_folder_file(folder: Path, name: str, what: str, parse) -> dict:
    """A folder's description file (study.yaml, reproduce.yaml) through `parse`; a missing,
    unreadable or incomplete one is one ResultsError naming it."""
    from omegaconf import OmegaConf

    saved = folder / name
    if not saved.is_file():
        raise ResultsError(f"{folder}: no {name} there (not a cpgexp {what} folder)")
    try:
        return parse(OmegaConf.to_container(OmegaConf.load(saved)))
    except Exception as exc:  # not YAML, not a mapping, a key missing or of the wrong type
        raise ResultsError(f"{saved}: not a cpgexp {what} file ({' '.join(str(exc).split())})") from None


class FolderLock:
    """An exclusive lock on a results folder for as long as this process writes it, so a
    second process (a resume, a report) is refused instead of interleaving rows. The OS
    drops it when the process ends, so a killed study leaves no stale lock."""

    def __init__(self, folder: Path) -> None:
        self.path = folder / LOCK_FILE
        try:
            self._file = self.path.open("a+")
        except OSError as exc:
            raise ResultsError(f"{folder}: cannot write there ({exc.strerror})") from None
        try:
            fcntl.flock(self._file, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            self._file.seek(0)
            holder = self._file.read().strip() or "another process"
            self._file.close()
            raise ResultsError(f"{folder} is being written by {holder}; wait for it to end "
                               "or choose another folder") from None
        self._file.seek(0)
        self._file.truncate()
        self._file.write(f"cpgexp pid {os.getpid()}")
        self._file.flush()

    def release(self) -> None:
        if not self._file.closed:
            fcntl.flock(self._file, fcntl.LOCK_UN)
            self._file.close()

    def __enter__(self) -> "FolderLock":
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()


def columns_for(swept: Iterable[str] = (), robustness: bool = False) -> list[str]:
    return (CORE_COLUMNS + [key for key in swept if key not in CORE_COLUMNS] + EXTRA_COLUMNS
            + (ROBUSTNESS_COLUMNS if robustness else []))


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


def complete_trial_keys(path: Path, columns: list[str]) -> set[str]:
    """The trial keys of a table's complete rows, read without changing the file.

    A last line without its newline is a row a killed process left half-written: it is
    skipped (TrialTable cuts it off before appending, and the trial runs again). Any other
    line that is not a row of this table is refused with its line number, so a resume never
    builds on a corrupted table.
    """
    if not path.exists() or path.stat().st_size == 0:
        return set()
    data = path.read_bytes()
    complete = data[: data.rfind(b"\n") + 1]
    try:
        text = complete.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = complete[: exc.start].count(b"\n") + 1
        raise ResultsError(f"{path} line {line}: not UTF-8 text; the table is corrupted "
                           "(fix or remove that line)") from None
    reader = csv.reader(io.StringIO(text, newline=""))
    header = next(reader, None)
    if header is not None and header != columns:
        raise ResultsError(f"{path} line 1: the header is not this study's columns "
                           f"({', '.join(columns[:4])}, ...); the table is corrupted")
    keys = set()
    for row in reader:
        line = reader.line_num
        if len(row) != len(columns):
            raise ResultsError(f"{path} line {line}: {len(row)} fields, expected {len(columns)}; "
                               "the table is corrupted (fix or remove that line)")
        record = dict(zip(columns, row))
        if not TRIAL_KEY.fullmatch(record["trial_key"]) or record["status"] not in STATUSES:
            raise ResultsError(f"{path} line {line}: trial_key {record['trial_key']!r} / status "
                               f"{record['status']!r} is not a trial row; the table is corrupted "
                               "(fix or remove that line)")
        keys.add(record["trial_key"])
    return keys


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
