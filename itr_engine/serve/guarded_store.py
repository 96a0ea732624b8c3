"""A store plug-in from another distribution, each call guarded: what it raises beyond an
ItrError (a driver's own exception) is a PluginError naming the plug-in, so the server's
reply says which store failed (code ``plugin``) and the server goes on; so is what it returns
of another type than the protocol's (:class:`~.store.SessionStore`: ``get`` a
:class:`~.records.Stored` or ``None``, ``put`` and ``purge`` a whole number, ``ids`` a list of
text). The built-in stores raise StoreError themselves and are not wrapped."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, cast

from ..errors import PluginError
from ..plugins import STORES, guarded
from .records import Stored

__all__ = ["GuardedStore"]


class GuardedStore:
    """``store`` (opened by the plug-in ``scheme``) with every call guarded."""

    def __init__(self, store: Any, scheme: str) -> None:
        self.store = store
        self.scheme = scheme

    def _call(self, method: str, *args: Any, **kwargs: Any) -> Any:
        return guarded(lambda: getattr(self.store, method)(*args, **kwargs), group=STORES, plugin=self.scheme,
                       doing=f"{method}() raised")

    def _returned(self, method: str, value: Any, fits: Callable[[Any], bool], expected: str) -> Any:
        if not fits(value):
            raise PluginError(f"{method}() returned {_kind(value)}, not {expected} (itr_engine.serve.SessionStore)",
                              group=STORES, plugin=self.scheme)
        return value

    def get(self, session_id: str) -> Stored | None:
        got = self._returned("get", self._call("get", session_id), lambda v: v is None or (
            isinstance(v, Stored) and isinstance(v.record, dict) and _whole(v.version)),
            "None or a Stored(record: dict, version: int)")
        return cast("Stored | None", got)

    def put(self, session_id: str, record: dict[str, Any], *, version: int | None) -> int:
        return cast(int, self._returned("put", self._call("put", session_id, record, version=version), _whole,
                                        "the new version (an int)"))

    def delete(self, session_id: str) -> None:
        self._call("delete", session_id)

    def ids(self) -> list[str]:
        return list(self._returned("ids", self._call("ids"), lambda v: isinstance(v, (list, tuple)) and all(
            isinstance(i, str) for i in v), "a list of session ids (text)"))

    def purge(self) -> int:
        return cast(int, self._returned("purge", self._call("purge"), _whole, "how many sessions it forgot (an int)"))

    def close(self) -> None:
        self._call("close")


def _whole(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _kind(value: Any) -> str:
    """What a plug-in returned, in a few words (never its whole content: a record may be large)."""
    if value is None:
        return "None"
    if isinstance(value, tuple) and not isinstance(value, Stored):
        return f"a tuple of {len(value)}"
    return f"a {type(value).__name__}"
