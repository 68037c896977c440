"""The wheel ships every cpgexp package, and the data it reads through importlib.resources."""

from pathlib import Path

import pytest

from cpgexp.resources import conf_dir, resolve_path, urdf_dir

tomllib = pytest.importorskip("tomllib")
ROOT = Path(__file__).resolve().parents[1]


def test_every_package_is_listed_for_the_wheel() -> None:
    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    found = {".".join(p.parent.relative_to(ROOT).parts) for p in (ROOT / "cpgexp").rglob("__init__.py")}
    assert found | {"cpgexp.conf", "cpgexp.urdf"} == listed


def test_packaged_data_is_found() -> None:
    assert (conf_dir() / "config.yaml").is_file()
    assert resolve_path("urdf/quadruped.urdf") == urdf_dir() / "quadruped.urdf"
    assert resolve_path("urdf/quadruped.urdf").is_file()
