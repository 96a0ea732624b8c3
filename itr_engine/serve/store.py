"""Session stores: where the server keeps every session's snapshot; the store is the truth.

A store keeps, by session id, a record (the flow's name, ``Session.to_dict()``, the turns
answered and the last reply) and a version number. Every write is a compare-and-set: it
names the version it read, and a write over a version some other server wrote since fails
with :class:`StoreConflict` (never a silent overwrite). ``version=None`` creates a record
and fails if the id is taken. ``SQLiteStore`` (the default) needs no server: one file in
WAL mode, ``UPDATE ... WHERE version = ?`` in one transaction. ``RedisStore`` lets several
server processes share sessions (a Lua script does the compare-and-set atomically).
``MemoryStore`` is for tests and for hosts that do not need persistence.

Stores are plug-ins of the ``itr_engine.stores`` entry-point group, named by the URL scheme
they open (``sqlite``, ``redis``, ``rediss``, ``unix``, ``memory``; the built-ins' openers are
below): :func:`open_store` picks one by the scheme of what it is given, so a PostgreSQL
store is a distribution of its own with a ``postgresql`` entry point.
"""

from __future__ import annotations

import math
import sqlite3
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol, cast

from ..defaults import DEFAULT_EXPIRE
from ..errors import ItrError, StoreConflict, StoreError
from ..plugins import STORES, current, guarded
from . import records
from .records import MAX_RECORD, DamagedRecord, Stored, cutoff, decode, encode, version
from .store_url import sqlite_path, store_scheme

if TYPE_CHECKING:
    from ..plugins import Registry

__all__ = ["EXPIRE", "MAX_RECORD", "DamagedRecord", "MemoryStore", "RedisStore", "SQLiteStore", "SessionStore",
           "StoreConflict", "StoreError", "StoreUnknown", "Stored", "open_memory", "open_redis", "open_sqlite",
           "open_store", "sqlite_path", "store_scheme"]

#: Seconds a store waits for a lock or a connection before it gives up (a locked SQLite file,
#: a stopped Redis): the request fails with code ``store``, the server goes on.
STORE_TIMEOUT = 2.0
#: Seconds a session may go unwritten (no answer) before a store forgets it (``--expire``).
EXPIRE = DEFAULT_EXPIRE
#: Writes between two sweeps of the expired sessions (SQLite and memory; Redis expires keys itself).
SWEEP_EVERY = 1000


class StoreUnknown(StoreError):
    """A write whose outcome is not known: it was sent, and no answer came (a Redis reply
    that timed out, a connection lost mid-command). It may have been applied."""

    code = "store_unknown"


class SessionStore(Protocol):
    def get(self, session_id: str) -> Stored | None: ...

    def put(self, session_id: str, record: dict[str, Any], *, version: int | None) -> int:
        """Write ``record`` if the stored version is ``version`` (``None``: if there is none);
        the new version, or StoreConflict."""
        ...

    def delete(self, session_id: str) -> None: ...

    def ids(self) -> list[str]: ...

    def purge(self) -> int:
        """Forget the sessions idle past the store's expiry; how many."""
        ...

    def close(self) -> None:
        """Let the store's files or connections go (a server calls it once, when it stops)."""
        ...


def _conflict(session_id: str, version: int | None) -> StoreConflict:
    if version is None:
        return StoreConflict(f"session {session_id} exists already")
    return StoreConflict(f"session {session_id} was changed by another server since version {version}")


class MemoryStore:
    """Sessions in this process only (forgotten after ``expire`` seconds unwritten)."""

    def __init__(self, *, expire: float | None = EXPIRE) -> None:
        self.expire = expire
        self._data: dict[str, tuple[int, str, float]] = {}
        self._lock = threading.Lock()
        self._writes = 0

    def _current(self, session_id: str) -> tuple[int, str, float] | None:
        found = self._data.get(session_id)
        if found is not None and found[2] < cutoff(self.expire):
            del self._data[session_id]
            return None
        return found

    def get(self, session_id: str) -> Stored | None:
        with self._lock:
            found = self._current(session_id)
        return Stored(decode(session_id, found[1]), found[0]) if found else None

    def put(self, session_id: str, record: dict[str, Any], *, version: int | None) -> int:
        text = encode(session_id, record)
        with self._lock:
            current = self._current(session_id)
            if (current[0] if current else None) != version:
                raise _conflict(session_id, version)
            new = (version or 0) + 1
            self._data[session_id] = (new, text, time.time())
            self._writes += 1
        if self._writes % SWEEP_EVERY == 0:
            self.purge()
        return new

    def delete(self, session_id: str) -> None:
        with self._lock:
            self._data.pop(session_id, None)

    def ids(self) -> list[str]:
        with self._lock:
            return sorted(sid for sid in list(self._data) if self._current(sid) is not None)

    def purge(self) -> int:
        with self._lock:
            gone = [sid for sid, (_, _, when) in self._data.items() if when < cutoff(self.expire)]
            for sid in gone:
                del self._data[sid]
        return len(gone)

    def close(self) -> None:
        """Nothing to let go: the sessions go with the process."""


class SQLiteStore:
    """Sessions in one SQLite file (WAL; a write is one transaction, durable when it returns)."""

    def __init__(self, path: str | Path, *, timeout: float = STORE_TIMEOUT, expire: float | None = EXPIRE) -> None:
        self.path = str(path)
        self.expire = expire
        self._writes = 0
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
        rows = self._run(f"read session {session_id}", "SELECT data, version FROM sessions WHERE id = ? AND "
                         "updated >= ?", (session_id, cutoff(self.expire)))
        return Stored(decode(session_id, rows[0][0]), version(session_id, rows[0][1])) if rows else None

    def put(self, session_id: str, record: dict[str, Any], *, version: int | None) -> int:
        text = encode(session_id, record)
        with self._lock:
            try:
                if version is None:  # (an expired record of that id is gone)
                    self._db.execute("DELETE FROM sessions WHERE id = ? AND updated < ?",
                                     (session_id, cutoff(self.expire)))
                    cursor = self._db.execute("INSERT OR IGNORE INTO sessions (id, data, updated, version) "
                                              "VALUES (?, ?, ?, 1)", (session_id, text, time.time()))
                else:
                    cursor = self._db.execute("UPDATE sessions SET data = ?, updated = ?, version = version + 1 "
                                              "WHERE id = ? AND version = ? AND updated >= ?",
                                              (text, time.time(), session_id, version, cutoff(self.expire)))
                self._writes += 1
            except sqlite3.Error as exc:
                raise StoreError(f"{self.path}: cannot save session {session_id}: {exc}") from exc
        if cursor.rowcount != 1:
            raise _conflict(session_id, version)
        if self._writes % SWEEP_EVERY == 0:
            self.purge()
        return 1 if version is None else version + 1

    def delete(self, session_id: str) -> None:
        self._run(f"delete session {session_id}", "DELETE FROM sessions WHERE id = ?", (session_id,))

    def ids(self) -> list[str]:
        return [r[0] for r in self._run("list sessions", "SELECT id FROM sessions WHERE updated >= ? ORDER BY id",
                                        (cutoff(self.expire),))]

    def purge(self) -> int:
        with self._lock:
            try:
                return int(self._db.execute("DELETE FROM sessions WHERE updated < ?", (cutoff(self.expire),)).rowcount)
            except sqlite3.Error as exc:
                raise StoreError(f"{self.path}: cannot remove expired sessions: {exc}") from exc

    def recent(self, limit: int) -> list[str]:
        """The ids of the ``limit`` sessions written last, newest first (``sessions`` op)."""
        return [r[0] for r in self._run("list sessions", "SELECT id FROM sessions WHERE updated >= ? "
                                        "ORDER BY updated DESC, id LIMIT ?", (cutoff(self.expire), limit))]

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

    def check(self, resume: Callable[[str, dict[str, Any]], object] | None = None) -> dict[str, Any]:
        """SQLite's integrity check, the sessions and how many of their records read back:
        each record and version checked in full, and each session's record given to
        ``resume`` (a server's way to continue it: ``itr store check`` resumes each as a
        server would), which raises an :class:`~itr_engine.errors.ItrError` if it cannot.
        ``problems``: how many records failed, by the code of what they failed with
        (``store``: the record itself; ``bad_snapshot``, ``unknown_flow``...), ``first``: the
        first message of each."""
        verdict = self._run("check the file", "PRAGMA integrity_check")
        rows = self._run("read sessions", "SELECT id, data, version FROM sessions")
        readable = 0
        problems: dict[str, int] = {}
        first: dict[str, str] = {}
        for sid, data, number in rows:
            try:
                record = records.check(str(sid), data)
                version(sid, number)
                if resume is not None and "bookmark" not in record:
                    resume(str(sid), record)
                readable += 1
            except ItrError as exc:
                problems[exc.code] = problems.get(exc.code, 0) + 1
                first.setdefault(exc.code, str(exc)[:300])
        return {"store": self.path, "integrity": ", ".join(str(r[0]) for r in verdict), "sessions": len(rows),
                "readable": readable, "problems": problems, "first": first}

    def checkpoint(self) -> None:
        """Fold the write-ahead log into the database file (so the .db alone holds everything)."""
        self._run("checkpoint", "PRAGMA wal_checkpoint(TRUNCATE)")

    def close(self) -> None:
        self.checkpoint()
        with self._lock:
            self._db.close()


# KEYS[1]: the session's hash; ARGV: expected version ("" = none), the record, its expiry in
# seconds ("0": never). A record stored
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
if ARGV[3] ~= '0' then redis.call('EXPIRE', KEYS[1], ARGV[3]) end
return new
"""


class RedisStore:
    """Sessions in Redis, shared by every server process that points at it."""

    PREFIX = "itr:session:"

    def __init__(self, url: str, *, timeout: float = STORE_TIMEOUT, expire: float | None = EXPIRE) -> None:
        self.expire = expire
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
        if kind not in ("string", "hash", "none"):
            raise DamagedRecord(f"{self.url}: session {session_id}: its key is a Redis {kind}, not a session's "
                                "hash (written by another program?)")
        if kind == "string":
            raw = self._call("read a session", self._r.get, key)
            return Stored(decode(session_id, str(raw)), 1) if raw is not None else None
        found = self._call("read a session", self._r.hmget, key, ["v", "d"])
        if found[0] is None or found[1] is None:
            return None
        return Stored(decode(session_id, str(found[1])), version(session_id, found[0]))

    def put(self, session_id: str, record: dict[str, Any], *, version: int | None) -> int:
        text = encode(session_id, record)
        expected = "" if version is None else str(version)
        try:
            new = int(self._cas([self.PREFIX + session_id], [expected, text, str(math.ceil(self.expire or 0))]))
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

    def purge(self) -> int:
        return 0  # Redis forgets each session itself (every write sets its key's expiry)

    def close(self) -> None:
        self._r.close()


def open_memory(url: str, *, expire: float | None = EXPIRE) -> MemoryStore:
    """The ``memory`` store plug-in (``memory`` or ``memory://``)."""
    return MemoryStore(expire=expire)


def open_redis(url: str, *, expire: float | None = EXPIRE) -> RedisStore:
    """The ``redis``, ``rediss`` and ``unix`` store plug-ins (a Redis URL)."""
    return RedisStore(url, expire=expire)


def open_sqlite(url: str, *, expire: float | None = EXPIRE) -> SQLiteStore:
    """The ``sqlite`` store plug-in: a path, or ``sqlite://PATH`` (:func:`sqlite_path`); the
    expired sessions are purged."""
    store = SQLiteStore(sqlite_path(url), expire=expire)
    store.purge()
    return store


def open_store(spec: str | None, *, expire: float | None = EXPIRE, registry: Registry | None = None) -> SessionStore:
    """The store ``spec`` names, opened by the ``itr_engine.stores`` plug-in of its scheme
    (:func:`store_scheme`; ``registry``: where the plug-ins are found, the current one).
    Sessions unwritten for ``expire`` seconds are forgotten (none or 0: never). An unknown
    scheme is a StoreError listing the known ones; a plug-in that raises (opening, or a
    third party's store at work), a PluginError naming it."""
    reg = registry or current()
    scheme = store_scheme(spec)
    if scheme not in reg.names(STORES):
        raise StoreError(f"{spec}: no session store for the scheme {scheme!r} (known: {', '.join(reg.names(STORES))}; "
                         "a path is a SQLite file)")
    opener = reg.load(STORES, scheme)
    store = guarded(lambda: opener(spec if spec is not None else "memory", expire=expire), group=STORES, plugin=scheme,
                    doing="could not open the store:")
    if not str(getattr(opener, "__module__", "")).startswith("itr_engine."):
        from .guarded_store import GuardedStore

        store = GuardedStore(store, scheme)
    return cast(SessionStore, store)
