"""Session stores: where the server keeps every session's snapshot; the store is the truth.

A store keeps, by session id, a record (the flow's name, ``Session.to_dict()``, the turns
answered and the last reply) and a version number. Every write is a compare-and-set: it
names the version it read, and a write over a version some other server wrote since fails
with :class:`StoreConflict` (never a silent overwrite). ``version=None`` creates a record
and fails if the id is taken. ``SQLiteStore`` (the default) needs no server: one file in
WAL mode, ``UPDATE ... WHERE version = ?`` in one transaction. ``RedisStore`` lets several
server processes share sessions (a Lua script does the compare-and-set atomically).
``MemoryStore`` is for tests and for hosts that do not need persistence.
"""

from __future__ import annotations

import json
import sqlite3
import threading
import time
from pathlib import Path
from typing import Any, NamedTuple, Protocol

from ..errors import StoreError

__all__ = ["MemoryStore", "RedisStore", "SQLiteStore", "SessionStore", "StoreConflict", "StoreError", "StoreUnknown",
           "Stored", "open_store"]

#: Seconds a store waits for a lock or a connection before it gives up (a locked SQLite file,
#: a stopped Redis): the request fails with code ``store``, the server goes on.
STORE_TIMEOUT = 2.0
#: Bytes of one stored record at most (a snapshot is a few KiB; the transcript is capped).
MAX_RECORD = 2 * 1024 * 1024


class StoreConflict(StoreError):
    """A write named a version that is no longer the stored one (another server wrote since),
    or created an id that is taken."""

    code = "conflict"


class StoreUnknown(StoreError):
    """A write whose outcome is not known: it was sent, and no answer came (a Redis reply
    that timed out, a connection lost mid-command). It may have been applied."""

    code = "store_unknown"


class Stored(NamedTuple):
    record: dict[str, Any]
    version: int


class SessionStore(Protocol):
    def get(self, session_id: str) -> Stored | None: ...

    def put(self, session_id: str, record: dict[str, Any], *, version: int | None) -> int:
        """Write ``record`` if the stored version is ``version`` (``None``: if there is none);
        the new version, or StoreConflict."""
        ...

    def delete(self, session_id: str) -> None: ...

    def ids(self) -> list[str]: ...


def _encode(session_id: str, record: dict[str, Any]) -> str:
    text = json.dumps(record, allow_nan=False)
    if len(text) > MAX_RECORD:
        raise StoreError(f"session {session_id}: the record would be {len(text)} bytes, over {MAX_RECORD}")
    return text


def _decode(session_id: str, text: str) -> dict[str, Any]:
    try:
        data = json.loads(text)
    except ValueError as exc:
        raise StoreError(f"session {session_id}: the stored record is not JSON ({exc})") from exc
    if not isinstance(data, dict):
        raise StoreError(f"session {session_id}: the stored record is not a JSON object")
    return data


def _conflict(session_id: str, version: int | None) -> StoreConflict:
    if version is None:
        return StoreConflict(f"session {session_id} exists already")
    return StoreConflict(f"session {session_id} was changed by another server since version {version}")


class MemoryStore:
    """Sessions in this process only."""

    def __init__(self) -> None:
        self._data: dict[str, tuple[int, str]] = {}
        self._lock = threading.Lock()

    def get(self, session_id: str) -> Stored | None:
        with self._lock:
            found = self._data.get(session_id)
        return Stored(_decode(session_id, found[1]), found[0]) if found else None

    def put(self, session_id: str, record: dict[str, Any], *, version: int | None) -> int:
        text = _encode(session_id, record)
        with self._lock:
            current = self._data.get(session_id)
            if (current[0] if current else None) != version:
                raise _conflict(session_id, version)
            new = (version or 0) + 1
            self._data[session_id] = (new, text)
        return new

    def delete(self, session_id: str) -> None:
        with self._lock:
            self._data.pop(session_id, None)

    def ids(self) -> list[str]:
        with self._lock:
            return sorted(self._data)


class SQLiteStore:
    """Sessions in one SQLite file (WAL; a write is one transaction, durable when it returns)."""

    def __init__(self, path: str | Path, *, timeout: float = STORE_TIMEOUT) -> None:
        self.path = str(path)
        try:
            self._db = sqlite3.connect(self.path, check_same_thread=False, isolation_level=None, timeout=timeout)
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=NORMAL")
            self._db.execute("CREATE TABLE IF NOT EXISTS sessions (id TEXT PRIMARY KEY, data TEXT NOT NULL, "
                             "updated REAL NOT NULL, version INTEGER NOT NULL DEFAULT 1)")
            columns = {row[1] for row in self._db.execute("PRAGMA table_info(sessions)")}
            if "version" not in columns:  # a store written before versions: every record is version 1
                self._db.execute("ALTER TABLE sessions ADD COLUMN version INTEGER NOT NULL DEFAULT 1")
        except sqlite3.Error as exc:
            raise StoreError(f"{self.path}: cannot open the session store: {exc}") from exc
        self._lock = threading.Lock()

    def _run(self, what: str, sql: str, args: tuple[Any, ...] = ()) -> list[Any]:
        with self._lock:
            try:
                return self._db.execute(sql, args).fetchall()
            except sqlite3.Error as exc:
                raise StoreError(f"{self.path}: cannot {what}: {exc}") from exc

    def get(self, session_id: str) -> Stored | None:
        rows = self._run(f"read session {session_id}", "SELECT data, version FROM sessions WHERE id = ?",
                         (session_id,))
        return Stored(_decode(session_id, rows[0][0]), int(rows[0][1])) if rows else None

    def put(self, session_id: str, record: dict[str, Any], *, version: int | None) -> int:
        text = _encode(session_id, record)
        with self._lock:
            try:
                if version is None:
                    cursor = self._db.execute("INSERT OR IGNORE INTO sessions (id, data, updated, version) "
                                              "VALUES (?, ?, ?, 1)", (session_id, text, time.time()))
                else:
                    cursor = self._db.execute("UPDATE sessions SET data = ?, updated = ?, version = version + 1 "
                                              "WHERE id = ? AND version = ?", (text, time.time(), session_id, version))
            except sqlite3.Error as exc:
                raise StoreError(f"{self.path}: cannot save session {session_id}: {exc}") from exc
        if cursor.rowcount != 1:
            raise _conflict(session_id, version)
        return 1 if version is None else version + 1

    def delete(self, session_id: str) -> None:
        self._run(f"delete session {session_id}", "DELETE FROM sessions WHERE id = ?", (session_id,))

    def ids(self) -> list[str]:
        return [r[0] for r in self._run("list sessions", "SELECT id FROM sessions ORDER BY id")]

    def backup(self, dest: str | Path) -> int:
        """A consistent copy of the store in the SQLite file ``dest`` (sqlite3's online backup,
        safe while servers write); the number of sessions copied."""
        target = Path(dest)
        if target.exists():
            raise StoreError(f"{target}: exists already; give a new file to back up into")
        try:
            with sqlite3.connect(target) as out, self._lock:
                self._db.backup(out)
            with sqlite3.connect(target) as out:
                return int(out.execute("SELECT COUNT(*) FROM sessions").fetchone()[0])
        except sqlite3.Error as exc:
            target.unlink(missing_ok=True)
            raise StoreError(f"cannot back up {self.path} into {target}: {exc}") from exc

    def check(self) -> dict[str, Any]:
        """SQLite's integrity check, the sessions and how many of their records read back."""
        verdict = self._run("check the file", "PRAGMA integrity_check")
        rows = self._run("read sessions", "SELECT id, data FROM sessions")
        readable = 0
        for sid, data in rows:
            try:
                _decode(sid, data)
                readable += 1
            except StoreError:
                pass
        return {"store": self.path, "integrity": ", ".join(str(r[0]) for r in verdict), "sessions": len(rows),
                "readable": readable}

    def checkpoint(self) -> None:
        """Fold the write-ahead log into the database file (so the .db alone holds everything)."""
        self._run("checkpoint", "PRAGMA wal_checkpoint(TRUNCATE)")

    def close(self) -> None:
        self.checkpoint()
        with self._lock:
            self._db.close()


# KEYS[1]: the session's hash; ARGV: expected version ("" = none), the record. A record stored
# before versions (a plain string) counts as version 1.
_CAS = """
local kind = redis.call('TYPE', KEYS[1]).ok
local current = ''
if kind == 'hash' then current = redis.call('HGET', KEYS[1], 'v')
elseif kind == 'string' then current = '1' end
if current ~= ARGV[1] then return 0 end
local new = tonumber(ARGV[1] == '' and '0' or ARGV[1]) + 1
if kind == 'string' then redis.call('DEL', KEYS[1]) end
redis.call('HSET', KEYS[1], 'v', new, 'd', ARGV[2])
return new
"""


class RedisStore:
    """Sessions in Redis, shared by every server process that points at it."""

    PREFIX = "itr:session:"

    def __init__(self, url: str, *, timeout: float = STORE_TIMEOUT) -> None:
        try:
            import redis
        except ImportError as exc:
            raise StoreError("the Redis store needs the 'redis' package (pip install 'itr_engine[redis]')") from exc
        self.url = url
        self._errors = redis.RedisError
        self._refused = (redis.ResponseError, redis.AuthenticationError)  # Redis answered: nothing was written
        self._r = redis.Redis.from_url(url, decode_responses=True, socket_timeout=timeout,
                                       socket_connect_timeout=timeout)
        try:
            self._r.ping()
            self._cas = self._r.register_script(_CAS)
        except redis.RedisError as exc:
            raise StoreError(f"{url}: cannot reach Redis: {exc}") from exc

    def _call(self, what: str, fn: Any, *args: Any) -> Any:
        try:
            return fn(*args)
        except self._errors as exc:
            raise StoreError(f"{self.url}: cannot {what}: {exc}") from exc

    def get(self, session_id: str) -> Stored | None:
        key = self.PREFIX + session_id
        kind = self._call("read a session", self._r.type, key)
        if kind == "string":
            raw = self._call("read a session", self._r.get, key)
            return Stored(_decode(session_id, str(raw)), 1) if raw is not None else None
        found = self._call("read a session", self._r.hmget, key, ["v", "d"])
        if found[0] is None or found[1] is None:
            return None
        return Stored(_decode(session_id, str(found[1])), int(found[0]))

    def put(self, session_id: str, record: dict[str, Any], *, version: int | None) -> int:
        text = _encode(session_id, record)
        expected = "" if version is None else str(version)
        try:
            new = int(self._cas([self.PREFIX + session_id], [expected, text]))
        except self._refused as exc:
            raise StoreError(f"{self.url}: cannot save session {session_id}: {exc}") from exc
        except self._errors as exc:  # sent, perhaps applied, and no reply came
            raise StoreUnknown(f"{self.url}: session {session_id} was sent to be saved and no reply came "
                               f"({exc}); it may have been saved") from exc
        if new == 0:
            raise _conflict(session_id, version)
        return new

    def delete(self, session_id: str) -> None:
        self._call("delete a session", self._r.delete, self.PREFIX + session_id)

    def ids(self) -> list[str]:
        keys = self._call("list sessions", lambda: list(self._r.scan_iter(self.PREFIX + "*")))
        return sorted(str(k)[len(self.PREFIX):] for k in keys)


def open_store(spec: str | None) -> SessionStore:
    """``None`` or ``memory`` -> MemoryStore; ``redis://...`` -> RedisStore; anything else is a SQLite path."""
    if spec is None or spec == "memory":
        return MemoryStore()
    if spec.startswith(("redis://", "rediss://", "unix://")):
        return RedisStore(spec)
    return SQLiteStore(spec)
