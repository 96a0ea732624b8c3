"""A store plug-in from another distribution, each call guarded: what it raises beyond an
ItrError (a driver's own exception) is a PluginError naming the plug-in, so the server's
reply says which store failed (code ``plugin``) and the server goes on. The built-in stores
raise StoreError themselves and are not wrapped."""

from __future__ import annotations

from typing import Any

from ..plugins import STORES, guarded

__all__ = ["GuardedStore"]


class GuardedStore:
    """``store`` (opened by the plug-in ``scheme``) with every call guarded."""

    def __init__(self, store: Any, scheme: str) -> None:
        self.store = store
        self.scheme = scheme

    def _call(self, method: str, *args: Any, **kwargs: Any) -> Any:
        return guarded(lambda: getattr(self.store, method)(*args, **kwargs), group=STORES, plugin=self.scheme,
                       doing=f"{method}() raised")

    def get(self, session_id: str) -> Any:
        return self._call("get", session_id)

    def put(self, session_id: str, record: dict[str, Any], *, version: int | None) -> int:
        return int(self._call("put", session_id, record, version=version))

    def delete(self, session_id: str) -> None:
        self._call("delete", session_id)

    def ids(self) -> list[str]:
        return list(self._call("ids"))

    def purge(self) -> int:
        return int(self._call("purge"))

    def close(self) -> None:
        self._call("close")
