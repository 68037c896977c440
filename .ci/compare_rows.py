"""Compare the metric columns of two trials.csv files row by row (matched on trial_key).

Usage: python .ci/compare_rows.py BEFORE/trials.csv AFTER/trials.csv
Exit 0 when both tables hold the same trial keys and every metric cell is identical; the
columns that describe the run rather than the trial (wall time, commit, version) are ignored.
"""

from __future__ import annotations

import sys

import pandas as pd

RUN_COLUMNS = {"wall_s", "commit", "version", "study"}


def main(before_csv: str, after_csv: str) -> int:
    before = pd.read_csv(before_csv, dtype=str, keep_default_na=False).set_index("trial_key")
    after = pd.read_csv(after_csv, dtype=str, keep_default_na=False).set_index("trial_key")
    if set(before.index) != set(after.index):
        print(f"trial keys differ: {len(set(before.index) ^ set(after.index))} not in both")
        return 1
    columns = [c for c in before.columns if c not in RUN_COLUMNS]
    missing = [c for c in columns if c not in after.columns]
    if missing:
        print(f"columns missing after: {missing}")
        return 1
    after = after.loc[before.index]
    differ = {c: int((before[c] != after[c]).sum()) for c in columns if (before[c] != after[c]).any()}
    print(f"{len(before)} trials, {len(columns)} columns compared; "
          + (f"differing cells per column: {differ}" if differ else "all identical"))
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
