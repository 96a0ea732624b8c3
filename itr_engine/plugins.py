"""Plug-ins found through Python entry points, loaded once and by name where one is asked for.

Groups: ``itr_engine.perception``, ``itr_engine.metrics``, ``itr_engine.policies``, ``itr_engine.parsers``.
Built-ins are registered through the same entry points as third-party plug-ins.
A plug-in that fails to import is reported by name (``PluginError``) and the
others keep working; nothing is imported until one is asked for. What a plug-in
raises when called is wrapped the same way, by :func:`guarded`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cache
from typing import TYPE_CHECKING, Any, TypeVar

from .errors import ItrError, PluginError

if TYPE_CHECKING:
    from importlib.metadata import EntryPoint

__all__ = ["GROUPS", "Plugins", "forget", "guarded", "load_plugin", "load_plugins", "plugin_names"]

GROUPS = ("itr_engine.perception", "itr_engine.metrics", "itr_engine.policies", "itr_engine.parsers")
T = TypeVar("T")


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


def _check(group: str) -> None:
    if group not in GROUPS:
        raise PluginError(f"unknown plug-in group (known: {', '.join(GROUPS)})", group=group, plugin="*")


@cache
def _entry_points(group: str) -> dict[str, EntryPoint]:
    from importlib.metadata import entry_points  # 10 ms: only when a plug-in is looked for

    return {ep.name: ep for ep in entry_points(group=group)}


@cache
def _load(group: str, name: str) -> Any:
    ep = _entry_points(group)[name]
    try:
        return ep.load()
    except Exception as exc:  # a plug-in may raise anything on import; report it by name
        raise PluginError(f"failed to load {ep.value!r}: {type(exc).__name__}: {exc}", group=group,
                          plugin=name) from exc


def plugin_names(group: str) -> list[str]:
    """The names installed in ``group``, without importing any of them."""
    _check(group)
    return sorted(_entry_points(group))


def load_plugin(group: str, name: str) -> Any:
    """Import the one plug-in ``name`` of ``group`` (once per process)."""
    _check(group)
    if name not in _entry_points(group):
        known = ", ".join(plugin_names(group)) or "none installed"
        raise PluginError(f"no such plug-in (known: {known})", group=group, plugin=name)
    return _load(group, name)


def load_plugins(group: str) -> Plugins:
    """Every plug-in of ``group`` (each imported once per process); failures are kept in
    ``errors``, not raised."""
    _check(group)
    out = Plugins(group)
    for name in _entry_points(group):
        try:
            out.loaded[name] = _load(group, name)
        except PluginError as exc:
            out.errors[name] = exc
    return out


def forget() -> None:
    """Drop the entry points found and the plug-ins imported, so the next call looks again
    (for a host that installs plug-ins while it runs, and for tests)."""
    _entry_points.cache_clear()
    _load.cache_clear()


def guarded(call: Callable[[], T], *, group: str, plugin: str, doing: str = "raised") -> T:
    """``call()``, with anything but an ItrError it raises reported as a PluginError naming the
    plug-in (a plug-in may raise anything; the engine goes on with the others)."""
    try:
        return call()
    except ItrError:
        raise
    except Exception as exc:  # a plug-in may raise anything; report it by name
        raise PluginError(f"{doing} {type(exc).__name__}: {exc}", group=group, plugin=plugin) from exc
