"""Scripted conversations: the flow format's own test syntax.

A script names a flow and a scene, lists the turns (what the engine should ask,
what the person answers) and the expected result::

    conversation: Thesis Figure 6
    flow: thesis                      # a packaged flow, or a path relative to this file
    scene: ../../examples/scenes/figure6.json   # or an inline {width, height, objects}
    turns:
      - asks: shape                   # the prompt kind expected
        text: What shape              # optional: words the prompt text contains
        candidates: [0, 1, 2, 3]      # optional: the ids still possible
        answer: square
    result: {outcome: identified, object: 0, questions: 3}

A file may hold several conversations: a list of them, or YAML documents separated by
``---``. What a ``say`` state says before the first question (a greeting) comes with that
question: match it with the turn's ``messages`` (so does the sentence of a flow with
``announce: workload``). ``categories: FILE`` (beside the script) gives the engine a
categories file, as ``itr calibrate`` writes one.

``itr test SCRIPT...`` runs scripts; pytest runs the project's.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .engine import Engine
from .errors import FlowError, ItrError, ScriptError
from .flow.source import Source, load_source
from .scene import Scene

__all__ = ["Conversation", "ScriptReport", "conversations", "run_script", "run_scripts"]

SCRIPT_KEYS = ("conversation", "flow", "scene", "locale", "categories", "turns", "result")
TURN_KEYS = ("asks", "text", "candidates", "region", "messages", "answer", "reprompt")
RESULT_KEYS = ("outcome", "object", "questions", "text")


@dataclass
class ScriptReport:
    file: str
    name: str
    turns: int
    transcript: list[dict[str, Any]] = field(default_factory=list)


def _fail(src: Source, path: tuple[str | int, ...], message: str) -> ScriptError:
    line, col = src.at(path)
    return ScriptError(message, file=src.file, line=line, column=col)


def _check_keys(src: Source, data: Any, path: tuple[str | int, ...], allowed: tuple[str, ...]) -> dict[str, Any]:
    if not isinstance(data, dict):
        raise _fail(src, path, f"expected a mapping with keys {', '.join(allowed)}")
    for key in data:
        if key not in allowed:
            raise _fail(src, (*path, key), f"unknown key {key!r} (known: {', '.join(allowed)})")
    return data


def _engine(src: Source, at: tuple[str | int, ...], ref: Any, base: Path) -> Engine:
    if not isinstance(ref, str):
        raise _fail(src, (*at, "flow"), "'flow' must be a packaged flow name or a path")
    path = base / ref
    try:
        return Engine.from_yaml(path if path.exists() else ref)
    except FlowError as exc:
        raise _fail(src, (*at, "flow"), f"flow {ref!r} does not load:\n{exc}") from exc


def _scene(src: Source, at: tuple[str | int, ...], ref: Any, base: Path) -> Scene:
    try:
        if isinstance(ref, str):
            return Scene.load(base / ref)
        return Scene.from_dict(ref, source=f"{src.file}: scene")
    except ItrError as exc:
        raise _fail(src, (*at, "scene"), str(exc)) from exc


@dataclass(frozen=True)
class Conversation:
    """One conversation of a script file, ready to run."""

    src: Source
    at: tuple[str | int, ...]
    data: Any
    path: Path
    many: bool

    def run(self) -> ScriptReport:
        """Run it; raise ``ScriptError`` at the first turn that differs."""
        return _run_one(self.src, self.at, self.data, self.path, many=self.many)


def run_scripts(path: str | Path) -> list[ScriptReport]:
    """Run every conversation in a script file; raise ``ScriptError`` at the first turn that differs."""
    return [c.run() for c in conversations(path)]


def conversations(path: str | Path) -> list[Conversation]:
    """The conversations of a script file: one mapping, a list of them, or a ``---`` stream."""
    p = Path(path)
    try:
        src = load_source(p.read_bytes(), str(p), documents=True)
    except OSError as exc:
        raise ScriptError(f"cannot read script: {exc.strerror or exc}", file=str(p)) from exc
    docs = src.data
    assert isinstance(docs, list)
    items: list[tuple[tuple[str | int, ...], Any]] = []
    for d, doc in enumerate(docs):
        if isinstance(doc, list):  # a list of conversations
            items.extend(((d, i), c) for i, c in enumerate(doc))
        else:
            items.append(((d,), doc))
    if not items:
        raise _fail(src, (), "the script holds no conversation")
    return [Conversation(src, at, data, p, len(items) > 1) for at, data in items]


def run_script(path: str | Path) -> ScriptReport:
    """Run a script file of one conversation (see :func:`run_scripts` for several)."""
    reports = run_scripts(path)
    if len(reports) != 1:
        raise ScriptError(f"the script holds {len(reports)} conversations; use run_scripts", file=str(path))
    return reports[0]


def _run_one(src: Source, at: tuple[str | int, ...], raw: Any, p: Path, *, many: bool) -> ScriptReport:
    data = _check_keys(src, raw, at, SCRIPT_KEYS)
    for key in ("flow", "scene", "turns", "result"):
        if key not in data:
            raise _fail(src, at, f"conversation is missing {key!r}")
    engine = _engine(src, at, data["flow"], p.parent)
    if "categories" in data:  # a categories file (itr calibrate's), beside the script
        try:
            engine.categories = p.parent / str(data["categories"])
        except ItrError as exc:
            raise _fail(src, (*at, "categories"), str(exc)) from exc
    scene = _scene(src, at, data["scene"], p.parent)
    try:
        session = engine.start(scene, locale=data.get("locale"))
    except ItrError as exc:
        raise _fail(src, (*at, "locale"), str(exc)) from exc
    turns = data["turns"]
    if not isinstance(turns, list):
        raise _fail(src, (*at, "turns"), "'turns' must be a list")
    for i, raw_turn in enumerate(turns):
        where = (*at, "turns", i)
        turn = _check_keys(src, raw_turn, where, TURN_KEYS)
        if session.finished:
            raise _fail(src, where, f"turn {i + 1}: the dialogue had already ended: {session.prompt.text!r}")
        _expect_prompt(src, where, turn, session.prompt.to_dict(), i)
        if "answer" not in turn:
            raise _fail(src, where, f"turn {i + 1} has no 'answer'")
        answer = turn["answer"]
        session.answer("" if answer is None else str(answer))
    expected = _check_keys(src, data["result"], (*at, "result"), RESULT_KEYS)
    if not session.finished:
        raise _fail(src, (*at, "result"), f"the dialogue has not ended; it still asks {session.prompt.text!r}")
    result = session.result
    assert result is not None
    actual_object = result.object.id if result.object else None
    for key, actual in (("outcome", result.outcome), ("object", actual_object), ("questions", result.questions)):
        if key in expected and expected[key] != actual:
            raise _fail(src, (*at, "result", key), f"expected {key} {expected[key]!r}, got {actual!r}")
    if "text" in expected and str(expected["text"]).lower() not in session.prompt.text.lower():
        raise _fail(src, (*at, "result", "text"), f"final words {session.prompt.text!r} do not contain "
                                                  f"{expected['text']!r}")
    default = f"{p.stem} #{at[-1] + 1}" if many and isinstance(at[-1], int) else p.stem
    return ScriptReport(str(p), str(data.get("conversation", default)), len(turns), session.transcript)


def _expect_prompt(src: Source, path: tuple[str | int, ...], turn: dict[str, Any], prompt: dict[str, Any],
                   i: int) -> None:
    where = f"turn {i + 1}"
    if "asks" in turn and turn["asks"] != prompt["kind"]:
        raise _fail(src, (*path, "asks"), f"{where}: expected a {turn['asks']} question, "
                                          f"the engine asked ({prompt['kind']}) {prompt['text']!r}")
    if "text" in turn and str(turn["text"]).lower() not in prompt["text"].lower():
        raise _fail(src, (*path, "text"), f"{where}: prompt {prompt['text']!r} does not contain {turn['text']!r}")
    if "candidates" in turn and sorted(turn["candidates"]) != sorted(prompt["candidates"]):
        raise _fail(src, (*path, "candidates"), f"{where}: expected candidates {turn['candidates']}, "
                                                f"got {prompt['candidates']}")
    if "region" in turn and list(turn["region"]) != prompt["region"]:
        raise _fail(src, (*path, "region"), f"{where}: expected region {turn['region']}, got {prompt['region']}")
    if "reprompt" in turn and bool(turn["reprompt"]) != prompt["reprompt"]:
        raise _fail(src, (*path, "reprompt"), f"{where}: expected reprompt={turn['reprompt']}")
    if "messages" in turn:
        said = " ".join(prompt["messages"]).lower()
        if str(turn["messages"]).lower() not in said:
            raise _fail(src, (*path, "messages"), f"{where}: messages {prompt['messages']} do not contain "
                                                  f"{turn['messages']!r}")
