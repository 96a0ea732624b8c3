"""Reading one state of a flow file: what it asks (its inquiry kind), its prompts, its transitions.

The keys every state shares are read here; a kind's own keys (``split``, ``options``,
``prompts``, ...) are the kind's to read (``InquiryKind.read_options``, :mod:`.keys`), and
a key of one kind on a state of another is refused here, naming the kinds that take it.
"""

from __future__ import annotations

from typing import Any

from ..errors import ItrError
from ..inquiry.attribute import attribute_kind
from ..inquiry.base import InquiryKind
from ..inquiry.registry import ATTRIBUTE, KINDS, find, is_attribute
from ..inquiry.simple import SAY, SUBFLOW
from ..prompts import KindName
from .expr import ExprError, parse
from .keys import StateKeys
from .names import COMMON_PLACEHOLDERS, NUMBERS, OUTCOMES, REPROMPT_PLACEHOLDERS
from .reader import Reader, typename
from .source import Path
from .spec import FlowSpec, Retries, StateSpec, Text, TransitionSpec

__all__ = ["COMMON_KEYS", "FINAL", "read_retries", "read_state", "state_keys"]

#: The kind of a final state (it asks nothing; not an inquiry kind).
FINAL = KindName("final")

#: The keys any state may have; the rest are the kinds' own (each kind lists its own in ``keys``).
COMMON_KEYS = ("inquiry", "final", "subflow", "prompt", "next", "retries", "counted", "attribute")
RETRY_KEYS = ("max", "nomatch", "noinput")


def _kind_keys() -> tuple[str, ...]:
    """The keys only some inquiry kinds take, in a stable order (the registered kinds')."""
    return tuple(dict.fromkeys(k for kind in KINDS.values() for k in sorted(kind.keys)))


def state_keys() -> tuple[str, ...]:
    """Every key a state may have: the common ones and every registered kind's own."""
    return (*COMMON_KEYS, *(k for k in _kind_keys() if k not in COMMON_KEYS))


def read_state(r: Reader, name: str, raw: Any, retries: Retries | None, exits: dict[str, str],
           locales: set[str], subflows: dict[str, FlowSpec]) -> StateSpec | None:
    path: Path = ("states", name)
    if not name.replace("_", "a").replace("-", "a").isalnum():
        r.fail(path, f"state name {name!r} must be letters, digits, '_' or '-'", key=True)
    data = r.mapping(raw, path, f"state {name!r}", state_keys())
    if not data and not isinstance(raw, dict):
        return None
    chosen = [k for k in ("inquiry", "final", "subflow") if k in data]
    if len(chosen) != 1:
        r.fail(path, f"state {name!r} needs exactly one of 'inquiry', 'final' or 'subflow'"
               + (f" (has {', '.join(chosen)})" if chosen else ""), key=True)
        return None
    state = StateSpec(name=name, kind=FINAL, path=path, exits=dict(exits), flow_file=r.src.file)
    if "final" in data:
        state.outcome = r.string(data, "final", path, choices=OUTCOMES)
    elif "subflow" in data:
        state.kind = SUBFLOW.name
        state.subflow = r.string(data, "subflow", path, choices=tuple(subflows) or ("<none declared>",))
    else:
        kind_name = r.string(data, "inquiry", path, choices=(*(k for k in KINDS if k != SUBFLOW.name), ATTRIBUTE))
        asked = _attribute(r, data, path) if kind_name == ATTRIBUTE else KINDS.get(kind_name or "")
        if "attribute" in data and kind_name not in (ATTRIBUTE, None):
            r.fail((*path, "attribute"), f"'attribute' goes with 'inquiry: attribute', not {kind_name}", key=True)
        state.kind = asked.name if asked else SAY.name
        state.broken = asked is None
    kind = find(state.kind)
    state.waits = kind is not None and kind.needs_answer
    takes = kind.keys if kind else frozenset()
    allowed = COMMON_PLACEHOLDERS | (kind.placeholders if kind else frozenset())
    if "prompt" in data:
        state.prompt = r.text(data["prompt"], (*path, "prompt"), allowed, locales)
    elif "prompts" not in takes and "subflow" not in data:  # a best state's prompts are its own
        r.fail(path, f"state {name!r} has no 'prompt' (what to {'say' if state.final else 'ask'})", key=True)
    state.counted = bool(data.get("counted", kind.counted if kind else False))
    if "counted" in data and not isinstance(data["counted"], bool):
        r.fail((*path, "counted"), "'counted' must be true or false")
    state.retries = read_retries(r, data.get("retries"), (*path, "retries"), retries, locales, required=False)
    state.back = r.string(data, "back", path)
    if kind is not None:
        state.kind_options = kind.read_options(StateKeys(r, data, path, locales, allowed, is_attribute))
    guards = set(kind.guards) if kind else set()
    if state.broken:
        guards = {g for k in KINDS.values() for g in k.guards}
    if state.subflow in subflows:
        guards = set(OUTCOMES) | {"always"}
    if "next" in data:
        state.transitions = _transitions(r, data["next"], (*path, "next"), guards, state)
    for key in _kind_keys():
        if key in data and key not in takes:
            kinds = ", ".join(k.name for k in KINDS.values() if key in k.keys)
            r.fail((*path, key), f"{key!r} has no meaning for a {state.kind} state (only {kinds})", key=True)
    if state.final and "next" in data:
        r.fail((*path, "next"), "a final state has no 'next'", key=True)
    return state


def _attribute(r: Reader, data: dict[str, Any], path: Path) -> InquiryKind | None:
    """The attribute an ``inquiry: attribute`` state asks about (``attribute: category``)."""
    name = r.string(data, "attribute", path)
    if name is None:
        if "attribute" not in data:
            r.fail(path, "an attribute question names its attribute ('attribute: category', 'attribute: color', ...)",
                   key=True)
        return None
    if name in KINDS and not is_attribute(name):
        r.fail((*path, "attribute"), f"{name!r} is a kind of question, not an attribute")
        return None
    try:
        return attribute_kind(name)
    except ItrError as exc:
        r.fail((*path, "attribute"), str(exc))
        return None


def _transitions(r: Reader, raw: Any, path: Path, guards: set[str], state: StateSpec) -> list[TransitionSpec]:
    items: list[tuple[Any, Any, Path]] = []
    if isinstance(raw, dict):
        items = [(guard, target, (*path, guard)) for guard, target in raw.items()]
    elif isinstance(raw, list):
        for i, entry in enumerate(raw):
            data = r.mapping(entry, (*path, i), "a transition", ("when", "goto"))
            if "goto" not in data:
                r.fail((*path, i), "transition has no 'goto'")
                continue
            items.append((data.get("when", "always"), data["goto"], (*path, i)))
    elif isinstance(raw, str):
        items = [("always", raw, path)]
    else:
        r.fail(path, "'next' must be a state name, a mapping of guard to state, or a list of {when, goto}")
    out: list[TransitionSpec] = []
    numbers = set() if state.kind == SUBFLOW.name else set(NUMBERS)
    for guard, target, where in items:
        if not isinstance(target, str) or not target:
            r.fail(where, f"transition target must be a state name, got {typename(target)}")
            continue
        text = "always" if guard in ("always", "else") else str(guard)
        try:
            expr = parse(text, guards=guards, numbers=numbers)
        except ExprError as exc:
            is_key = isinstance(raw, dict)
            r.fail(where, f"{exc} (in state {state.name!r}, a {state.kind} state)", key=is_key,
                   offset=0 if is_key else exc.offset)
            continue
        out.append(TransitionSpec(expr, target, where))
    return out


def read_retries(r: Reader, raw: Any, path: Path, base: Retries | None, locales: set[str],
             *, required: bool) -> Retries | None:
    if raw is None:
        return base
    data = r.mapping(raw, path, "'retries'", RETRY_KEYS)
    allowed = COMMON_PLACEHOLDERS | REPROMPT_PLACEHOLDERS
    lists: dict[str, tuple[Text, ...]] = {}
    for key in ("nomatch", "noinput"):
        value = data.get(key)
        if value is None:
            if base is None and required:
                r.fail(path, f"missing {key!r}: a list of reprompts, mildest first")
            lists[key] = base.nomatch if base and key == "nomatch" else base.noinput if base else ()
            continue
        if isinstance(value, dict) and any(isinstance(v, list) for v in value.values()):
            r.fail((*path, key), f"{key!r} must be a list of reprompts, each text or a mapping of locale to text "
                                 f"([{{en: ..., de: ...}}, ...]), not a mapping of locale to lists")
            lists[key] = ()
            continue
        if isinstance(value, (str, dict)):
            value = [value]
        if not isinstance(value, list) or not value:
            r.fail((*path, key), f"{key!r} must be a list of reprompts")
            lists[key] = ()
            continue
        texts = [r.text(v, (*path, key, i), allowed, locales) for i, v in enumerate(value)]
        lists[key] = tuple(t for t in texts if t is not None)
    return Retries(r.integer(data, "max", path, base.max if base else 2, 0, 20), lists["nomatch"], lists["noinput"])
