"""The lazy export tables (itr_engine.lazy): each public name written once, in the package's
``if TYPE_CHECKING:`` block, and nothing imported until a name is used."""

from __future__ import annotations

import importlib
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from itr_engine.lazy import homes

from .helpers import ROOT

LAZY = sorted(p for p in (ROOT / "itr_engine").rglob("__init__.py") if "exports(__name__" in p.read_text("utf-8"))

TOY = '''"""A toy lazy package."""
from __future__ import annotations

from typing import TYPE_CHECKING

from itr_engine.lazy import exports

if TYPE_CHECKING:
    from collections.abc import Sequence
    from .heavy import Thing as Thing
    from .heavy import helper
    from .light import answer as answer

__getattr__, __dir__ = exports(__name__, globals())
'''


@pytest.fixture
def toy(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[str]:
    package = tmp_path / "toy_lazy"
    package.mkdir()
    (package / "__init__.py").write_text(TOY, "utf-8")
    (package / "heavy.py").write_text("class Thing: ...\n\ndef helper() -> None: ...\n", "utf-8")
    (package / "light.py").write_text("answer = 42\n", "utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    yield "toy_lazy"
    for name in [m for m in sys.modules if m == "toy_lazy" or m.startswith("toy_lazy.")]:
        del sys.modules[name]


def test_the_table_is_the_explicit_re_exports(toy: str) -> None:
    module = importlib.import_module(toy)
    assert homes(module.__file__) == {"Thing": ".heavy", "answer": ".light"}
    assert module.__all__ == ["Thing", "answer"]
    assert "helper" not in dir(module) and "Thing" in dir(module)


def test_a_name_imports_its_module_on_first_use_only(toy: str) -> None:
    module = importlib.import_module(toy)
    assert f"{toy}.heavy" not in sys.modules
    assert module.answer == 42
    assert f"{toy}.heavy" not in sys.modules
    assert module.Thing.__module__ == f"{toy}.heavy"
    with pytest.raises(AttributeError, match="has no attribute 'helper'"):
        module.helper  # noqa: B018 (imported for annotations only: not public)


def test_star_import_gives_all(toy: str) -> None:
    namespace: dict[str, object] = {}
    exec(f"from {toy} import *", namespace)
    assert sorted(n for n in namespace if not n.startswith("__")) == ["Thing", "answer"]


@pytest.mark.parametrize("init", LAZY, ids=lambda p: p.parent.name)
def test_every_lazy_package_exports_what_it_re_exports(init: Path) -> None:
    package = ".".join(init.parent.relative_to(ROOT).parts)
    if package == "itr_engine.ros":
        pytest.importorskip("rclpy")
    module = importlib.import_module(package)
    table = homes(init)
    assert table and module.__all__ == sorted(table)
    for name, home in table.items():
        assert getattr(module, name) is getattr(importlib.import_module(home, package), name), name


def test_importing_the_package_reads_no_table() -> None:
    code = "import sys, itr_engine; print('__all__' in vars(itr_engine), 'ast' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]
