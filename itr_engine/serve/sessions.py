"""The server's sessions: the store is the truth, a bounded cache keeps recent ones ready.

Every turn reads the session's record and version from the store, applies the answer (to
the cached session only if it is of that very version, else to one revived from the
record), writes the result with a compare-and-set on the version, and only then keeps the
session and replies. So an answer is never half-applied: a failed or conflicting write
drops the changed session (it is never published), and an answer another server wrote in
between is never overwritten. A request may name the ``turn`` it answers (1 for the first
answer): a repeat of the last turn gets the stored reply again instead of being applied
twice, any other turn is refused with the session's turn count.

Sessions of different ids run at the same time (one lock per stripe of ids, not one for
the server); at most ``max_live`` are cached, and an evicted one is detached from its
flow's machine (its record stays in the store).
"""

from __future__ import annotations

import re
import threading
import time
import uuid
import zlib
from collections import OrderedDict
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

from .. import Engine, Scene, Session
from ..errors import ItrError, RequestError, SessionError
from ..phrases import phrase
from .records import RECORD_FORMAT, DamagedRecord, as_session, pack_scene, unpack_scene
from .store import SessionStore, StoreConflict, StoreError, StoreUnknown

__all__ = ["MAX_LIVE", "SESSION_ID", "Live", "Sessions"]

MAX_LIVE = 1_000  # sessions cached in memory (a cache only: the store is the truth; others are revived)
#: Objects of the scenes kept read (by their digest: ``records.pack_scene``), so a session
#: revived from its record (answered on another server, or evicted) does not read its scene again.
MAX_SCENE_OBJECTS = 200_000
SESSION_ID = re.compile(r"^[A-Za-z0-9_-]{1,64}$")
STRIPES = 256
LOCK_WAIT = 30.0  # seconds a request waits for another request on the same session
RETRIES = 3  # compare-and-set attempts of an answer without a turn number

Engines = Callable[[str], Any]  # flow name -> Engine


@dataclass
class Live:
    flow: str
    session: Session
    version: int


def new_id() -> str:
    """A session id made by the server: random and unguessable (122 bits)."""
    return uuid.uuid4().hex


class Sessions:
    """Sessions by id over a store (see the module's docstring)."""

    def __init__(self, store: SessionStore, engines: Engines, *, max_live: int = MAX_LIVE) -> None:
        self.store = store
        self._engines = engines
        self.max_live = max_live
        self._live: OrderedDict[str, Live] = OrderedDict()
        self._scenes: OrderedDict[str, Scene] = OrderedDict()
        self._guard = threading.Lock()
        self._stripes = [threading.Lock() for _ in range(STRIPES)]

    # -- locking and the cache ---------------------------------------------------------------
    @contextmanager
    def locked(self, sid: str) -> Iterator[None]:
        lock = self._stripes[zlib.crc32(sid.encode()) % STRIPES]
        if not lock.acquire(timeout=LOCK_WAIT):
            raise RequestError("busy", f"session {sid!r} is busy with another request; try again")
        try:
            yield
        finally:
            lock.release()

    def live_count(self) -> int:
        """Cached sessions still in a dialogue (finished ones are not kept)."""
        with self._guard:
            return sum(1 for live in self._live.values() if not live.session.finished)

    def objects(self, sid: str) -> int | None:
        """The objects of cached session ``sid``'s scene, None if it is not cached (no lock: for admission)."""
        live = self._live.get(sid)
        return None if live is None else len(live.session.scene.objects)

    def _cache(self, sid: str, live: Live) -> None:
        if live.session.finished:  # nothing more to answer: its record serves prompt and snapshot
            self._drop(sid)
            return
        with self._guard:
            old = self._live.pop(sid, None)
            self._live[sid] = live
            evicted = [self._live.popitem(last=False)[1] for _ in range(len(self._live) - self.max_live)]
        for gone in [*evicted, *([old] if old is not None and old.session is not live.session else [])]:
            gone.session.close()  # detached from the flow's machine; the store keeps it

    def _drop(self, sid: str) -> None:
        with self._guard:
            old = self._live.pop(sid, None)
        if old is not None:
            old.session.close()

    @staticmethod
    def check_id(sid: Any) -> str:
        if not isinstance(sid, str) or not SESSION_ID.fullmatch(sid):
            raise RequestError("bad_request", "a session id is 1-64 letters, digits, '_' or '-'")
        return sid

    # -- reading ----------------------------------------------------------------------------
    def current(self, sid: str) -> tuple[Live, dict[str, Any]]:
        """The session as the store has it now (the cached one if it is that version)."""
        stored = self.store.get(sid)
        if stored is None:
            self._drop(sid)
            raise RequestError("unknown_session", f"no session {sid!r} (it ended, or never was)")
        with self._guard:
            cached = self._live.get(sid)
        if cached is not None and cached.version == stored.version:
            return cached, stored.record
        live = self.revive(stored.record, stored.version, sid)
        self._cache(sid, live)
        return live, stored.record

    def revive(self, record: dict[str, Any], version: int = 0, sid: str = "") -> Live:
        """A stored session, continued; if its flow has changed, as the flow declares. A record
        or a client's snapshot of format 1 has its scene inside its snapshot."""
        flow = str(as_session(sid, record).get("flow", ""))
        engine = self._engines(flow)
        snapshot = record.get("snapshot")
        scene = self._scene(sid, record["scene"]) if record.get("format") == RECORD_FORMAT else None
        try:
            session = engine.resume(snapshot, scene=scene)
        except SessionError as exc:
            if not exc.flow_changed or engine.flow.spec.on_flow_change != "restart":
                raise RequestError("flow_changed" if exc.flow_changed else "bad_snapshot", str(exc)) from exc
            session = self._restart(engine, snapshot, scene)
        self._keep_scene(pack_scene(session.scene)["digest"], session.scene)
        return Live(flow, session, version)

    def _scene(self, sid: str, packed: dict[str, str]) -> Scene:
        """A record's scene: the one kept of that digest (if it was packed as this one), else read."""
        with self._guard:
            scene = self._scenes.get(packed["digest"])
            if scene is not None:
                self._scenes.move_to_end(packed["digest"])
        if scene is not None and pack_scene(scene)["zlib"] == packed["zlib"]:
            return scene
        return unpack_scene(sid, packed)

    def _keep_scene(self, key: str, scene: Scene) -> None:
        with self._guard:
            self._scenes[key] = scene
            self._scenes.move_to_end(key)
            total = sum(len(s.objects) for s in self._scenes.values())
            while total > MAX_SCENE_OBJECTS and len(self._scenes) > 1:
                total -= len(self._scenes.popitem(last=False)[1].objects)

    @staticmethod
    def _restart(engine: Engine, snapshot: Any, scene: Scene | None) -> Session:
        """A session of a changed flow begun again on its scene (``scene``, else its snapshot's),
        in its locale and with its prior (as far as the new flow has them); a snapshot without
        them is refused."""
        assert isinstance(snapshot, dict)
        try:
            scene = scene or Scene.from_dict(snapshot.get("scene"), source="snapshot")
            raw = snapshot.get("prior")
            prior = {int(i): float(w) for i, w in raw} if raw else None
            locale = snapshot.get("locale")
            session = engine.start(scene, locale=locale if locale in engine.flow.spec.locales else None, prior=prior)
        except (ItrError, TypeError, ValueError) as exc:
            raise RequestError("bad_snapshot", f"the flow has changed and the snapshot cannot begin it again: "
                               f"{exc}") from exc
        session.notice(phrase(session.locale, "flow_changed"))
        return session

    # -- writing ----------------------------------------------------------------------------
    def create(self, flow: str, session: Session, sid: str | None = None, extra: dict[str, Any] | None = None) -> str:
        """Store a new session under a new server-made id (or ``sid``, which must be free);
        ``extra`` is kept in its record for good (the frame it was started on: ``views``)."""
        named, sid = sid is not None, sid or new_id()
        packed = pack_scene(session.scene)
        record = {**(extra or {}), "format": RECORD_FORMAT, "flow": flow, "snapshot": session.to_dict(scene=False),
                  "scene": packed, "turns": 0, "updated": time.time()}
        try:
            version = self._put(sid, record, None)
        except StoreConflict as exc:
            session.close()
            if not named:  # the id is the server's own, new: the store is at fault, not the request
                raise StoreConflict(f"the store refused to create session {sid!r}, a new id this server made, as if "
                                    f"it existed ({exc}); nothing was started: send the request again") from exc
            raise RequestError("session_exists", f"session {sid!r} exists already; resume under a new id "
                               "(leave 'session' out and the server makes one)") from exc
        except BaseException:
            session.close()
            raise
        self._keep_scene(packed["digest"], session.scene)
        self._cache(sid, Live(flow, session, version))
        return sid

    def answer(self, sid: str, text: str, turn: int | None, reply: Callable[[str, Session], dict[str, Any]]
               ) -> dict[str, Any]:
        """Apply one answer (see the module's docstring); the reply, as stored with the turn."""
        for attempt in range(RETRIES):
            live, record = self.current(sid)
            done = int(record.get("turns", 0))
            if turn is not None:
                last = record.get("last")
                if turn == done and isinstance(last, dict) and last.get("turn") == turn:
                    return {**last["reply"], "repeated": True}  # a retry of an answer already applied
                if turn != done + 1:
                    raise RequestError("turn_mismatch", f"session {sid!r} has had {done} answers; the next is "
                                       f"turn {done + 1}, not {turn}")
            try:
                live.session.answer(text)
                out = {**reply(sid, live.session), "turn": done + 1}
                new = {**record, "format": RECORD_FORMAT, "flow": live.flow,
                       "snapshot": live.session.to_dict(scene=False), "scene": pack_scene(live.session.scene),
                       "turns": done + 1, "last": {"turn": done + 1, "reply": out},
                       "updated": time.time()}  # the rest (the frame 'view' shows) is kept as it was
                new.pop("scene_key", None)  # (a format 1 record's)
                version = self._put(sid, new, live.version)
            except StoreConflict:
                self._drop(sid)  # the changed copy is never published
                if turn is not None or attempt == RETRIES - 1:
                    raise
                continue  # another server answered first: read its version and apply on top of it
            except BaseException:
                self._drop(sid)
                raise
            live.version = version
            self._cache(sid, live)
            return out
        raise AssertionError("unreachable")  # pragma: no cover

    def _put(self, sid: str, record: dict[str, Any], version: int | None) -> int:
        """Write ``record`` (a compare-and-set on ``version``). A write whose outcome is unknown
        (no reply came) is found out before the reply, by its ``write`` mark read back: applied,
        not applied (``store``), or still unknown (``store_unknown``: resend with ``turn``)."""
        record["write"] = mark = new_id()
        try:
            return self.store.put(sid, record, version=version)
        except StoreUnknown as unknown:
            try:
                now = self.store.get(sid)
            except StoreError:
                raise unknown from None
            if now is not None and now.record.get("write") == mark:
                return now.version  # it was applied
            if (now is None and version is None) or (now is not None and now.version == version):
                raise StoreError(f"session {sid}: not saved ({unknown}); nothing was applied") from unknown
            raise

    def close(self, sid: str) -> None:
        try:
            held = self.store.get(sid) is not None
        except DamagedRecord:  # a record that cannot be read is closed all the same: removed
            held = True
        if not held:
            self._drop(sid)
            raise RequestError("unknown_session", f"no session {sid!r} (it ended, or never was)")
        self.store.delete(sid)
        self._drop(sid)
