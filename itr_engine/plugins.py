"""Plug-ins found through Python entry points, loaded by one explicit call.

Groups: ``itr_engine.perception``, ``itr_engine.metrics``, ``itr_engine.policies``.
Built-ins are registered through the same entry points as third-party plug-ins.
A plug-in that fails to import is reported by name (``PluginError``) and the
others keep working; nothing is imported until :func:`load_plugins` is called.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib.metadata import entry_points
from typing import Any

from .errors import PluginError

__all__ = ["GROUPS", "Plugins", "load_plugins"]

GROUPS = ("itr_engine.perception", "itr_engine.metrics", "itr_engine.policies")


@dataclass
class Plugins:
    """The plug-ins of one group that loaded, and the errors of those that did not."""

    group: str
    loaded: dict[str, Any] = field(default_factory=dict)
    errors: dict[str, PluginError] = field(default_factory=dict)

    @property
    def names(self) -> list[str]:
        return sorted(self.loaded)

    def get(self, name: str) -> Any:
        if name in self.loaded:
            return self.loaded[name]
        if name in self.errors:
            raise self.errors[name]
        known = ", ".join(self.names) or "none installed"
        raise PluginError(f"no such plug-in (known: {known})", group=self.group, plugin=name)


def load_plugins(group: str) -> Plugins:
    """Import every entry point of ``group``; failures are kept in ``errors``, not raised."""
    if group not in GROUPS:
        raise PluginError(f"unknown plug-in group (known: {', '.join(GROUPS)})", group=group, plugin="*")
    out = Plugins(group)
    for ep in entry_points(group=group):
        try:
            out.loaded[ep.name] = ep.load()
        except Exception as exc:  # a plug-in may raise anything on import; report it by name
            out.errors[ep.name] = PluginError(f"failed to load {ep.value!r}: {type(exc).__name__}: {exc}",
                                              group=group, plugin=ep.name)
    return out
