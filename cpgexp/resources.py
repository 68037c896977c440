"""Where cpgexp's own files are, in a checkout and in an installed wheel alike.

conf/ and urdf/ sit at the top of the checkout, where people read and edit them, and ship
inside the wheel as the packages cpgexp.conf and cpgexp.urdf (pyproject maps them). Reading
them through importlib.resources gives the same answer for `pip install .`, `pip install -e .`
and a test run from the checkout, so no module guesses a repository root from its own path.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

URDF_PREFIX = "urdf/"


def conf_dir() -> Path:
    """The config groups Hydra composes from."""
    return Path(str(files("cpgexp.conf")))


def urdf_dir() -> Path:
    """The robot models that ship with cpgexp."""
    return Path(str(files("cpgexp.urdf")))


def resolve_path(path: str) -> Path:
    """A file named in a config: `urdf/NAME` is a shipped model, another relative path is
    relative to the working directory, an absolute path stays as it is."""
    if path.startswith(URDF_PREFIX):
        return urdf_dir() / path[len(URDF_PREFIX):]
    return Path(path).resolve()


def source_checkout() -> Path | None:
    """The git checkout cpgexp runs from (an editable install), or None for a wheel: only a
    checkout has a commit to record, and a wheel inside some other repository must not
    report that repository's."""
    root = Path(__file__).resolve().parents[1]
    return root if (root / ".git").exists() and (root / "pyproject.toml").is_file() else None
