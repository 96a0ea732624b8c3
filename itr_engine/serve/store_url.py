"""What a ``--store`` names: the store plug-in (its URL scheme, in any case) and, for SQLite,
the file. Nothing here opens a store (:func:`~itr_engine.serve.store.open_store` does)."""

from __future__ import annotations

import re
from pathlib import Path

from ..errors import StoreError

__all__ = ["sqlite_path", "store_scheme"]

#: A URL's scheme, with ``://`` or alone with its colon (``memory:``); any case.
_SCHEME = re.compile(r"([A-Za-z][A-Za-z0-9+.-]*):(?://|$)")


def sqlite_path(spec: str) -> Path:
    """The file a ``sqlite`` store spec names: a path, or ``sqlite://PATH`` (the scheme in any
    case), ``~`` expanded. No file (``sqlite://``) and SQLite's ``:memory:`` (a store that keeps
    nothing, which a log would call a SQLite store) are refused: the memory store is
    ``memory``."""
    found = _SCHEME.match(spec)
    path = spec[found.end():] if found and found.group(1).lower() == "sqlite" else spec
    if not path.strip():
        raise StoreError(f"{spec!r}: no file named; give sqlite://PATH, a path, or 'memory' for a store that keeps "
                         "nothing")
    if path.strip() == ":memory:":
        raise StoreError(f"{spec!r}: a SQLite store is a file; for a store that keeps nothing give 'memory'")
    return Path(path).expanduser()


def store_scheme(spec: str | None) -> str:
    """The store plug-in ``spec`` names: its URL scheme in lower case (``redis://...``,
    ``REDIS://...`` -> ``redis``; ``memory``, ``MEMORY``, ``memory:`` or none -> ``memory``);
    anything else is a path, ``sqlite``. An empty or blank spec names nothing: a StoreError."""
    if spec is None or spec.strip().lower() in ("memory", "memory:"):
        return "memory"
    if not spec.strip():
        raise StoreError("the store is named by a URL or a path, not by nothing (give --store FILE, a URL or "
                         "'memory')")
    found = _SCHEME.match(spec)
    return found.group(1).lower() if found else "sqlite"
