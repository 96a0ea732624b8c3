"""Public names imported on first use (PEP 562), for a package's small ``__init__``.

A package lists where each of its public names lives; ``import itr_engine.metrics`` then
costs nothing until a name is used, so a command imports only what it runs (``itr
--help`` loads neither OpenCV nor the engine). Type checkers see the names through the
package's ``if TYPE_CHECKING:`` imports.
"""

from __future__ import annotations

from collections.abc import Callable
from importlib import import_module
from typing import Any

__all__ = ["exports"]


def exports(package: str, namespace: dict[str, Any], homes: dict[str, str]) -> tuple[
        Callable[[str], Any], Callable[[], list[str]]]:
    """``(__getattr__, __dir__)`` for ``package``, whose name ``n`` lives in ``.{homes[n]}``."""

    def getattr_(name: str) -> Any:
        home = homes.get(name)
        if home is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(import_module(f".{home}", package), name)
        namespace[name] = value  # once imported, a plain attribute
        return value

    def dir_() -> list[str]:
        return sorted({*namespace, *homes})

    return getattr_, dir_
