"""Reading a flow file into a :class:`FlowSpec`, every problem collected with its position."""

from __future__ import annotations

import hashlib
from importlib import resources
from pathlib import Path as FsPath
from typing import Any

from ..errors import FlowError, FlowValidationError, Problem
from ..files import read_capped
from ..inquiry.simple import SAY
from .expr import parse
from .reader import Reader
from .source import MAX_BYTES, load_source
from .spec import FlowSpec, StateSpec, TransitionSpec
from .states import read_retries, read_state
from .validate import validate
from .words import read_vocabulary

__all__ = ["flow_path", "load_flow", "load_flow_text", "packaged_flow", "packaged_flows"]

FLOW_KEYS = ("flow", "version", "description", "locale", "max_questions", "policy", "on_flow_change", "start",
             "retries", "exits", "subflows", "states", "vocabulary", "descriptions", "parser", "announce")
ANNOUNCEMENTS = ("workload",)  # what a flow's first prompt may begin with (``announce:``)
EXIT_KEYS = ("nomatch", "quit", "max_questions", "empty")
OPTIONAL_EXIT_KEYS = ("empty",)  # a scene with no objects: default, the max_questions exit
FORMAT_VERSION = 1


def _digest(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def packaged_flows() -> list[str]:
    """Names of the flows shipped in ``itr_engine/dialogs/``."""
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


def flow_path(flow: str | FsPath) -> FsPath:
    """Where the flow ``flow`` is: a flow file's path, or a packaged flow's name (``thesis``,
    ``thesis.yaml``) when no file of that name is here. Every command and call that takes a flow
    takes either."""
    path = FsPath(flow)
    if path.exists() or len(path.parts) != 1 or path.suffix not in ("", ".yaml"):
        return path
    if path.stem in packaged_flows():
        return packaged_flow(path.stem)
    raise FlowValidationError([Problem(str(flow), 1, 1, "cannot read flow: no such file, and no packaged flow of "
                                                        f"that name (packaged: {', '.join(packaged_flows())})")])


def load_flow(flow: str | FsPath) -> FlowSpec:
    """Load and check a flow (a file's path or a packaged flow's name, :func:`flow_path`), subflows included."""
    return _load_file(flow_path(flow), ())


def _read(path: FsPath) -> str:
    data = read_capped(path, MAX_BYTES + 1, lambda why: FlowValidationError([Problem(str(path), 1, 1,
                                                                                     f"cannot read flow: {why}")]))
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise FlowValidationError([Problem(str(path), 1, 1, "flow file is not UTF-8 text")]) from exc


def _load_file(path: FsPath, stack: tuple[str, ...]) -> FlowSpec:
    return load_flow_text(_read(path), str(path), _stack=stack, _base=path.parent)


def load_flow_text(text: str, file: str = "<flow>", *, _stack: tuple[str, ...] = (),
                   _base: FsPath | None = None) -> FlowSpec:
    """Load and check a flow given as text (``file`` names it in messages)."""
    source = load_source(text, file)
    problems: list[Problem] = []
    spec = _build(Reader(source, problems), text, _stack, _base or FsPath("."))
    if spec is not None:
        problems.extend(validate(spec))
    if problems:
        raise FlowValidationError(sorted(set(problems), key=lambda p: (p.file, p.line, p.column, p.message)))
    assert spec is not None
    return spec


def _build(r: Reader, text: str, stack: tuple[str, ...], base: FsPath) -> FlowSpec | None:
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
    parser = r.string(top, "parser", (), default="rules") or "rules"
    max_questions = r.integer(top, "max_questions", (), 50, 1, 1000)
    on_change = r.string(top, "on_flow_change", (), default="refuse", choices=("refuse", "restart")) or "refuse"
    start = r.string(top, "start", (), required=True) or ""
    description = r.string(top, "description", (), default="") or ""
    announce = r.string(top, "announce", (), default=None, choices=ANNOUNCEMENTS)
    locales: set[str] = set()
    retries = read_retries(r, top.get("retries"), ("retries",), None, locales, required="retries" in top)
    if "retries" not in top:
        r.fail((), "missing 'retries' (max, nomatch and noinput reprompts)")
    exits = _exits(r, top)
    words = read_vocabulary(r, top.get("vocabulary", {}), base)
    descriptions = top.get("descriptions", False)
    if not isinstance(descriptions, bool):
        r.fail(("descriptions",), "'descriptions' is true (a question takes a whole description: \"the red mug on "
               "the left\") or false (one attribute at a time, as the thesis)")
    subflows = _subflows(r, top, stack, base)
    raw_states = r.mapping(top.get("states"), ("states",), "'states'", tuple(top.get("states") or ()))
    if "states" not in top:
        r.fail((), "missing 'states'")
    states: dict[str, StateSpec] = {}
    for state_name, raw in raw_states.items():
        spec = read_state(r, state_name, raw, retries, exits, locales, subflows)
        if spec is not None:
            states[state_name] = spec
    flow = FlowSpec(name=name, file=r.src.file, digest=_digest(text), version=version, description=description,
                    locale=locale, max_questions=max_questions, policy=policy, start=start, states=states,
                    sources={r.src.file: r.src}, on_flow_change=on_change, vocabulary=words,
                    descriptions=descriptions is True, parser=parser, announce=announce)
    for sub in subflows.values():
        flow.sources.update(sub.sources)
    for state in list(states.values()):
        if state.subflow and state.subflow in subflows:
            _inline(flow, state, subflows[state.subflow])
    flow.locales = tuple(sorted((locales | {locale}) - {""}))
    return flow


def _exits(r: Reader, top: dict[str, Any]) -> dict[str, str]:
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


def _subflows(r: Reader, top: dict[str, Any], stack: tuple[str, ...], base: FsPath) -> dict[str, FlowSpec]:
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


def _inline(flow: FlowSpec, parent: StateSpec, sub: FlowSpec) -> None:
    """Copy a subflow's states into ``flow`` as ``parent.name/state``."""
    prefix = f"{parent.name}/"
    outcomes = {t.guard.text: t for t in parent.transitions}
    for state in sub.states.values():
        copy = StateSpec(**{**state.__dict__})
        copy.name = prefix + state.name
        copy.exits = {k: prefix + v for k, v in state.exits.items()}
        copy.transitions = [TransitionSpec(t.guard, prefix + t.target, t.path) for t in state.transitions]
        copy.kind_options = state.kind_options.retarget(prefix) if state.kind_options is not None else None
        copy.back = prefix + state.back if state.back else None
        if copy.final and copy.outcome in outcomes:
            back = outcomes[copy.outcome]
            copy.kind = SAY.name
            copy.transitions = [TransitionSpec(parse("always", guards={"always"}, numbers=set()), back.target,
                                               back.path)]
        flow.states[copy.name] = copy
    parent.transitions = [TransitionSpec(parse("always", guards={"always"}, numbers=set()), prefix + sub.start,
                                         parent.path)]
