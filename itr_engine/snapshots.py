"""Session snapshots: the one schema a snapshot must match before a session is built from it.

A snapshot comes back from a store or from a client, so nothing in it is trusted: every
field is checked for type and range (a forged ``result``, a ``reprompt`` that is not text,
negative counters, unknown objects) and refused with one ``SessionError`` naming the field.

Format 2 keeps each inquiry kind's own slot of the narrowing under the kind's name
(``"kinds": {"location": {"region": ..., "split_step": ...}, "menu": {"menu_choice": ...}}``),
written and checked by the kind itself (``InquiryKind.load_state``), so this module knows no
kind's fields. Format 1 (before) had those fields flat beside the others; it is still read:
each of the two kinds that kept state then reads its slot from the flat fields.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from .errors import SceneError, SessionError
from .flow.names import OUTCOMES
from .flow.spec import FlowSpec
from .inquiry.base import checked_state
from .inquiry.narrowing import Narrowing
from .inquiry.registry import find, kind_of
from .inquiry.slots import MAX_COUNT, KindState, no_state
from .inquiry.slots import bad as _bad
from .inquiry.slots import count as _count
from .inquiry.slots import ids as _ids
from .inquiry.slots import text as _text
from .limits import check
from .options import MAX_WEIGHT
from .prompts import Result
from .scene import Scene

__all__ = ["MAX_TRANSCRIPT", "READS", "SNAPSHOT_FORMAT", "Snapshot", "read_snapshot"]

SNAPSHOT_FORMAT = 2
#: The formats read (1: the kinds' slots flat beside the other fields).
READS = (1, 2)
#: The kinds that kept state in format 1, each reading its slot from these flat fields.
_FORMAT_1_FIELDS = {"location": ("region", "split_step"), "menu": ("menu_choice",)}
#: Entries a session's transcript keeps (the newest): "repeat" for ever must not grow a session,
#: its snapshot or the time of each answer without bound.
MAX_TRANSCRIPT = 1000
_ROLES = ("person", "engine")


@dataclass
class Snapshot:
    """A checked snapshot, ready to continue a session from."""

    state: str
    locale: str | None
    scene: Scene
    prior: dict[int, float] | None
    narrowing: Narrowing
    questions: int
    retries: int
    messages: list[str]
    transcript: list[dict[str, Any]]
    reprompt: str | None
    result: Result | None

    def to_dict(self, spec: FlowSpec, scene: bool = True) -> dict[str, Any]:
        """The snapshot as JSON-able data, sharing nothing with the session it was taken of;
        without ``scene``, its scene is left out (a host that keeps it apart gives it back to
        :func:`read_snapshot`)."""
        return {"format": SNAPSHOT_FORMAT, "flow": spec.name, "digest": spec.digest, "state": self.state,
                "locale": self.locale, **({"scene": self.scene.to_dict()} if scene else {}), "reprompt": self.reprompt,
                "result": self.result.to_dict() if self.result else None, "questions": self.questions,
                "retries": self.retries, "messages": list(self.messages),
                "transcript": [dict(t) for t in self.transcript], **self.narrowing.to_dict(),
                "prior": [[i, w] for i, w in self.prior.items()] if self.prior is not None else None}


def _narrowing(data: dict[str, Any], scene: Scene, known: frozenset[int]) -> Narrowing:
    n = Narrowing.of(scene)
    n.candidates = _ids(data.get("candidates", n.candidates), "candidates", known)
    n.rejected = _ids(data.get("rejected", []), "rejected", known)
    history = data.get("history", [])
    if not isinstance(history, list) or len(history) > MAX_COUNT:
        raise _bad("history", "must be a list of lists of object ids")
    n.history = []
    for h in history:
        check("reading a session snapshot")
        n.history.append(_ids(h, "history", known))
    slots = data.get("slots", {})
    if not isinstance(slots, dict) or not all(isinstance(k, str) and isinstance(v, str) for k, v in slots.items()):
        raise _bad("slots", "must map attribute names to values (text)")
    n.slots = dict(slots)
    asked = data.get("asked", [])
    if not isinstance(asked, list) or not all(isinstance(a, str) for a in asked):
        raise _bad("asked", "must be a list of text")
    n.asked = list(asked)
    n.corrected = _ids(data["corrected"], "corrected", known) if data.get("corrected") is not None else None
    n.kinds = _kinds(_slots(data), scene)
    return n


def _slots(data: dict[str, Any]) -> Any:
    """The kinds' slots: format 2's ``kinds``; format 1's flat fields, each kind's own. A
    snapshot mixing the two (format 1 with ``kinds``, format 2 with a flat field) is refused."""
    flat = [f for fields in _FORMAT_1_FIELDS.values() for f in fields if f in data]
    if data["format"] == 2:
        if flat:
            raise _bad(flat[0], "is a field of format 1; format 2 keeps it in its kind's slot under 'kinds'")
        return data.get("kinds", {})
    if "kinds" in data:
        raise _bad("kinds", "is a field of format 2; format 1 keeps the kinds' state in flat fields")
    return {name: {f: data[f] for f in fields if f in data} for name, fields in _FORMAT_1_FIELDS.items()}


def _kinds(value: Any, scene: Scene) -> dict[str, KindState]:
    """Each kind's own slot, read and checked by the kind named."""
    if not isinstance(value, dict):
        raise _bad("kinds", "must map inquiry kinds to their state")
    out: dict[str, KindState] = {}
    for name, slot in value.items():
        kind = find(name) if isinstance(name, str) else None
        if kind is None:
            raise no_state(name)
        out[name] = checked_state(kind, kind.load_state(slot, scene), "load_state()")
    return out


def _prior(value: Any, known: frozenset[int]) -> dict[int, float] | None:
    """``[[id, weight], ...]``: distinct ids of the scene's objects (``known``), each with a
    number from 0 to MAX_WEIGHT (finite). One pass."""
    if not value:
        return None
    if not isinstance(value, list):
        raise _bad("prior", "must be a list of [object id, weight] pairs")
    out: dict[int, float] = {}
    for pair in value:  # type() is: JSON's exact int and float, never bool (10,000 pairs at once)
        if type(pair) is not list or len(pair) != 2:
            raise _bad("prior", "must be a list of [object id, weight] pairs")
        i, w = pair
        if type(i) is not int:
            raise _bad("prior", "must be a list of object ids, each with its weight")
        if i not in known:
            raise _bad("prior", f"names object {i}, which is not in the scene")
        if type(w) is not float and type(w) is not int:
            raise _bad("prior", "weights must be numbers")
        if not 0 <= w <= MAX_WEIGHT:  # (NaN too)
            raise _bad("prior", f"weight of object {i} must be a number from 0 to {MAX_WEIGHT:g}, got {w}")
        out[i] = float(w)
    if len(out) != len(value):
        raise _bad("prior", "names an object more than once")
    return out


def _transcript(value: Any) -> list[dict[str, Any]]:
    if not isinstance(value, list) or len(value) > MAX_TRANSCRIPT:
        raise _bad("transcript", f"must be a list of at most {MAX_TRANSCRIPT} entries")
    out = []
    for entry in value:
        if not isinstance(entry, dict) or set(entry) != {"role", "state", "text"} or entry["role"] not in _ROLES:
            raise _bad("transcript", "entries must be {role: person|engine, state, text}")
        out.append({"role": entry["role"], "state": _text(entry["state"], "transcript state"),
                    "text": _text(entry["text"], "transcript text")})
    return out


def _result(value: Any, scene: Scene) -> Result | None:
    if value is None:
        return None
    if not isinstance(value, dict) or value.get("outcome") not in OUTCOMES:
        raise _bad("result", f"must have an outcome of {', '.join(OUTCOMES)}")
    obj = value.get("object")
    if obj is not None:
        if not isinstance(obj, dict):
            raise _bad("result", "object must be one of the scene's")
        _ids([obj.get("id")], "result object", scene.id_set)
    return Result(value["outcome"], scene.by_id(obj["id"]) if obj else None, _count(value, "questions"))


def read_snapshot(data: Any, spec: FlowSpec, *, scene: Scene | None = None) -> Snapshot:
    """Check ``data`` against the snapshot schema for flow ``spec``; a SessionError says what is
    wrong. ``scene``: the snapshot's scene, read before from this very snapshot's ``scene`` (a
    host's cache of it); it is taken as it is, the rest is checked against it."""
    if not isinstance(data, dict) or type(data.get("format")) is not int or data["format"] not in READS:
        shown = str(data.get("format"))[:20] if isinstance(data, dict) else "none"
        raise SessionError(f"not a session snapshot ('format' must be the whole number "
                           f"{' or '.join(map(str, READS))}, not {shown})")
    if data.get("flow") != spec.name or data.get("digest") != spec.digest:
        raise SessionError(f"snapshot is of flow {data.get('flow')!r} ({data.get('digest')}), but this engine "
                           f"runs {spec.name!r} ({spec.digest}); the flow has changed",
                           flow_changed=data.get("flow") == spec.name)
    state = data.get("state")
    if not isinstance(state, str) or state not in spec.states:
        raise SessionError(f"snapshot state {state!r} is not in flow {spec.name!r}")
    if scene is None:
        try:
            scene = Scene.from_dict(data.get("scene"), source="snapshot")
        except SceneError as exc:
            raise SessionError(f"malformed session snapshot: {exc}") from exc
    locale = data.get("locale")
    if locale is not None and not isinstance(locale, str):
        raise _bad("locale", "must be text")
    known = scene.id_set
    prior = _prior(data.get("prior"), known)
    messages = data.get("messages", [])
    if not isinstance(messages, list) or len(messages) > MAX_TRANSCRIPT:
        raise _bad("messages", "must be a list of text")
    snap = Snapshot(state=state, locale=locale, scene=scene, prior=prior, narrowing=_narrowing(data, scene, known),
                    questions=_count(data, "questions"), retries=_count(data, "retries"),
                    messages=[_text(m, "messages") for m in messages],
                    transcript=_transcript(data.get("transcript", [])),
                    reprompt=_text(data.get("reprompt"), "reprompt", optional=True),
                    result=_result(data.get("result"), scene))
    _possible(snap, spec)
    return snap


def _possible(snap: Snapshot, spec: FlowSpec) -> None:
    """Refuse a snapshot in a state no dialogue of the flow can be in (a forged one): a result
    only in a final state of its outcome, "identified" with its object and only then; a state
    that asks about the objects with some left; "is this it?" about exactly one (its "yes"
    identifies it, and the engine identifies only a single candidate)."""
    state = spec.states[snap.state]
    result, left = snap.result, len(snap.narrowing.candidates)
    if result is not None:
        if not state.final or (state.outcome or "abandoned") != result.outcome:
            raise _bad("result", f"{result.outcome!r} is not the outcome of state {snap.state!r}")
        if (result.object is not None) != (result.outcome == "identified"):
            raise _bad("result", "names an object exactly when the outcome is 'identified'")
        return
    if state.final:
        raise _bad("result", f"is missing, though state {snap.state!r} is final")
    kind = kind_of(state.kind)
    if state.waits and kind.needs_objects and left == 0:
        raise _bad("candidates", f"are none, and state {snap.state!r} asks about them")
    if kind.name == "confirm" and left != 1:
        raise _bad("candidates", f"are {left}; 'is this it?' ({snap.state!r}) asks about exactly one")
