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

Scenes are kept once per digest (:func:`~.records.pack_scene`): every cached session of one
scene shares one :class:`Scene` (a start of a scene kept already takes the kept one), and a
session revived from its record takes the kept scene without reading the record's. The kept
scenes hold at most ``MAX_SCENE_OBJECTS`` objects and ``MAX_SCENES`` scenes, cached sessions'
scenes included: to keep another, the least recently used scene is let go, and the cached
sessions on it are detached with it (they stay in the store and come back when next used).
The cached sessions together count at most ``MAX_LIVE_OBJECTS`` objects (each its scene's;
a session's candidates and history grow with them), the oldest detached to make room. All
this accounting is a running total, O(1) per start, answer or revival.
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
from ..errors import ItrError, RequestError, SceneError, SessionError
from ..phrases import phrase
from .records import RECORD_FORMAT, DamagedRecord, as_session, pack_scene, unpack_scene
from .store import SessionStore, StoreConflict, StoreError, StoreUnknown

__all__ = ["MAX_LIVE", "MAX_LIVE_OBJECTS", "MAX_SCENES", "MAX_SCENE_OBJECTS", "SESSION_ID", "Live", "Sessions"]

MAX_LIVE = 1_000  # sessions cached in memory (a cache only: the store is the truth; others are revived)
#: Objects of the scenes kept read (by their digest: ``records.pack_scene``), so a session
#: revived from its record (answered on another server, or evicted) does not read its scene again;
#: the cached sessions' scenes among them: 30 scenes of 10,000 objects, about 230 MB.
MAX_SCENE_OBJECTS = 300_000
MAX_SCENES = 2_000  # scenes kept at most (however small)
#: Objects of the cached sessions' scenes, each session counted (a session's own state, its
#: candidates and their history, grows with its scene): 200 sessions of 10,000 objects.
MAX_LIVE_OBJECTS = 2_000_000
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

    @property
    def digest(self) -> str:
        """The digest its scene is kept by (made once per scene)."""
        return pack_scene(self.session.scene)["digest"]


@dataclass
class _Kept:
    """A scene kept by its digest, and the cached sessions on it."""

    scene: Scene
    sids: set[str]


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
        self._live_objects = 0  # len(scene.objects) summed over self._live
        self._scenes: OrderedDict[str, _Kept] = OrderedDict()
        self._scene_objects = 0  # len(scene.objects) summed over self._scenes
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
        """Cached sessions still in a dialogue (finished ones are not kept): O(1)."""
        return len(self._live)

    def share(self, scene: Scene) -> Scene:
        """The scene kept of ``scene``'s digest, one :class:`Scene` for every session on it
        (``scene`` itself, kept from now on, if none is)."""
        digest = pack_scene(scene)["digest"]
        with self._guard:
            kept, gone = self._keep(digest, scene)
        self._close(gone)
        return kept

    def objects(self, sid: str) -> int | None:
        """The objects of cached session ``sid``'s scene, None if it is not cached (no lock: for admission)."""
        live = self._live.get(sid)
        return None if live is None else len(live.session.scene.objects)

    def _cache(self, sid: str, live: Live) -> None:
        if live.session.finished:  # nothing more to answer: its record serves prompt and snapshot
            self._drop(sid)
            return
        with self._guard:
            old = self._unlive(sid)
            _, gone = self._keep(live.digest, live.session.scene)
            if old is not None and old.session is not live.session:
                gone.append(old)
            self._live[sid] = live
            self._live_objects += len(live.session.scene.objects)
            self._scenes[live.digest].sids.add(sid)
            while len(self._live) > 1 and (len(self._live) > self.max_live or self._live_objects > MAX_LIVE_OBJECTS):
                oldest = self._unlive(next(iter(self._live)))
                assert oldest is not None
                gone.append(oldest)
        self._close(gone)

    def _drop(self, sid: str) -> None:
        with self._guard:
            old = self._unlive(sid)
        self._close([old] if old is not None else [])

    def _unlive(self, sid: str) -> Live | None:
        """(Under the guard.) ``sid`` taken out of the cached sessions, if it was one."""
        old = self._live.pop(sid, None)
        if old is not None:
            self._live_objects -= len(old.session.scene.objects)
            kept = self._scenes.get(old.digest)
            if kept is not None:
                kept.sids.discard(sid)
        return old

    def _keep(self, digest: str, scene: Scene) -> tuple[Scene, list[Live]]:
        """(Under the guard.) The scene kept of ``digest`` (``scene``, kept now, if none was),
        made the most recently used; and the cached sessions on the scenes let go to make room
        (to be closed out of the guard)."""
        kept = self._scenes.get(digest)
        if kept is not None:
            self._scenes.move_to_end(digest)
            return kept.scene, []
        self._scenes[digest] = _Kept(scene, set())
        self._scene_objects += len(scene.objects)
        gone: list[Live] = []
        while len(self._scenes) > 1 and (self._scene_objects > MAX_SCENE_OBJECTS or len(self._scenes) > MAX_SCENES):
            _, oldest = self._scenes.popitem(last=False)
            self._scene_objects -= len(oldest.scene.objects)
            for other in oldest.sids:
                live = self._live.pop(other, None)
                if live is not None:
                    self._live_objects -= len(live.session.scene.objects)
                    gone.append(live)
        return scene, gone

    @staticmethod
    def _close(gone: list[Live]) -> None:
        for live in gone:
            live.session.close()  # detached from the flow's machine; the store keeps it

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
            if cached is not None:  # the most recently used: the last to be let go (in the middle of a request)
                self._live.move_to_end(sid)
                self._scenes.move_to_end(cached.digest)
        if cached is not None and cached.version == stored.version:
            return cached, stored.record
        live = self.revive(stored.record, stored.version, sid, previous=cached.session if cached else None)
        self._cache(sid, live)
        return live, stored.record

    def revive(self, record: dict[str, Any], version: int = 0, sid: str = "", *,
               previous: Session | None = None) -> Live:
        """A stored session, continued; if its flow has changed, as the flow declares. A record
        or a client's snapshot of format 1 has its scene inside its snapshot. ``previous``: the
        cached copy of an older version (what it derived that still holds is taken)."""
        flow = str(as_session(sid, record).get("flow", ""))
        engine = self._engines(flow)
        snapshot = record.get("snapshot")
        scene = self._scene(sid, record["scene"]) if record.get("format") == RECORD_FORMAT else \
            self._inline(snapshot)
        try:
            session = engine.resume(snapshot, scene=scene, previous=previous)
        except SessionError as exc:
            if not exc.flow_changed or engine.flow.spec.on_flow_change != "restart":
                raise RequestError("flow_changed" if exc.flow_changed else "bad_snapshot", str(exc)) from exc
            session = self._restart(engine, snapshot, scene)
        if scene is None:
            self.share(session.scene)  # (read from a snapshot: kept from now on, for the next revival)
        return Live(flow, session, version)

    def _inline(self, snapshot: Any) -> Scene | None:
        """A format 1 snapshot's own scene, read and shared (none: it has none that reads, and
        resuming it says what is wrong, as without a host)."""
        try:
            return self.share(Scene.from_dict(snapshot["scene"], source="snapshot")) if isinstance(
                snapshot, dict) and isinstance(snapshot.get("scene"), dict) else None
        except SceneError:
            return None

    def _scene(self, sid: str, packed: dict[str, str]) -> Scene:
        """A record's scene: the one kept of its digest when the record carries that very scene's
        packed text (compared, not unpacked: a record edited to name another scene's digest is
        not taken for it), else read from the record (checked in full) and kept."""
        with self._guard:
            kept = self._scenes.get(packed["digest"])
            if kept is not None and pack_scene(kept.scene)["zlib"] == packed["zlib"]:
                self._scenes.move_to_end(packed["digest"])
                return kept.scene
        return self.share(unpack_scene(sid, packed))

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
