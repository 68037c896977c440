"""Learners behind one interface: `train(cfg, out_dir, log) -> summary`.

Every learner module exposes ROBOT (the robot it learns on) and
`train(cfg: ExperimentConfig, out_dir: Path, log: CsvLog) -> dict`. It logs named values
to the CsvLog it is handed (one CSV per table) and never draws: cpgexp.report draws every
figure from those CSVs, so a figure can be redrawn without re-training.

Seeding is done one way in both learners: `cfg.seed` seeds the learner's own generator
(initial weights), training episode k draws its world seed and its exploration noise from
`episode_streams(cfg.seed, k)`, and evaluation episode e from
`episode_streams(EVALUATION_STREAM, e)`, so "before" and "after" face the same starts and
every learner seed is evaluated on the same ones.

`--quick` means the same for both: the learner's `quick_overrides` are applied before the
user's overrides (as `run --quick` does with its own); each learner sizes them so the run
still learns, and its learning test runs exactly that.
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

import numpy as np

EVALUATION_STREAM = 10_000  # seed-sequence key that keeps evaluation episodes apart from training


def episode_streams(stream: int, episode: int) -> tuple[int, np.random.Generator]:
    """(world reset seed, noise generator) of one episode, both from SeedSequence([stream, episode])."""
    world, noise = np.random.SeedSequence([stream, episode]).spawn(2)
    return int(world.generate_state(1)[0]), np.random.default_rng(noise)


class CsvLog:
    """Appends rows of named values to out_dir/<table>.csv; the first row fixes the columns.

    Rows are flushed as they come, so a long training can be watched (and its curve
    redrawn) while it runs. `listeners` are called with (table, row) after each row.
    """

    def __init__(self, out_dir: Path) -> None:
        self.out_dir = Path(out_dir)
        self.out_dir.mkdir(parents=True, exist_ok=True)
        self._files: dict[str, tuple[Any, csv.DictWriter]] = {}
        self.listeners: list = []

    def __call__(self, table: str, **values: Any) -> None:
        if table not in self._files:
            f = open(self.out_dir / f"{table}.csv", "w", newline="")
            writer = csv.DictWriter(f, fieldnames=list(values))
            writer.writeheader()
            self._files[table] = (f, writer)
        f, writer = self._files[table]
        writer.writerow({k: _text(v) for k, v in values.items()})
        f.flush()
        for listener in self.listeners:
            listener(table, values)

    def close(self) -> None:
        for f, _ in self._files.values():
            f.close()
        self._files.clear()

    def __enter__(self) -> "CsvLog":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _text(value: Any) -> Any:
    """Floats round-trip exactly (repr); numpy scalars are written as plain numbers."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    return value


def training_config(overrides: list[str], quick: bool = False) -> Any:
    """The composed config of a training; with quick, the learner's quick_overrides go first
    (so the user's overrides still win). The CLI and the learning tests both use this.

    Also refuses a learner episode longer than the world's time limit (a check across two
    groups, so no single schema can make it)."""
    from cpgexp.config import ConfigError, compose

    cfg = compose(list(overrides))
    if quick:
        cfg = compose(list(getattr(cfg.learner, "quick_overrides", [])) + list(overrides))
    limit, wanted = getattr(cfg.robot, "episode_s", None), getattr(cfg.learner, "episode_s", None)
    if limit is not None and wanted is not None and wanted > limit:
        raise ConfigError(f"learner.episode_s={wanted!r} exceeds robot.episode_s={limit!r}, "
                          "the world's time limit; valid: learner.episode_s <= robot.episode_s")
    return cfg


def learners() -> dict[str, Any]:
    """learner name -> its module (imported here, not found by string)."""
    from cpgexp.learning import cpg_actor_critic, nnrl

    return {"cpg_actor_critic": cpg_actor_critic, "nnrl": nnrl}
