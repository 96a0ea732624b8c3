"""Reading a flow file into a :class:`FlowSpec`, every problem collected with its position."""

from __future__ import annotations

import hashlib
import string
from importlib import resources
from pathlib import Path as FsPath
from typing import Any

from ..errors import FlowError, FlowValidationError, Problem
from ..suggest import suggest
from .expr import ExprError, parse
from .kinds import BEST_ASKS, COMMON_PLACEHOLDERS, KINDS, NUMBERS, OUTCOMES, REPROMPT_PLACEHOLDERS, RESETS
from .source import Path, Source, load_source
from .spec import FlowSpec, MenuOption, Retries, StateSpec, Text, TransitionSpec

__all__ = ["load_flow", "load_flow_text", "packaged_flow", "packaged_flows"]

FLOW_KEYS = ("flow", "version", "description", "locale", "max_questions", "policy", "on_flow_change", "start",
             "retries", "exits", "subflows", "states")
STATE_KEYS = ("inquiry", "final", "subflow", "prompt", "prompts", "scope", "split", "options", "back", "next",
              "retries", "counted", "choose_when", "order", "reset")
RETRY_KEYS = ("max", "nomatch", "noinput")
EXIT_KEYS = ("nomatch", "quit", "max_questions", "empty")
OPTIONAL_EXIT_KEYS = ("empty",)  # a scene with no objects: default, the max_questions exit
OPTION_KEYS = ("key", "label", "goto")
SCOPES = ("candidates", "scene")
AXES = ("x", "y")
FORMAT_VERSION = 1


class _Reader:
    """Reads one file's data; appends problems instead of stopping at the first."""

    def __init__(self, source: Source, problems: list[Problem]) -> None:
        self.src = source
        self.problems = problems

    def fail(self, path: Path, message: str, *, key: bool = False, offset: int = 0) -> None:
        self.problems.append(self.src.problem(path, message, key=key, offset=offset))

    def mapping(self, value: Any, path: Path, what: str, allowed: tuple[str, ...]) -> dict[str, Any]:
        if not isinstance(value, dict):
            self.fail(path, f"{what} must be a mapping, got {_typename(value)}")
            return {}
        for key in value:
            if key not in allowed:
                self.fail((*path, key), f"unknown key {key!r} in {what}{suggest(key, allowed)}", key=True)
        return value

    def string(self, data: dict[str, Any], key: str, path: Path, *, required: bool = False,
               default: str | None = None, choices: tuple[str, ...] = ()) -> str | None:
        if key not in data:
            if required:
                self.fail(path, f"missing {key!r}")
            return default
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, (str, int)) or str(value).strip() == "":
            self.fail((*path, key), f"{key!r} must be a non-empty string, got {_typename(value)}")
            return default
        text = str(value)
        if choices and text not in choices:
            self.fail((*path, key), f"{key!r} must be one of {', '.join(choices)}, got {text!r}"
                      f"{suggest(text, choices)}")
            return default
        return text

    def integer(self, data: dict[str, Any], key: str, path: Path, default: int, low: int, high: int) -> int:
        if key not in data:
            return default
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
            self.fail((*path, key), f"{key!r} must be an integer from {low} to {high}, got {value!r}")
            return default
        return value

    def text(self, value: Any, path: Path, allowed: frozenset[str], locales: set[str]) -> Text | None:
        if isinstance(value, str):
            by_locale = {"": value}
        elif isinstance(value, dict) and value and all(isinstance(v, str) for v in value.values()):
            by_locale = dict(value)
            locales.update(by_locale)
        else:
            self.fail(path, f"a prompt must be text, or a mapping of locale to text; got {_typename(value)}")
            return None
        for locale, text in by_locale.items():
            where = (*path, locale) if locale else path
            if not text.strip():
                self.fail(where, "prompt text is empty")
            self.placeholders(text, where, allowed)
        return Text(by_locale, path)

    def placeholders(self, text: str, path: Path, allowed: frozenset[str]) -> None:
        try:
            fields = list(string.Formatter().parse(text))
        except ValueError as exc:
            self.fail(path, f"bad braces in prompt ({exc}); write {{{{ and }}}} for literal braces")
            return
        for _, name, spec, conversion in fields:
            if name is None:
                continue
            if spec or conversion or not name.isidentifier():
                self.fail(path, f"placeholder {{{name}{'!' + conversion if conversion else ''}"
                                f"{':' + spec if spec else ''}}} must be a plain name like {{count}}")
            elif name not in allowed:
                self.fail(path, f"unknown placeholder {{{name}}} (known here: "
                                f"{', '.join(sorted(allowed))}){suggest(name, sorted(allowed))}")


def _typename(value: Any) -> str:
    return {dict: "a mapping", list: "a list", str: "text", bool: "true/false", type(None): "nothing"}.get(
        type(value), type(value).__name__)


def _digest(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def packaged_flows() -> list[str]:
    """Names of the flows shipped in ``dialogs/``."""
    root = resources.files("itr_engine.dialogs")
    return sorted(p.name[:-5] for p in root.iterdir() if p.name.endswith(".yaml"))


def packaged_flow(name: str) -> FsPath:
    """The path of a packaged flow (``thesis`` or ``thesis.yaml``)."""
    stem = name[:-5] if name.endswith(".yaml") else name
    path = resources.files("itr_engine.dialogs").joinpath(f"{stem}.yaml")
    if not path.is_file():
        raise FlowValidationError([Problem(name, 1, 1, f"no packaged flow {stem!r} "
                                                       f"(packaged: {', '.join(packaged_flows())})")])
    return FsPath(str(path))


def load_flow(path: str | FsPath) -> FlowSpec:
    """Load and check the flow file at ``path`` (subflows included)."""
    return _load_file(FsPath(path), ())


def _read(path: FsPath) -> str:
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise FlowValidationError([Problem(str(path), 1, 1, f"cannot read flow: {exc.strerror or exc}")]) from exc
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise FlowValidationError([Problem(str(path), 1, 1, "flow file is not UTF-8 text")]) from exc


def _load_file(path: FsPath, stack: tuple[str, ...]) -> FlowSpec:
    return load_flow_text(_read(path), str(path), _stack=stack, _base=path.parent)


def load_flow_text(text: str, file: str = "<flow>", *, _stack: tuple[str, ...] = (),
                   _base: FsPath | None = None) -> FlowSpec:
    """Load and check a flow given as text (``file`` names it in messages)."""
    from .validate import validate  # the graph checks need the states first

    source = load_source(text, file)
    problems: list[Problem] = []
    spec = _build(_Reader(source, problems), text, _stack, _base or FsPath("."))
    if spec is not None:
        problems.extend(validate(spec))
    if problems:
        raise FlowValidationError(sorted(set(problems), key=lambda p: (p.file, p.line, p.column, p.message)))
    assert spec is not None
    return spec


def _build(r: _Reader, text: str, stack: tuple[str, ...], base: FsPath) -> FlowSpec | None:
    top = r.mapping(r.src.data, (), "the flow", FLOW_KEYS)
    if not top:
        if isinstance(r.src.data, dict):
            r.fail((), "the flow is empty; it needs 'flow', 'version', 'start', 'exits', 'retries' and 'states'")
        return None
    name = r.string(top, "flow", (), required=True) or "?"
    version = r.integer(top, "version", (), FORMAT_VERSION, FORMAT_VERSION, FORMAT_VERSION)
    if "version" not in top:
        r.fail((), f"missing 'version' (this engine reads version {FORMAT_VERSION})")
    locale = r.string(top, "locale", (), default="en") or "en"
    policy = r.string(top, "policy", (), default="fixed") or "fixed"
    max_questions = r.integer(top, "max_questions", (), 50, 1, 1000)
    on_change = r.string(top, "on_flow_change", (), default="refuse", choices=("refuse", "restart")) or "refuse"
    start = r.string(top, "start", (), required=True) or ""
    description = r.string(top, "description", (), default="") or ""
    locales: set[str] = set()
    retries = _retries(r, top.get("retries"), ("retries",), None, locales, required="retries" in top)
    if "retries" not in top:
        r.fail((), "missing 'retries' (max, nomatch and noinput reprompts)")
    exits = _exits(r, top)
    subflows = _subflows(r, top, stack, base)
    raw_states = r.mapping(top.get("states"), ("states",), "'states'", tuple(top.get("states") or ()))
    if "states" not in top:
        r.fail((), "missing 'states'")
    states: dict[str, StateSpec] = {}
    for state_name, raw in raw_states.items():
        spec = _state(r, state_name, raw, retries, exits, locales, subflows)
        if spec is not None:
            states[state_name] = spec
    flow = FlowSpec(name=name, file=r.src.file, digest=_digest(text), version=version, description=description,
                    locale=locale, max_questions=max_questions, policy=policy, start=start, states=states,
                    sources={r.src.file: r.src}, on_flow_change=on_change)
    for sub in subflows.values():
        flow.sources.update(sub.sources)
    for state in list(states.values()):
        if state.subflow and state.subflow in subflows:
            _inline(flow, state, subflows[state.subflow])
    flow.locales = tuple(sorted((locales | {locale}) - {""}))
    return flow


def _retries(r: _Reader, raw: Any, path: Path, base: Retries | None, locales: set[str],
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


def _exits(r: _Reader, top: dict[str, Any]) -> dict[str, str]:
    if "exits" not in top:
        r.fail((), "missing 'exits' (the states to go to on nomatch, quit and max_questions; optionally empty)")
        return {}
    data = r.mapping(top["exits"], ("exits",), "'exits'", EXIT_KEYS)
    out = {}
    for key in EXIT_KEYS:
        value = r.string(data, key, ("exits",), required=bool(data) and key not in OPTIONAL_EXIT_KEYS)
        if value:
            out[key] = value
    return out


def _subflows(r: _Reader, top: dict[str, Any], stack: tuple[str, ...], base: FsPath) -> dict[str, FlowSpec]:
    raw = top.get("subflows")
    if raw is None:
        return {}
    data = r.mapping(raw, ("subflows",), "'subflows'", tuple(raw) if isinstance(raw, dict) else ())
    out: dict[str, FlowSpec] = {}
    for name, ref in data.items():
        path = ("subflows", name)
        if not isinstance(ref, str) or not ref.strip():
            r.fail(path, "a subflow is a flow file path (relative to this file) or a packaged flow name")
            continue
        file = base / ref
        if FsPath(ref).is_absolute() or not _inside(file, base):
            r.fail(path, f"subflow {ref!r} is outside this flow's folder; a subflow is a file beside it (or below "
                         "it), or a packaged flow name")
            continue
        if not file.is_file() and "/" not in ref:
            try:
                file = packaged_flow(ref)
            except FlowError as exc:
                r.fail(path, f"no flow file {ref!r} here, and {exc.problems[0].message}")
                continue
        key = str(file.resolve())
        if key in stack or key == str(FsPath(r.src.file).resolve()):
            r.fail(path, f"subflow {ref!r} includes itself (a cycle of subflows)")
            continue
        try:
            out[name] = _load_file(file, (*stack, str(FsPath(r.src.file).resolve())))
        except FlowError as exc:
            r.fail(path, f"subflow {ref!r} is not valid:")
            r.problems.extend(exc.problems)
    return out


def _inside(file: FsPath, folder: FsPath) -> bool:
    """Whether ``file`` (symbolic links and ``..`` resolved) lies in ``folder``."""
    try:
        file.resolve().relative_to(folder.resolve())
    except ValueError:
        return False
    return True


def _state(r: _Reader, name: str, raw: Any, retries: Retries | None, exits: dict[str, str],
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
    state = StateSpec(name=name, kind="final", path=path, exits=dict(exits), flow_file=r.src.file)
    if "final" in data:
        state.outcome = r.string(data, "final", path, choices=OUTCOMES)
    elif "subflow" in data:
        state.kind = "subflow"
        state.subflow = r.string(data, "subflow", path, choices=tuple(subflows) or ("<none declared>",))
    else:
        kind_name = r.string(data, "inquiry", path, choices=tuple(k for k in KINDS if k != "subflow"))
        state.kind = kind_name or "say"
        state.broken = kind_name is None
    kind = KINDS.get(state.kind)
    allowed = COMMON_PLACEHOLDERS | (kind.placeholders if kind else frozenset())
    if "prompt" in data:
        state.prompt = r.text(data["prompt"], (*path, "prompt"), allowed, locales)
    elif state.kind == "best":
        state.prompts = _best_prompts(r, data.get("prompts"), (*path, "prompts"), allowed, locales)
    elif state.kind != "subflow":
        r.fail(path, f"state {name!r} has no 'prompt' (what to {'say' if state.final else 'ask'})", key=True)
    state.counted = bool(data.get("counted", kind.counted if kind else False))
    if "counted" in data and not isinstance(data["counted"], bool):
        r.fail((*path, "counted"), "'counted' must be true or false")
    state.scope = r.string(data, "scope", path, default="candidates", choices=SCOPES) or "candidates"
    if "split" in data:
        state.split = _split(r, data["split"], (*path, "split"))
    state.retries = _retries(r, data.get("retries"), (*path, "retries"), retries, locales, required=False)
    state.back = r.string(data, "back", path)
    _best_keys(r, data, path, state)
    if "options" in data:
        state.options = _options(r, data["options"], (*path, "options"), locales)
    elif state.kind == "menu":
        r.fail(path, f"menu state {name!r} has no 'options'", key=True)
    guards = set(kind.guards) if kind else set()
    if state.broken:
        guards = {g for k in KINDS.values() for g in k.guards}
    if state.kind == "subflow" and state.subflow in subflows:
        guards = set(OUTCOMES) | {"always"}
    if "next" in data:
        state.transitions = _transitions(r, data["next"], (*path, "next"), guards, state)
    for key, kinds in (("options", ("menu",)), ("back", ("menu",)), ("split", ("location",)),
                       ("scope", ("shape", "color")), ("prompts", ("best",)), ("choose_when", ("best",)),
                       ("order", ("best",)), ("reset", ("say",))):
        if key in data and state.kind not in kinds:
            r.fail((*path, key), f"{key!r} has no meaning for a {state.kind} state (only {', '.join(kinds)})",
                   key=True)
    if state.final and "next" in data:
        r.fail((*path, "next"), "a final state has no 'next'", key=True)
    return state


def _best_prompts(r: _Reader, raw: Any, path: Path, allowed: frozenset[str], locales: set[str]) -> dict[str, Text]:
    """A ``best`` state's prompts: one per kind of question its policy may ask."""
    if raw is None:
        r.fail(path[:-1], f"a best state needs 'prompts' ({', '.join(BEST_ASKS)}: what to ask for each)", key=True)
        return {}
    data = r.mapping(raw, path, "'prompts'", BEST_ASKS)
    out = {}
    for ask in BEST_ASKS:
        if ask not in data:
            r.fail(path, f"'prompts' has no {ask!r} (the policy may ask it)", key=True)
            continue
        text = r.text(data[ask], (*path, ask), allowed if ask == "location" else allowed - {"side", "n"}, locales)
        if text is not None:
            out[ask] = text
    return out


def _best_keys(r: _Reader, data: dict[str, Any], path: Path, state: StateSpec) -> None:
    """``choose_when`` and ``order`` of a best state, ``reset`` of a say state."""
    if "choose_when" in data and state.kind == "best":
        raw = data["choose_when"]
        try:
            state.choose_when = parse(str(raw), guards=set(), numbers=set(NUMBERS))
        except ExprError as exc:
            r.fail((*path, "choose_when"), f"{exc} (choose_when reads numbers such as count)", offset=exc.offset)
    if "order" in data and state.kind == "best":
        raw = data["order"]
        if not isinstance(raw, list) or not raw or any(a not in BEST_ASKS for a in raw) or len(set(raw)) != len(raw):
            r.fail((*path, "order"), f"'order' must list some of {', '.join(BEST_ASKS)}, each once")
        else:
            state.order = tuple(raw)
    if "reset" in data and state.kind == "say":
        state.reset = r.string(data, "reset", path, choices=RESETS)


def _split(r: _Reader, raw: Any, path: Path) -> tuple[str, ...]:
    axes = [raw] if isinstance(raw, str) else raw
    if not isinstance(axes, list) or not axes or any(a not in AXES for a in axes):
        r.fail(path, "'split' must be x, y, or a list of them in the order to alternate (e.g. [x, y])")
        return ("x", "y")
    return tuple(axes)


def _options(r: _Reader, raw: Any, path: Path, locales: set[str]) -> list[MenuOption]:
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


def _transitions(r: _Reader, raw: Any, path: Path, guards: set[str], state: StateSpec) -> list[TransitionSpec]:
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
    numbers = set(NUMBERS) if state.kind != "subflow" else set()
    for guard, target, where in items:
        if not isinstance(target, str) or not target:
            r.fail(where, f"transition target must be a state name, got {_typename(target)}")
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


def _inline(flow: FlowSpec, parent: StateSpec, sub: FlowSpec) -> None:
    """Copy a subflow's states into ``flow`` as ``parent.name/state``."""
    prefix = f"{parent.name}/"
    outcomes = {t.guard.text: t for t in parent.transitions}
    for state in sub.states.values():
        copy = StateSpec(**{**state.__dict__})
        copy.name = prefix + state.name
        copy.exits = {k: prefix + v for k, v in state.exits.items()}
        copy.transitions = [TransitionSpec(t.guard, prefix + t.target, t.path) for t in state.transitions]
        copy.options = [MenuOption(o.key, o.label, prefix + o.target, o.path) for o in state.options]
        copy.back = prefix + state.back if state.back else None
        if copy.final and copy.outcome in outcomes:
            back = outcomes[copy.outcome]
            copy.kind = "say"
            copy.transitions = [TransitionSpec(parse("always", guards={"always"}, numbers=set()), back.target,
                                               back.path)]
        flow.states[copy.name] = copy
    parent.transitions = [TransitionSpec(parse("always", guards={"always"}, numbers=set()), prefix + sub.start,
                                         parent.path)]
