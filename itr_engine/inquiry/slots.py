"""A kind's own slot of session state (a location question's region, a menu's last key), and
the checks any part of a snapshot passes before a session is built from it.

A slot comes back from a store or a client inside a snapshot, so nothing in it is trusted: a
kind reads its slot with these checks, and a field it does not know, a value of the wrong type
or out of range (a region outside the scene's image, or inverted) is one ``SessionError``
naming the field. Each check is constant or linear in what it reads.
"""

from __future__ import annotations

import math
from typing import Any, Protocol

from ..errors import SessionError
from ..geometry import Region
from ..scene import Scene

__all__ = ["MAX_COUNT", "MAX_TEXT", "KindState", "bad", "count", "fields", "ids", "no_state", "region", "text"]

MAX_COUNT = 1_000_000
MAX_TEXT = 10_000


class KindState(Protocol):
    """A kind's own slot of a session's narrowing (``InquiryKind.fresh_state``)."""

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-able fields, shared with nothing (read back by ``InquiryKind.load_state``)."""
        ...

    def reset(self, scene: Scene) -> None:
        """The inquiry starts again over ``scene`` (a reset, a correction)."""
        ...


def bad(field: str, why: str) -> SessionError:
    return SessionError(f"malformed session snapshot: {field} {why}")


def no_state(name: Any) -> SessionError:
    """The one refusal of a slot under a name that is no kind keeping state (none at all, an
    attribute's question, ``confirm``)."""
    return bad("kinds", f"names {str(name)[:40]!r}, which is no inquiry kind that keeps state")


def fields(data: Any, kind: str, known: tuple[str, ...]) -> dict[str, Any]:
    """``data``, ``kind``'s slot: a mapping of (at most) the fields ``known``."""
    if not isinstance(data, dict):
        raise bad(kind, f"must be a mapping of {' and '.join(known)}")
    unknown = [k for k in data if k not in known]
    if unknown:
        raise bad(kind, f"has {str(unknown[0])[:40]!r}, which is none of its fields ({', '.join(known)})")
    return data


def count(data: dict[str, Any], field: str) -> int:
    """``data[field]``, a whole number from 0 to MAX_COUNT (0 when absent)."""
    value = data.get(field, 0)
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= MAX_COUNT:
        raise bad(field, f"must be a whole number from 0 to {MAX_COUNT}")
    return value


def text(value: Any, field: str, *, optional: bool = False) -> Any:
    """``value``, text of at most MAX_TEXT characters (or ``None`` when ``optional``)."""
    if value is None and optional:
        return None
    if not isinstance(value, str) or len(value) > MAX_TEXT:
        raise bad(field, f"must be text of at most {MAX_TEXT} characters")
    return value


def ids(value: Any, field: str, known: frozenset[int]) -> list[int]:
    """A list of distinct ids of the scene's objects (``known``): linear in its length."""
    if not isinstance(value, list) or any(isinstance(v, bool) or not isinstance(v, int) for v in value):
        raise bad(field, "must be a list of object ids")
    for v in value:
        if v not in known:
            raise bad(field, f"names object {v}, which is not in the scene")
    if len(set(value)) != len(value):
        raise bad(field, "names an object more than once")
    return list(value)


def region(value: Any, field: str, scene: Scene) -> Region:
    """Four finite numbers, a region of ``scene``'s image: x0 <= x1, y0 <= y1, all inside it."""
    if not isinstance(value, list) or len(value) != 4 or any(
            isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) for v in value):
        raise bad(field, "must be four finite numbers")
    x0, y0, x1, y1 = (float(v) for v in value)
    if not (0 <= x0 <= x1 <= scene.width and 0 <= y0 <= y1 <= scene.height):
        raise bad(field, f"must be [x0, y0, x1, y1] with 0 <= x0 <= x1 <= {scene.width} and "
                         f"0 <= y0 <= y1 <= {scene.height} (the scene's image), not {value!r}"[:200])
    return (x0, y0, x1, y1)
