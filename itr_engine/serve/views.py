"""What a remote front end needs of a running session (``itr tui --connect``, ``itr web``).

Two ops, documented in ``docs/protocol.md``: ``view`` gives one session as a screen shows it
(the prompt, the scene's objects and their workload, the dialogue so far, the turn count and
a small JPEG of the frame the session was started on), ``sessions`` lists the newest sessions
in the store (for ``--session newest``). Nothing here writes a session; both read the store,
which is the truth, so what another server or client answered shows at the next ``view``.

The frame is kept in the session's record when ``start`` perceives an image (``frame_record``):
shrunk to fit 320x240 and JPEG-encoded in at most :data:`MAX_FRAME` bytes, so a record stays
small. A session started on a scene given as objects has no frame stored: ``view`` draws the
objects instead (as ``itr tui`` does for a scene file), directly at the frame's size, and keeps
the drawing with the scene (``Scene.derived``: a scene never changes), so the next view of it
costs no drawing.
"""

from __future__ import annotations

import base64
import sys
import threading
import time
from collections.abc import Iterator
from typing import TYPE_CHECKING, Any

from ..errors import RequestError
from ..limits import check
from .store import DamagedRecord, SessionStore, Stored

if TYPE_CHECKING:
    import numpy as np

#: The server (``server.Server``; not imported here: it imports this module).
Server = Any

__all__ = ["FRAME_SIZE", "LIGHT_OBJECTS", "MAX_FRAME", "MAX_LISTED", "MAX_SCAN", "SESSION_OPS", "costly",
           "frame_record", "op_sessions", "op_view"]

#: The largest frame kept, in pixels (a terminal thumbnail is at most about 100x70 pixels; a
#: browser draws the same cells).
FRAME_SIZE = (320, 240)
#: Bytes of a kept frame's JPEG at most (about 22 KB of base64 in the record).
MAX_FRAME = 16 * 1024
#: Sessions one ``sessions`` reply lists at most.
MAX_LISTED = 100
#: Records a ``sessions`` request reads at most, looking for open ones.
MAX_SCAN = 2000
_QUALITIES = (80, 65, 50, 35)
#: Ops whose cost grows with the session's scene even when it is cached: the view (its objects,
#: their workload, its drawing) and the snapshot (every object and candidate).
SESSION_OPS = ("view", "snapshot")
#: Objects of a session up to which a ``view`` or ``snapshot`` of it is light (tens of ms).
LIGHT_OBJECTS = 500


def costly(server: Server, request: dict[str, Any]) -> bool:
    """Whether ``request`` (light by its line) is heavy by what it names, judged on the event
    loop without reading the store: any request naming a session this server has not cached
    (an ``answer``, ``prompt``, ``view``, ...: its record is read, and its scene perhaps
    unpacked, at a cost its id does not tell); a ``view`` or ``snapshot`` of a cached session
    with more than :data:`LIGHT_OBJECTS` objects; a ``sessions`` listing (it reads up to
    :data:`MAX_SCAN` records)."""
    if request.get("op") == "sessions":  # (reads up to MAX_SCAN records)
        return True
    sid = request.get("session")
    if not isinstance(sid, str):
        return False
    count = server.sessions.objects(sid)
    return count is None or (request.get("op") in SESSION_OPS and count > LIGHT_OBJECTS)

#: The damaged records a listing has logged (each once per process), at most this many kept.
_LOGGED: set[str] = set()
_LOGGED_MAX = 10_000
_LOGGED_LOCK = threading.Lock()


def frame_record(image: np.ndarray) -> dict[str, Any]:
    """A BGR frame as the record keeps it: ``{"jpeg": base64, "width", "height"}``, shrunk to
    fit :data:`FRAME_SIZE` and encoded in at most :data:`MAX_FRAME` bytes (a lower quality,
    then a smaller size, until it fits)."""
    import cv2

    h, w = image.shape[:2]
    scale = min(1.0, FRAME_SIZE[0] / w, FRAME_SIZE[1] / h)
    while True:
        check("keeping the frame")
        size = (max(int(w * scale), 1), max(int(h * scale), 1))
        small = cv2.resize(image, size, interpolation=cv2.INTER_AREA) if scale < 1 else image
        for quality in _QUALITIES:
            ok, data = cv2.imencode(".jpg", small, [cv2.IMWRITE_JPEG_QUALITY, quality])
            if ok and len(data) <= MAX_FRAME:
                return {"jpeg": base64.b64encode(data.tobytes()).decode("ascii"), "width": size[0],
                        "height": size[1]}
        scale /= 2


def _flag(request: dict[str, Any], name: str, default: bool) -> bool:
    value = request.get(name, default)
    if not isinstance(value, bool):
        raise RequestError("bad_request", f"{name!r} is true or false")
    return value


def _count(request: dict[str, Any], name: str, low: int, high: int, default: int | None) -> int | None:
    value = request.get(name)
    if value is None:  # not given, or given as null: the default
        return default
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise RequestError("bad_request", f"{name!r} is a whole number from {low} to {high}")
    return value


def op_view(server: Server, request: dict[str, Any]) -> dict[str, Any]:
    """The ``view`` op: one session as a screen shows it (see docs/protocol.md)."""
    from ..metrics import flow_workload

    sid = server._sid(request)
    since = _count(request, "since", 0, 10**9, None)
    with_frame, with_snapshot = _flag(request, "frame", True), _flag(request, "snapshot", False)
    with server.sessions.locked(sid):
        live, record = server.sessions.current(sid)
        turn = int(record.get("turns", 0))
        if since is not None and since == turn:
            return {"session": sid, "turn": turn, "unchanged": True}
        session = live.session
        scene = session.scene
        snapshot = session.to_dict() if with_snapshot else None
        reply = {**server._state(sid, session), "turn": turn, "flow": live.flow, "locale": session.locale,
                 "scene": scene.to_dict(),
                 "workload": flow_workload(scene, server.engine(live.flow)).to_dict(),
                 "history": [{"role": e["role"], "text": e["text"]} for e in session.transcript]}
    if with_snapshot:
        reply["snapshot"] = snapshot
    if with_frame:
        frame = record.get("frame")
        if not isinstance(frame, dict):
            from ..perception import render_scene

            frame = scene.derived("view frame", lambda: frame_record(render_scene(scene, fit=FRAME_SIZE)))
        reply["frame"] = {**frame, "format": "jpeg"}
    return reply


def op_sessions(server: Server, request: dict[str, Any]) -> dict[str, Any]:
    """The ``sessions`` op: the newest sessions in the store, newest first (see docs/protocol.md)."""
    limit = _count(request, "limit", 1, MAX_LISTED, 20)
    assert limit is not None
    only_open = _flag(request, "open", False)
    store = server.store
    skipped: list[str] = []
    recent = getattr(store, "recent", None)
    if callable(recent):  # the SQLite store orders by its own column
        ids = [str(i) for i in recent(MAX_SCAN)]
        records: Iterator[tuple[str, Stored | None]] = ((sid, _readable(store, sid, skipped)) for sid in ids)
    else:
        ids = store.ids()
        if len(ids) > MAX_SCAN:
            raise RequestError("too_many", f"the store holds {len(ids)} sessions, more than the {MAX_SCAN} this "
                               "server reads to order them; name the session")
        found = [(sid, _readable(store, sid, skipped)) for sid in ids]
        records = iter(sorted(found, key=lambda f: -float(f[1].record.get("updated") or 0) if f[1] else 0))
    out = []
    for sid, stored in records:
        if stored is None or "bookmark" in stored.record:
            continue  # closed meanwhile, damaged, or a front end's bookmark of a session (itr ros), not one
        snapshot = stored.record.get("snapshot")
        finished = isinstance(snapshot, dict) and snapshot.get("result") is not None
        if only_open and finished:
            continue
        out.append({"session": sid, "flow": stored.record.get("flow"), "turn": int(stored.record.get("turns", 0)),
                    "finished": finished, "updated": stored.record.get("updated")})
        if len(out) == limit:
            break
    return {"sessions": out, "skipped": len(skipped), "time": round(time.time(), 3)}


def _readable(store: SessionStore, sid: str, skipped: list[str]) -> Stored | None:
    """The session ``sid`` as the store has it, or ``None`` when its record is damaged: a listing
    leaves it out (counted in ``skipped``; the server's log names it once) and goes on. A store
    that cannot be reached is still an error: a listing does not pretend it is empty."""
    try:
        return store.get(sid)
    except DamagedRecord as exc:
        skipped.append(sid)
        with _LOGGED_LOCK:
            new = sid not in _LOGGED and len(_LOGGED) < _LOGGED_MAX
            if new:
                _LOGGED.add(sid)
        if new:
            print(f"itr serve: a stored session cannot be read and is left out of listings: {exc}",
                  file=sys.stderr, flush=True)
        return None
