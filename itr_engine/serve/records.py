"""A stored session's record, as every store writes and reads it, checked in full both ways.

A record is ``{"flow": name, "snapshot": Session.to_dict(), "turns": answers so far,
"last": {"turn", "reply"} or none, "write": a mark of the write}``, or a bookmark: ``{"bookmark":
session id, ...}``, which a front end keeps under an id of its own to find the session it runs
after a restart (``itr ros``); the ``sessions`` op lists no bookmark. Its version is a whole
number from 1. A record or version that is anything else (a store edited by hand, a bit
flipped) is a :class:`StoreError` naming the session, never an ``internal`` error deep in a
request, and ``itr store check`` does not count it readable.
"""

from __future__ import annotations

import json
import time
from typing import Any

from ..errors import StoreError

__all__ = ["MAX_RECORD", "MAX_TURNS", "RecordTooLarge", "cutoff", "decode", "encode", "version"]

#: Bytes of one stored record at most: a 10,000-object scene (the most a scene holds, within a
#: 1 MiB request) with its history and transcript fits many times over.
MAX_RECORD = 32 * 2**20
MAX_TURNS = 10**9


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
