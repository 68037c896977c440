"""Robots and their PyBullet worlds: the only package that imports pybullet."""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
from typing import Iterator


@contextlib.contextmanager
def silenced_stdio() -> Iterator[None]:
    """Mute C-level stdout and stderr: pybullet prints its build time and argv on import and
    connect, which would interleave with the CLI's tables."""
    sys.stdout.flush()
    sys.stderr.flush()
    try:
        saved = [os.dup(1), os.dup(2)]
    except OSError:  # no real file descriptors (e.g. captured): nothing to silence
        yield
        return
    with open(os.devnull, "w") as devnull:
        os.dup2(devnull.fileno(), 1)
        os.dup2(devnull.fileno(), 2)
        try:
            yield
        finally:
            ctypes.CDLL(None).fflush(None)  # C stdio buffers; flush while still muted
            for fd, copy in zip((1, 2), saved):
                os.dup2(copy, fd)
                os.close(copy)


with silenced_stdio():
    import pybullet  # noqa: F401  (imported once here, quietly)
