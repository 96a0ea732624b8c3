"""A stored session's record, as every store writes and reads it, checked in full both ways.

A record (format 2) is ``{"format": 2, "flow": name, "snapshot": Session.to_dict(scene=False),
"scene": {"digest", "zlib"}, "turns": answers so far, "last": {"turn", "reply"} or none,
"write": a mark of the write}``, or a bookmark: ``{"bookmark": session id, ...}``, which a
front end keeps under an id of its own to find the session it runs after a restart (``itr
ros``); the ``sessions`` op lists no bookmark, and a bookmark read as a session (its id given
to ``answer``) is a :class:`DamagedRecord`. Its version is a whole number from 1 to
:data:`MAX_VERSION`. A record or version that is anything else (a store edited by hand, a bit
flipped) is a :class:`DamagedRecord` (code ``store``) naming the session, never an
``internal`` error deep in a request; a listing leaves it out and counts it, and ``itr store
check`` does not count it readable.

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

__all__ = ["MAX_PACKING", "MAX_RECORD", "MAX_TURNS", "MAX_VERSION", "RECORD_FORMAT", "DamagedRecord", "RecordTooLarge",
           "Stored", "as_session", "check", "cutoff", "decode", "encode", "pack_scene", "unpack_scene", "version"]

#: Bytes of one stored record at most: a 10,000-object scene (the most a scene holds, within a
#: 1 MiB request) with its history and transcript fits many times over.
MAX_RECORD = 32 * 2**20
MAX_TURNS = 10**9
#: The largest version a store may hold (exact in every JSON reader and in Redis' Lua numbers;
#: one write a microsecond would take 285 years to reach it).
MAX_VERSION = 2**53
#: How many times its compressed size a packed scene may grow when unpacked: the scenes a
#: server packs grow at most about 50 times (10,000 equal objects); a "bomb" of whitespace or
#: repeated bytes grows about 1000 times and is refused while it is unpacked, before it is read.
MAX_PACKING = 256
#: The format records are written in (1: the scene inside the snapshot, still read).
RECORD_FORMAT = 2
_FORMATS = (1, RECORD_FORMAT)


class Stored(NamedTuple):
    """What a store's ``get`` returns for a session it holds (``None`` for one it does not):
    its ``record`` (the JSON object ``put`` was given) and the ``version`` ``put`` returned."""

    record: dict[str, Any]
    version: int


class DamagedRecord(StoreError):
    """A stored record (or version, or Redis key) that cannot be read as what it should be:
    the store answered, and what it holds is wrong (edited by hand, written by another
    program, a bit flipped). Code ``store``; a listing skips it and counts it."""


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
    except (ValueError, RecursionError) as exc:  # (nested past the parser's depth: damaged too)
        raise DamagedRecord(f"session {session_id}: the stored record is not JSON ({str(exc)[:200]})") from exc
    if not isinstance(data, dict):
        raise DamagedRecord(f"session {session_id}: the stored record is not a JSON object")
    if "bookmark" in data:
        if not isinstance(data["bookmark"], str):
            raise DamagedRecord(f"session {session_id}: the stored bookmark is malformed: 'bookmark' is not an id")
        return data
    form = data.get("format", 1)
    if form not in _FORMATS or isinstance(form, bool):
        raise DamagedRecord(f"session {session_id}: the stored record is of format {str(form)[:16]!r}, which this "
                            f"server does not read (it reads {', '.join(map(str, _FORMATS))}; newer?)")
    scene = data.get("scene")
    if form == RECORD_FORMAT and not (isinstance(scene, dict) and isinstance(scene.get("zlib"), str)
                                      and _is_digest(scene.get("digest"))):
        raise DamagedRecord(f"session {session_id}: the stored record is malformed: 'scene' is not {{digest, zlib}}")
    last = data.get("last")
    good_last = last is None or (isinstance(last, dict) and _whole(last.get("turn"), 1, MAX_TURNS)
                                 and isinstance(last.get("reply"), dict))
    problem = ("'flow' is not a name" if not isinstance(data.get("flow"), str) else
               "'snapshot' is not an object" if not isinstance(data.get("snapshot"), dict) else
               f"'turns' is not a whole number from 0 to {MAX_TURNS}" if not _whole(data.get("turns", 0), 0, MAX_TURNS)
               else "'last' is not {turn, reply}" if not good_last
               else "'updated' is not a time" if not _time(data.get("updated")) else None)
    if problem:
        raise DamagedRecord(f"session {session_id}: the stored record is malformed: {problem}")
    return data


def _time(value: Any) -> bool:
    return value is None or (isinstance(value, (int, float)) and not isinstance(value, bool)
                             and 0 <= value < 1e12)


def as_session(session_id: str, record: dict[str, Any]) -> dict[str, Any]:
    """``record`` (as :func:`decode` gave it), which is read as a session: a bookmark is not one."""
    if "bookmark" in record:
        raise DamagedRecord(f"session {session_id}: the stored record is a front end's bookmark of session "
                            f"{str(record['bookmark'])[:64]!r}, not a session")
    return record


def check(session_id: str, text: str) -> dict[str, Any]:
    """A stored record read and checked in full, its packed scene too (``itr store check``;
    an answer checks the scene only when it reads it: once per server). A bookmark is
    checked as one (it has no scene)."""
    data = decode(session_id, text)
    if "bookmark" not in data and data.get("format") == RECORD_FORMAT:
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
    its size (at most a scene file's, and at most :data:`MAX_PACKING` times its compressed
    size: a bomb stops while it is unpacked), its JSON exactly as :func:`pack_scene` writes it
    (no byte more: whitespace padding is refused, however small) and every object."""
    try:
        squeezed = base64.b64decode(packed["zlib"], validate=True)
        limit = min(Scene.MAX_FILE, MAX_PACKING * len(squeezed) + 2**16)
        unzip = zlib.decompressobj()
        text = unzip.decompress(squeezed, limit)
        if unzip.unconsumed_tail:
            raise DamagedRecord(f"session {session_id}: the stored scene unpacks to over {limit} bytes, more than "
                                f"a scene of {len(squeezed)} packed bytes needs (the record is damaged)")
    except (binascii.Error, ValueError, zlib.error) as exc:
        raise DamagedRecord(f"session {session_id}: the stored scene is not compressed JSON ({exc})") from exc
    if hashlib.sha256(text).hexdigest() != packed["digest"]:
        raise DamagedRecord(f"session {session_id}: the stored scene does not match its digest (the record is "
                            "damaged)")
    try:
        data = json.loads(text)
        if len(json.dumps(data, allow_nan=False, separators=(",", ":"))) != len(text):
            raise DamagedRecord(f"session {session_id}: the stored scene is not JSON as a server packs it (padded, "
                                f"{len(text)} bytes; the record is damaged)")
        scene = Scene.from_dict(data, source="stored session")
    except (SceneError, ValueError, RecursionError) as exc:  # (UnicodeDecodeError is a ValueError)
        raise DamagedRecord(f"session {session_id}: the stored scene is malformed: {exc}") from exc
    scene.derived("packed", lambda: dict(packed))
    return scene


def version(session_id: str, raw: Any) -> int:
    """A stored version, which must be a whole number from 1 to :data:`MAX_VERSION`."""
    try:
        value = int(raw) if (isinstance(raw, int) and not isinstance(raw, bool)) or (
            isinstance(raw, str) and len(raw) <= 20) else None
    except ValueError:
        value = None
    if value is None or not 1 <= value <= MAX_VERSION:
        raise DamagedRecord(f"session {session_id}: the stored version {str(raw)[:32]!r} is not a whole number from "
                            f"1 to 2^53 (the record is damaged)")
    return value


def cutoff(expire: float | None) -> float:
    """The time before which a session last written has expired (``expire`` seconds idle;
    none or 0: never)."""
    return time.time() - expire if expire else float("-inf")
