"""Where trials run: a local pool of worker processes, or submitit (Slurm, or its local executor).

Both take picklable trial specs and yield result rows as trials finish, so the caller can
append each row to disk immediately. Each worker process creates its own PyBullet DIRECT
client per trial; nothing simulator-related crosses a process boundary.
"""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import os
import signal
import sys
import time
from pathlib import Path
from typing import Callable, Iterator, Sequence

EXECUTORS = ("local", "submitit")


def _run_batch(worker: Callable[[dict], dict], specs: Sequence[dict]) -> list[dict]:
    return [worker(spec) for spec in specs]


def _end_with_parent(parent: int) -> None:
    """Pool initializer: the worker ends when the study process ends, even by SIGKILL. A
    forked worker shares the parent's open files, the folder lock among them, so an orphan
    would keep the lock (refusing --resume) and wait forever for work (Linux: PR_SET_PDEATHSIG)."""
    if sys.platform.startswith("linux"):
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # 1 = PR_SET_PDEATHSIG
    if os.getppid() != parent:  # the parent died before the signal was armed
        os._exit(1)


def run_local(worker: Callable[[dict], dict], specs: Sequence[dict], jobs: int) -> Iterator[dict]:
    """Rows in completion order from `jobs` worker processes (forked: no re-import cost)."""
    if jobs == 1:
        for spec in specs:
            yield worker(spec)
        return
    context = multiprocessing.get_context("fork")
    pool = cf.ProcessPoolExecutor(max_workers=jobs, mp_context=context,
                                  initializer=_end_with_parent, initargs=(os.getpid(),))
    futures = [pool.submit(worker, spec) for spec in specs]
    try:
        for future in cf.as_completed(futures):
            yield future.result()
    finally:  # on Ctrl-C or an early stop: drop queued trials, let running ones end
        pool.shutdown(wait=True, cancel_futures=True)


def run_submitit(worker: Callable[[dict], dict], specs: Sequence[dict], jobs: int, folder: Path,
                 cluster: str | None = None, timeout_min: int = 60) -> Iterator[dict]:
    """Rows from `jobs` submitit jobs, each running a batch of trials.

    Trials last about a second, so one job per trial would cost more than the trial: the
    specs are dealt round-robin into `jobs` batches. `cluster=None` lets submitit choose
    (Slurm when available); "local" runs the jobs as local processes (used in the tests).
    """
    import submitit

    executor = submitit.AutoExecutor(folder=str(folder), cluster=cluster)
    executor.update_parameters(timeout_min=timeout_min, cpus_per_task=1)
    batches = [list(specs[i::jobs]) for i in range(min(jobs, len(specs)))]
    pending = [executor.submit(_run_batch, worker, batch) for batch in batches]
    try:
        while pending:
            done = [job for job in pending if job.done()]
            for job in done:
                pending.remove(job)
                yield from job.result()
            if not done:
                time.sleep(0.2)
    finally:
        for job in pending:
            job.cancel(check=False)
