"""Writing a video, for every system's recorder: the file and size checks a command makes
before it runs anything, and the encoder.

Encoding needs the optional extra `[video]` (imageio, imageio-ffmpeg): MP4 through
ffmpeg's libx264, GIF through Pillow. A frame is taken at every control update that
starts a new 1/fps interval, so N recorded updates at control_hz give ceil(N·fps/control_hz)
frames.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

SUFFIXES = (".mp4", ".gif")


class VideoError(ValueError):
    """A video that cannot be written (bad file name, missing extra); one line for the user."""


def parse_size(text: str) -> tuple[int, int]:
    """'640x480' -> (640, 480); even sides from 64 to 3840 (what the encoders accept)."""
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise VideoError(f"--video-size {text!r} is not WIDTHxHEIGHT, e.g. 640x480") from None
    if not all(64 <= v <= 3840 and v % 2 == 0 for v in (width, height)):
        raise VideoError(f"--video-size {text!r}: valid: even sides from 64 to 3840")
    return width, height


def check_video(path: Path, fps: float) -> None:
    """Refuse a file the recorder cannot write, before any trial runs."""
    if path.suffix.lower() not in SUFFIXES:
        raise VideoError(f"--video {path}: unknown format {path.suffix or '(none)'!r}; "
                         f"valid: {', '.join(SUFFIXES)}")
    if not 1 <= fps <= 120:
        raise VideoError(f"--video-fps {fps:g} is out of range; valid: [1, 120]")
    if not path.parent.exists() and path.parent != Path(""):
        raise VideoError(f"--video {path}: folder {path.parent} does not exist")


def check_extra(path: Path) -> None:
    """Refuse a recording whose encoder is not installed (after the cheap checks, so a bad
    value is named the same with and without the extra)."""
    try:
        import imageio  # noqa: F401
        if path.suffix.lower() == ".mp4":
            import imageio_ffmpeg  # noqa: F401
    except ImportError as exc:
        raise VideoError(f"--video needs the optional extra: pip install 'cpgexp[video]' "
                         f"({exc.name} is missing)") from None


def frame_count(updates: int, control_hz: float, fps: float) -> int:
    """Frames a recording of `updates` control updates holds."""
    return math.ceil(updates * fps / control_hz)


def open_writer(path: Path, fps: float) -> Any:
    """An imageio writer for MP4 (libx264, yuv420p) or GIF (looping)."""
    import imageio

    if path.suffix.lower() == ".gif":
        return imageio.get_writer(path, mode="I", duration=1000.0 / fps, loop=0)
    return imageio.get_writer(path, fps=fps, codec="libx264", quality=6, macro_block_size=2,
                              ffmpeg_log_level="error")
