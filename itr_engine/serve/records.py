"""A stored session's record, as every store writes and reads it, checked in full both ways.

A record (format 2) is ``{"format": 2, "flow": name, "snapshot": Session.to_dict(scene=False),
"scene": {"digest", "zlib"}, "turns": answers so far, "last": {"turn", "reply"} or none,
"write": a mark of the write}``, or a bookmark: ``{"bookmark": session id, ...}``, which a
front end keeps under an id of its own to find the session it runs after a restart (``itr
ros``); the ``sessions`` op lists no bookmark. Its version is a whole number from 1. A record
or version that is anything else (a store edited by hand, a bit flipped) is a
:class:`StoreError` naming the session, never an ``internal`` error deep in a request, and
``itr store check`` does not count it readable.

The scene is packed once per session (:func:`pack_scene`: its JSON, compressed, named by the
SHA-256 of that JSON) and every later record carries the same packed text as it is: an
answer neither writes the scene's JSON again nor reads it back (a server keeps the scenes it
has read by digest), and a 10,000-object scene adds about 150 KB to a record, not 2 MB. A
record of format 1 (no ``format``; the scene inside ``snapshot``, written by servers before
this one) is still read, and written back in format 2 at its next answer.
"""

from __future__ import annotations

import base64
import binascii
import hashlib
import json
import time
import zlib
from typing import Any, NamedTuple

from .. import Scene
from ..errors import SceneError, StoreError

__all__ = ["MAX_RECORD", "MAX_TURNS", "RECORD_FORMAT", "RecordTooLarge", "Stored", "check", "cutoff", "decode",
           "encode", "pack_scene", "unpack_scene", "version"]

#: Bytes of one stored record at most: a 10,000-object scene (the most a scene holds, within a
#: 1 MiB request) with its history and transcript fits many times over.
MAX_RECORD = 32 * 2**20
MAX_TURNS = 10**9
#: The format records are written in (1: the scene inside the snapshot, still read).
RECORD_FORMAT = 2
_FORMATS = (1, RECORD_FORMAT)


class Stored(NamedTuple):
    """What a store's ``get`` returns for a session it holds (``None`` for one it does not):
    its ``record`` (the JSON object ``put`` was given) and the ``version`` ``put`` returned."""

    record: dict[str, Any]
    version: int


class RecordTooLarge(StoreError):
    """A session whose record is over :data:`MAX_RECORD`: it can never be stored (``too_large``,
    not to be retried)."""

    code = "too_large"


def encode(session_id: str, record: dict[str, Any]) -> str:
    text = json.dumps(record, allow_nan=False)
    if len(text) > MAX_RECORD:
        raise RecordTooLarge(f"session {session_id}: the record would be {len(text)} bytes, over the {MAX_RECORD} a "
                             "store keeps; it cannot be saved (close the session; a smaller scene fits)")
    return text


def _whole(value: Any, low: int, high: int) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and low <= value <= high


def decode(session_id: str, text: str) -> dict[str, Any]:
    try:
        data = json.loads(text)
    except ValueError as exc:
        raise StoreError(f"session {session_id}: the stored record is not JSON ({exc})") from exc
    if not isinstance(data, dict):
        raise StoreError(f"session {session_id}: the stored record is not a JSON object")
    if "bookmark" in data:
        if not isinstance(data["bookmark"], str):
            raise StoreError(f"session {session_id}: the stored bookmark is malformed: 'bookmark' is not an id")
        return data
    form = data.get("format", 1)
    if form not in _FORMATS or isinstance(form, bool):
        raise StoreError(f"session {session_id}: the stored record is of format {str(form)[:16]!r}, which this server "
                         f"does not read (it reads {', '.join(map(str, _FORMATS))}; a newer server wrote it?)")
    scene = data.get("scene")
    if form == RECORD_FORMAT and not (isinstance(scene, dict) and isinstance(scene.get("zlib"), str)
                                      and _is_digest(scene.get("digest"))):
        raise StoreError(f"session {session_id}: the stored record is malformed: 'scene' is not {{digest, zlib}}")
    last = data.get("last")
    good_last = last is None or (isinstance(last, dict) and _whole(last.get("turn"), 1, MAX_TURNS)
                                 and isinstance(last.get("reply"), dict))
    problem = ("'flow' is not a name" if not isinstance(data.get("flow"), str) else
               "'snapshot' is not an object" if not isinstance(data.get("snapshot"), dict) else
               f"'turns' is not a whole number from 0 to {MAX_TURNS}" if not _whole(data.get("turns", 0), 0, MAX_TURNS)
               else "'last' is not {turn, reply}" if not good_last else None)
    if problem:
        raise StoreError(f"session {session_id}: the stored record is malformed: {problem}")
    return data


def check(session_id: str, text: str) -> dict[str, Any]:
    """A stored record read and checked in full, its packed scene too (``itr store check``;
    an answer checks the scene only when it reads it: once per server)."""
    data = decode(session_id, text)
    if data.get("format") == RECORD_FORMAT:
        unpack_scene(session_id, data["scene"])
    return data


def _is_digest(value: Any) -> bool:
    return isinstance(value, str) and len(value) == 64 and all(c in "0123456789abcdef" for c in value)


def pack_scene(scene: Scene) -> dict[str, str]:
    """``{"digest", "zlib"}``: the scene's JSON, compressed and in base64, and the SHA-256 of
    that JSON; made once per scene (a :class:`~itr_engine.scene.Scene` keeps it)."""
    def make() -> dict[str, str]:
        text = json.dumps(scene.to_dict(), allow_nan=False, separators=(",", ":")).encode()
        return {"digest": hashlib.sha256(text).hexdigest(), "zlib": base64.b64encode(zlib.compress(text)).decode()}

    return dict(scene.derived("packed", make))


def unpack_scene(session_id: str, packed: dict[str, str]) -> Scene:
    """The scene of a record's ``scene`` (:func:`pack_scene`), checked in full: its digest,
    its size (at most a scene file's) and every object."""
    limit = Scene.MAX_FILE
    try:
        unzip = zlib.decompressobj()
        text = unzip.decompress(base64.b64decode(packed["zlib"], validate=True), limit)
        if unzip.unconsumed_tail:
            raise StoreError(f"session {session_id}: the stored scene is over {limit} bytes")
    except (binascii.Error, ValueError, zlib.error) as exc:
        raise StoreError(f"session {session_id}: the stored scene is not compressed JSON ({exc})") from exc
    if hashlib.sha256(text).hexdigest() != packed["digest"]:
        raise StoreError(f"session {session_id}: the stored scene does not match its digest (the record is damaged)")
    try:
        scene = Scene.from_json(text.decode(), source="stored session")
    except (SceneError, UnicodeDecodeError) as exc:
        raise StoreError(f"session {session_id}: the stored scene is malformed: {exc}") from exc
    scene.derived("packed", lambda: dict(packed))
    return scene


def version(session_id: str, raw: Any) -> int:
    """A stored version, which must be a whole number from 1."""
    try:
        value = int(raw) if isinstance(raw, (int, str)) and not isinstance(raw, bool) else None
    except ValueError:
        value = None
    if value is None or value < 1:
        raise StoreError(f"session {session_id}: the stored version {str(raw)[:32]!r} is not a whole number from 1")
    return value


def cutoff(expire: float | None) -> float:
    """The time before which a session last written has expired (``expire`` seconds idle;
    none or 0: never)."""
    return time.time() - expire if expire else float("-inf")
