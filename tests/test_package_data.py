"""Every data file of the package goes into the wheel: a pip install (not editable) has what an
editable one reads (the locales were left out, and no dialogue could start)."""

from __future__ import annotations

import tomllib
from fnmatch import fnmatch

from .helpers import ROOT


def test_every_data_file_is_listed_in_the_package_data() -> None:
    globs = tomllib.loads((ROOT / "pyproject.toml").read_text("utf-8"))["tool"]["setuptools"]["package-data"]
    data = ROOT / "itr_engine" / "data"
    files = [p.relative_to(data).as_posix() for p in data.rglob("*")
             if p.is_file() and "__pycache__" not in p.parts and p.suffix != ".py"]
    assert files
    def listed(f: str) -> bool:  # by the globs of the package that holds it (data, data.locales, ...)
        *folders, name = f.split("/")
        return any(fnmatch(name, g) for g in globs.get(".".join(["itr_engine", "data", *folders]), []))

    left_out = [f for f in files if not listed(f)]
    assert left_out == []
