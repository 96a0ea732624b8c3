"""Session stores: where the server keeps every session's snapshot, so nothing is lost.

A store keeps, by session id, what ``Session.to_dict()`` gives plus the flow's name. The
server writes after every turn. ``SQLiteStore`` (the default) needs no server: one file in
WAL mode, one transaction per write. ``RedisStore`` lets several server processes share
sessions (a fleet of robots behind one service). ``MemoryStore`` is for tests and for hosts
that do not need persistence.
"""

from __future__ import annotations

import json
import sqlite3
import threading
import time
from pathlib import Path
from typing import Any, Protocol

from ..errors import StoreError

__all__ = ["MemoryStore", "RedisStore", "SQLiteStore", "SessionStore", "StoreError", "open_store"]


class SessionStore(Protocol):
    def load(self, session_id: str) -> dict[str, Any] | None: ...

    def save(self, session_id: str, record: dict[str, Any]) -> None: ...

    def delete(self, session_id: str) -> None: ...

    def ids(self) -> list[str]: ...


class MemoryStore:
    """Sessions in this process only."""

    def __init__(self) -> None:
        self._data: dict[str, str] = {}
        self._lock = threading.Lock()

    def load(self, session_id: str) -> dict[str, Any] | None:
        with self._lock:
            raw = self._data.get(session_id)
        return json.loads(raw) if raw is not None else None

    def save(self, session_id: str, record: dict[str, Any]) -> None:
        with self._lock:
            self._data[session_id] = json.dumps(record)

    def delete(self, session_id: str) -> None:
        with self._lock:
            self._data.pop(session_id, None)

    def ids(self) -> list[str]:
        with self._lock:
            return sorted(self._data)


class SQLiteStore:
    """Sessions in one SQLite file (WAL; a write is one transaction, durable when it returns)."""

    def __init__(self, path: str | Path) -> None:
        self.path = str(path)
        try:
            self._db = sqlite3.connect(self.path, check_same_thread=False, isolation_level=None, timeout=10)
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=NORMAL")
            self._db.execute("CREATE TABLE IF NOT EXISTS sessions (id TEXT PRIMARY KEY, data TEXT NOT NULL, "
                             "updated REAL NOT NULL)")
        except sqlite3.Error as exc:
            raise StoreError(f"{self.path}: cannot open the session store: {exc}") from exc
        self._lock = threading.Lock()

    def load(self, session_id: str) -> dict[str, Any] | None:
        with self._lock:
            row = self._db.execute("SELECT data FROM sessions WHERE id = ?", (session_id,)).fetchone()
        return json.loads(row[0]) if row else None

    def save(self, session_id: str, record: dict[str, Any]) -> None:
        text = json.dumps(record)
        with self._lock:
            try:
                self._db.execute("BEGIN IMMEDIATE")
                self._db.execute("INSERT INTO sessions (id, data, updated) VALUES (?, ?, ?) ON CONFLICT(id) DO "
                                 "UPDATE SET data = excluded.data, updated = excluded.updated",
                                 (session_id, text, time.time()))
                self._db.execute("COMMIT")
            except sqlite3.Error as exc:
                self._db.execute("ROLLBACK")
                raise StoreError(f"{self.path}: cannot save session {session_id}: {exc}") from exc

    def delete(self, session_id: str) -> None:
        with self._lock:
            self._db.execute("DELETE FROM sessions WHERE id = ?", (session_id,))

    def ids(self) -> list[str]:
        with self._lock:
            return [r[0] for r in self._db.execute("SELECT id FROM sessions ORDER BY id")]

    def close(self) -> None:
        with self._lock:
            self._db.close()


class RedisStore:
    """Sessions in Redis, shared by every server process that points at it."""

    PREFIX = "itr:session:"

    def __init__(self, url: str) -> None:
        try:
            import redis
        except ImportError as exc:
            raise StoreError("the Redis store needs the 'redis' package (pip install 'itr_engine[redis]')") from exc
        self.url = url
        self._r = redis.Redis.from_url(url, decode_responses=True, socket_timeout=5)
        try:
            self._r.ping()
        except redis.RedisError as exc:
            raise StoreError(f"{url}: cannot reach Redis: {exc}") from exc

    def load(self, session_id: str) -> dict[str, Any] | None:
        raw = self._r.get(self.PREFIX + session_id)
        return json.loads(str(raw)) if raw is not None else None

    def save(self, session_id: str, record: dict[str, Any]) -> None:
        self._r.set(self.PREFIX + session_id, json.dumps(record))

    def delete(self, session_id: str) -> None:
        self._r.delete(self.PREFIX + session_id)

    def ids(self) -> list[str]:
        return sorted(str(k)[len(self.PREFIX):] for k in self._r.scan_iter(self.PREFIX + "*"))


def open_store(spec: str | None) -> SessionStore:
    """``None`` or ``memory`` -> MemoryStore; ``redis://...`` -> RedisStore; anything else is a SQLite path."""
    if spec is None or spec == "memory":
        return MemoryStore()
    if spec.startswith(("redis://", "rediss://", "unix://")):
        return RedisStore(spec)
    return SQLiteStore(spec)
