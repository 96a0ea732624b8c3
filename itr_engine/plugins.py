"""The registry: plug-ins found through Python entry points and the objects a host registers in
code (inquiry kinds), held by one :class:`Registry` object, in the manner of pluggy's
``PluginManager``.

Groups (the constants below are the only place their names are written):
``itr_engine.perception``, ``itr_engine.metrics``, ``itr_engine.policies``,
``itr_engine.parsers``, ``itr_engine.stores``. Built-ins are registered through the same entry
points as third-party plug-ins. A registry finds a group's entry points once, imports a plug-in
once and only when it is named, and makes a backend once (:meth:`Registry.make`). A plug-in
that fails to import, or raises when called (:func:`guarded`), is reported as a
``PluginError`` naming its group and name; the others keep working.

Each :class:`~itr_engine.Engine` owns a registry (the process's :func:`default_registry`
unless it is given its own), so two engines in one process can differ, and a test makes a
``Registry()`` of its own instead of cleaning a global table up. Code that looks a name up
outside an engine (the module functions here, ``inquiry.find``) asks the :func:`current`
registry: the default, or the one made current by ``with registry.active():``.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, TypeVar

from .errors import ItrError, PluginError

if TYPE_CHECKING:
    from importlib.metadata import EntryPoint

__all__ = ["GROUPS", "METRICS", "PARSERS", "PERCEPTION", "POLICIES", "STORES", "Plugins", "Registry", "current",
           "default_registry", "guarded", "load_plugin", "load_plugins", "plugin_names"]

PERCEPTION = "itr_engine.perception"
METRICS = "itr_engine.metrics"
POLICIES = "itr_engine.policies"
PARSERS = "itr_engine.parsers"
STORES = "itr_engine.stores"
GROUPS = (PERCEPTION, METRICS, POLICIES, PARSERS, STORES)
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


class Registry:
    """Every plug-in and registered object one engine (or a whole process) uses, each looked
    up by group and name. Thread-safe; nothing is imported until a plug-in is named."""

    def __init__(self) -> None:
        self._lock = threading.RLock()
        self._found: dict[str, dict[str, EntryPoint]] = {}
        self._added: dict[str, dict[str, Any]] = {}
        self._loaded: dict[tuple[str, str], Any] = {}
        self._failed: dict[tuple[str, str], PluginError] = {}
        self._made: dict[tuple[str, str], Any] = {}
        self._tables: dict[str, dict[str, Any]] = {}
        #: Entry points this registry has imported (each once).
        self.loads = 0

    def _entry_points(self, group: str) -> dict[str, EntryPoint]:
        _check(group)
        found = self._found.get(group)
        if found is not None:
            return found
        with self._lock:
            if group not in self._found:
                from importlib.metadata import entry_points  # 10 ms: only when a plug-in is looked for

                self._found[group] = {ep.name: ep for ep in entry_points(group=group)}
            return self._found[group]

    def names(self, group: str) -> list[str]:
        """The names installed or added in ``group``, without importing any of them."""
        return sorted({*self._entry_points(group), *self._added.get(group, {})})

    def add(self, group: str, name: str, plugin: Any) -> None:
        """Register ``plugin`` (what an entry point would load: a class or factory) as ``name``
        in ``group`` of this registry only; it comes before an entry point of that name."""
        _check(group)
        with self._lock:
            self._added.setdefault(group, {})[name] = plugin
            self._made.pop((group, name), None)

    def load(self, group: str, name: str) -> Any:
        """The plug-in ``name`` of ``group`` (imported once; a failure is kept and raised again)."""
        found = self._entry_points(group)
        added = self._added.get(group, {})
        if name in added:
            return added[name]
        key = (group, name)
        if key in self._loaded:
            return self._loaded[key]
        with self._lock:
            if key in self._loaded:
                return self._loaded[key]
            if key in self._failed:
                raise self._failed[key]
            if name not in found:
                known = ", ".join(self.names(group)) or "none installed"
                raise PluginError(f"no such plug-in (known: {known})", group=group, plugin=name)
            ep = found[name]
            self.loads += 1
            try:
                self._loaded[key] = ep.load()
            except Exception as exc:  # a plug-in may raise anything on import; report it by name
                self._failed[key] = PluginError(f"failed to load {ep.value!r}: {type(exc).__name__}: {exc}",
                                                group=group, plugin=name)
                raise self._failed[key] from exc
            return self._loaded[key]

    def make(self, group: str, name: str) -> Any:
        """The plug-in ``name`` of ``group`` called once (a backend may build its tables once),
        the same object afterwards; what the call raises is a PluginError naming it."""
        key = (group, name)
        if key in self._made:
            return self._made[key]
        with self._lock:
            if key not in self._made:
                factory = self.load(group, name)
                self._made[key] = guarded(factory, group=group, plugin=name, doing="could not be created:")
            return self._made[key]

    def plugins(self, group: str) -> Plugins:
        """Every plug-in of ``group`` (each imported once); failures are kept in ``errors``, not raised."""
        out = Plugins(group)
        for name in self.names(group):
            try:
                out.loaded[name] = self.load(group, name)
            except PluginError as exc:
                out.errors[name] = exc
        return out

    def table(self, name: str, seed: Callable[[], dict[str, T]]) -> dict[str, T]:
        """The registry's table ``name`` of objects registered in code (the inquiry kinds),
        ``seed()`` on first use. The caller owns the table's meaning; it lives as long as the registry."""
        table = self._tables.get(name)
        if table is None:
            with self._lock:
                table = self._tables.setdefault(name, seed())
        return table

    @contextmanager
    def active(self) -> Iterator[Registry]:
        """Within the block, :func:`current` is this registry (in this thread or task)."""
        token = _ACTIVE.set(self)
        try:
            yield self
        finally:
            _ACTIVE.reset(token)


_DEFAULT: list[Registry] = []
_DEFAULT_LOCK = threading.Lock()
_ACTIVE: ContextVar[Registry | None] = ContextVar("itr_engine_registry", default=None)


def default_registry() -> Registry:
    """The process's registry: what engines not given one of their own use."""
    if _DEFAULT:
        return _DEFAULT[0]
    with _DEFAULT_LOCK:
        if not _DEFAULT:
            _DEFAULT.append(Registry())
        return _DEFAULT[0]


def current() -> Registry:
    """The registry made active here (``with registry.active():``), else the process's."""
    return _ACTIVE.get() or default_registry()


def plugin_names(group: str) -> list[str]:
    """The names installed in ``group`` of the :func:`current` registry, without importing any."""
    return current().names(group)


def load_plugin(group: str, name: str) -> Any:
    """Import the one plug-in ``name`` of ``group`` (once per registry)."""
    return current().load(group, name)


def load_plugins(group: str) -> Plugins:
    """Every plug-in of ``group`` in the :func:`current` registry; failures in ``errors``."""
    return current().plugins(group)


def guarded(call: Callable[[], T], *, group: str, plugin: str, doing: str = "raised") -> T:
    """``call()``, with anything but an ItrError it raises reported as a PluginError naming the
    plug-in (a plug-in may raise anything; the engine goes on with the others)."""
    try:
        return call()
    except ItrError:
        raise
    except Exception as exc:  # a plug-in may raise anything; report it by name
        raise PluginError(f"{doing} {type(exc).__name__}: {exc}", group=group, plugin=plugin) from exc
