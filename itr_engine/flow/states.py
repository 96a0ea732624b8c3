"""Reading one state of a flow file: what it asks (its inquiry kind), its prompts, its transitions."""

from __future__ import annotations

from typing import Any

from ..errors import ItrError
from ..inquiry.attribute import attribute_kind
from ..inquiry.base import InquiryKind
from ..inquiry.registry import ATTRIBUTE, KINDS, find, is_attribute
from ..inquiry.simple import SAY, SUBFLOW
from ..policies.base import ANY_ATTRIBUTE, DEFAULT_ORDER, LOCATION
from ..prompts import KindName
from .expr import ExprError, parse
from .names import COMMON_PLACEHOLDERS, NUMBERS, OUTCOMES, REPROMPT_PLACEHOLDERS, RESETS
from .reader import Reader, typename
from .source import Path
from .spec import FlowSpec, MenuOption, Retries, StateSpec, Text, TransitionSpec

__all__ = ["FINAL", "STATE_KEYS", "read_retries", "read_state"]

#: The kind of a final state (it asks nothing; not an inquiry kind).
FINAL = KindName("final")

STATE_KEYS = ("inquiry", "final", "subflow", "prompt", "prompts", "scope", "split", "options", "back", "next",
              "retries", "counted", "choose_when", "order", "reset", "attribute")
#: State keys that only some inquiry kinds take (each kind lists its own in ``keys``).
RETRY_KEYS = ("max", "nomatch", "noinput")
KIND_KEYS = ("options", "back", "split", "scope", "prompts", "choose_when", "order", "reset")
OPTION_KEYS = ("key", "label", "goto")
SCOPES = ("candidates", "scene")
AXES = ("x", "y")

def read_state(r: Reader, name: str, raw: Any, retries: Retries | None, exits: dict[str, str],
           locales: set[str], subflows: dict[str, FlowSpec]) -> StateSpec | None:
    path: Path = ("states", name)
    if not name.replace("_", "a").replace("-", "a").isalnum():
        r.fail(path, f"state name {name!r} must be letters, digits, '_' or '-'", key=True)
    data = r.mapping(raw, path, f"state {name!r}", STATE_KEYS)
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
    elif "prompts" in takes:
        state.prompts = _best_prompts(r, data.get("prompts"), (*path, "prompts"), allowed, locales)
    elif "subflow" not in data:
        r.fail(path, f"state {name!r} has no 'prompt' (what to {'say' if state.final else 'ask'})", key=True)
    state.counted = bool(data.get("counted", kind.counted if kind else False))
    if "counted" in data and not isinstance(data["counted"], bool):
        r.fail((*path, "counted"), "'counted' must be true or false")
    state.scope = r.string(data, "scope", path, default="candidates", choices=SCOPES) or "candidates"
    if "split" in data:
        state.split = _split(r, data["split"], (*path, "split"))
    state.retries = read_retries(r, data.get("retries"), (*path, "retries"), retries, locales, required=False)
    state.back = r.string(data, "back", path)
    _kind_keys(r, data, path, state, takes)
    if "options" in data:
        state.options = _options(r, data["options"], (*path, "options"), locales)
    elif "options" in takes:
        r.fail(path, f"{state.kind} state {name!r} has no 'options'", key=True)
    guards = set(kind.guards) if kind else set()
    if state.broken:
        guards = {g for k in KINDS.values() for g in k.guards}
    if state.subflow in subflows:
        guards = set(OUTCOMES) | {"always"}
    if "next" in data:
        state.transitions = _transitions(r, data["next"], (*path, "next"), guards, state)
    for key in KIND_KEYS:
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


def _best_prompts(r: Reader, raw: Any, path: Path, allowed: frozenset[str], locales: set[str]) -> dict[str, Text]:
    """A ``best`` state's prompts: ``location`` (a cut), one per attribute it names, and
    ``attribute`` for any other attribute (without one, the engine's own question is asked)."""
    if raw is None:
        r.fail(path[:-1], "a best state needs 'prompts' (at least 'location'; 'attribute' for any attribute, or "
               "one per attribute: category, color, ...)", key=True)
        return {}
    if not isinstance(raw, dict):
        r.fail(path, f"'prompts' must be a mapping of what is asked to its prompt, got {typename(raw)}")
        return {}
    if LOCATION not in raw:
        r.fail(path, f"'prompts' has no {LOCATION!r} (the policy may cut the candidates in two)", key=True)
    out = {}
    for ask, value in raw.items():
        if ask not in (LOCATION, ATTRIBUTE) and not is_attribute(ask):
            r.fail((*path, str(ask)), f"{str(ask)!r} is not an attribute (a prompt here is for 'location', "
                   "'attribute', or an attribute such as category or color)", key=True)
            continue
        # side, n: a location cut's; question: an attribute question's
        own = allowed - {"question"} if ask == LOCATION else (allowed - {"side", "where", "n"}) | {"question"}
        text = r.text(value, (*path, ask), own, locales)
        if text is not None:
            out[ask] = text
    return out


def _kind_keys(r: Reader, data: dict[str, Any], path: Path, state: StateSpec, takes: frozenset[str]) -> None:
    """``choose_when`` and ``order`` of a best state, ``reset`` of a say state."""
    if "choose_when" in data and "choose_when" in takes:
        raw = data["choose_when"]
        try:
            state.choose_when = parse(str(raw), guards=set(), numbers=set(NUMBERS))
        except ExprError as exc:
            r.fail((*path, "choose_when"), f"{exc} (choose_when reads numbers such as count)", offset=exc.offset)
    if "order" in data and "order" in takes:
        raw = data["order"]
        fine = isinstance(raw, list) and raw and len(set(map(str, raw))) == len(raw) and all(
            a in (ANY_ATTRIBUTE, LOCATION) or is_attribute(a) for a in raw)
        if not fine:
            r.fail((*path, "order"), f"'order' must list attributes (category, color, ...), {ANY_ATTRIBUTE!r} for "
                   f"every one the scene carries, and {LOCATION!r}, each once (default: {', '.join(DEFAULT_ORDER)})")
        else:
            state.order = tuple(raw)
    if "reset" in data and "reset" in takes:
        state.reset = r.string(data, "reset", path, choices=RESETS)


def _split(r: Reader, raw: Any, path: Path) -> tuple[str, ...]:
    axes = [raw] if isinstance(raw, str) else raw
    if not isinstance(axes, list) or not axes or any(a not in AXES for a in axes):
        r.fail(path, "'split' must be x, y, or a list of them in the order to alternate (e.g. [x, y])")
        return ("x", "y")
    return tuple(axes)


def _options(r: Reader, raw: Any, path: Path, locales: set[str]) -> list[MenuOption]:
    if not isinstance(raw, list) or not raw:
        r.fail(path, "'options' must be a list of {key, label, goto}")
        return []
    out: list[MenuOption] = []
    seen: dict[str, int] = {}
    for i, item in enumerate(raw):
        where = (*path, i)
        data = r.mapping(item, where, "a menu option", OPTION_KEYS)
        key = r.string(data, "key", where, required=True)
        goto = r.string(data, "goto", where, required=True)
        label = r.text(data["label"], (*where, "label"), COMMON_PLACEHOLDERS, locales) if "label" in data else None
        if "label" not in data:
            r.fail(where, "menu option has no 'label'")
        if key is None or goto is None or label is None:
            continue
        if len(key) != 1 or key not in "0123456789*#":
            r.fail((*where, "key"), f"menu key must be one digit, '*' or '#' (like a phone keypad), got {key!r}")
        elif key in ("0", "*"):
            r.fail((*where, "key"), f"menu key {key!r} is reserved: 0 repeats the menu, * goes back")
        if key in seen:
            r.fail((*where, "key"), f"duplicate menu key {key!r} (also option {seen[key] + 1})")
        seen[key] = i
        out.append(MenuOption(key, label, goto, where))
    return out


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
        if isinstance(value, (str, dict)):
            value = [value]
        if not isinstance(value, list) or not value:
            r.fail((*path, key), f"{key!r} must be a list of reprompts")
            lists[key] = ()
            continue
        texts = [r.text(v, (*path, key, i), allowed, locales) for i, v in enumerate(value)]
        lists[key] = tuple(t for t in texts if t is not None)
    return Retries(r.integer(data, "max", path, base.max if base else 2, 0, 20), lists["nomatch"], lists["noinput"])
