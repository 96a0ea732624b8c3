"""Public names imported on first use (PEP 562), for a package's small ``__init__``.

A package writes each public name once, as an explicit re-export in its
``if TYPE_CHECKING:`` block (``from .engine import Engine as Engine``, the form mypy
``--strict`` and pyright read as "exported"), and ends with::

    __getattr__, __dir__ = exports(__name__, globals())

On the first name asked for, :func:`homes` reads that block from the package's own source
(with :mod:`ast`, nothing is imported), giving where each name lives and ``__all__``; the
name's module is imported then, so ``import itr_engine.metrics`` costs nothing until a name
is used and a command imports only what it runs (``itr --help`` loads neither OpenCV nor the
engine). An import in the block without ``as`` of the same name is for annotations only and
is not exported.
"""

from __future__ import annotations

from collections.abc import Callable
from importlib import import_module
from pathlib import Path
from typing import Any

__all__ = ["exports", "homes"]


def homes(init: str | Path) -> dict[str, str]:
    """``{name: module}`` of the explicit re-exports in the ``if TYPE_CHECKING:`` block of the
    package source ``init``; ``module`` is relative to the package (``".engine"``)."""
    import ast  # only on a package's first lazy name; most commands have it already

    tree = ast.parse(Path(init).read_text(encoding="utf-8"), str(init))
    table: dict[str, str] = {}
    for node in tree.body:
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING":
            for item in node.body:
                if isinstance(item, ast.ImportFrom) and item.level:
                    home = "." * item.level + (item.module or "")
                    table.update((alias.name, home) for alias in item.names if alias.asname == alias.name)
    return table


def exports(package: str, namespace: dict[str, Any]) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """``(__getattr__, __dir__)`` for ``package``, whose globals are ``namespace``: its public
    names are those :func:`homes` reads from its own ``__init__``; ``__all__`` lists them."""
    table: dict[str, str] = {}

    def known() -> dict[str, str]:
        if not table:
            table.update(homes(namespace["__file__"]))
            namespace["__all__"] = sorted(table)
        return table

    def getattr_(name: str) -> Any:
        if name == "__all__":
            known()
            return namespace["__all__"]
        home = known().get(name)
        if home is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(import_module(home, package), name)
        namespace[name] = value  # once imported, a plain attribute
        return value

    def dir_() -> list[str]:
        return sorted({*namespace, *known(), "__all__"})

    return getattr_, dir_
