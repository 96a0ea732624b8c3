"""Every data file of the package goes into the wheel: a pip install (not editable) has what an
editable one reads (the locales were left out, and no dialogue could start)."""

from __future__ import annotations

import tomllib
from fnmatch import fnmatch

from .conftest import ROOT


def test_every_data_file_is_listed_in_the_package_data() -> None:
    globs = tomllib.loads((ROOT / "pyproject.toml").read_text("utf-8"))["tool"]["setuptools"]["package-data"]
    data = ROOT / "itr_engine" / "data"
    files = [p.relative_to(data).as_posix() for p in data.rglob("*")
             if p.is_file() and "__pycache__" not in p.parts and p.suffix != ".py"]
    assert files
    left_out = [f for f in files if not any(fnmatch(f, g) and f.count("/") == g.count("/")
                                            for g in globs["itr_engine.data"])]
    assert left_out == []
