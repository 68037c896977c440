"""Simulator sessions shared by every system: pybullet_session.py opens and closes a PyBullet
client for any world, and this package picks MuJoCo's headless OpenGL platform. A system's
worlds on each engine live with the system (quadruped/engines/); only modules of an engines/
folder import a simulator. This package itself imports no engine, so a config can be
composed (and a MuJoCo run started) without PyBullet being loaded.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
from typing import Iterator

# MuJoCo picks its OpenGL platform when it is imported: without a display GLFW cannot open a
# context, so headless Linux renders through EGL (a user's MUJOCO_GL is kept)
if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY")
                                             or os.environ.get("WAYLAND_DISPLAY")):
    os.environ.setdefault("MUJOCO_GL", "egl")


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
