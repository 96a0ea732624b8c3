"""A kind of question is one object: a toy kind, defined and registered here, runs a dialogue.
It is registered in a registry of its own, which the test's engines are given: no other engine
sees it, and nothing needs cleaning up afterwards."""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

import pytest

from itr_engine import Engine, FlowValidationError, PluginError, Prompt, Scene, SceneObject, Session, SessionError
from itr_engine.inquiry import (
    FILTER_CASES,
    FILTER_GUARDS,
    KINDS,
    Case,
    Context,
    Guards,
    InquiryKind,
    KindName,
    KindOptions,
    Question,
    StateKeys,
    StateSpec,
    kinds,
    register,
)
from itr_engine.plugins import Registry
from itr_engine.simulate import play, truthful_answer

FLOW = """
flow: sizes
version: 1
start: size
retries: {max: 2, nomatch: ["Big or small? (I know: {known})"], noinput: ["Big or small?"]}
exits: {nomatch: lost, quit: lost, max_questions: lost}
states:
  size:
    inquiry: size
    prompt: "Is it big or small? ({count} objects)"
    next: {unique: confirm, ambiguous: choose, none_found: size}
  choose:
    inquiry: choose
    prompt: "Which one? {options}"
    next: {chosen: confirm, no: lost}
  confirm:
    inquiry: confirm
    prompt: "Is it this one?"
    next: {yes: done, no: lost}
  done: {final: identified, prompt: "Found it after {asked}."}
  lost: {final: not_identified, prompt: "Sorry."}
"""


@dataclass(frozen=True)
class SizeKind(InquiryKind):
    """Big or small: bigger or smaller than the candidates' median area."""

    guards: frozenset[str] = FILTER_GUARDS
    cases: tuple[Case, ...] = FILTER_CASES

    def question(self, ctx: Context, state: StateSpec) -> Question:
        return Question(known="big, small")

    def read(self, ctx: Context, state: StateSpec, q: Question, text: str) -> str | None:
        said = {w for w in text.lower().split() if w in ("big", "small")}
        return said.pop() if len(said) == 1 else None

    def apply(self, ctx: Context, state: StateSpec, q: Question, value: str) -> Guards:
        n = ctx.narrowing
        areas = sorted(_area(ctx.scene.by_id(i)) for i in n.candidates)
        cut = areas[len(areas) // 2]
        return n.filter_to([i for i in n.candidates if (_area(ctx.scene.by_id(i)) >= cut) == (value == "big")])

    def truthful(self, prompt: Prompt, target: SceneObject, scene: Scene) -> str:
        areas = sorted(_area(scene.by_id(i)) for i in prompt.candidates)
        return "big" if _area(target) >= areas[len(areas) // 2] else "small"


def _area(o: SceneObject) -> float:
    return float(o.bbox[2] * o.bbox[3])


@pytest.fixture
def sizes() -> Registry:
    """A registry holding the toy kind (beside the built-ins)."""
    registry = Registry()
    register(SizeKind(KindName("size")), registry=registry)
    return registry


def _scene() -> Scene:
    sides = [10, 20, 30, 40]
    return Scene(width=400, height=100, objects=[
        SceneObject(id=i, shape="square", color="red", bbox=(i * 100 + 5, 5, s, s)) for i, s in enumerate(sides)])


def test_a_kind_defined_in_a_test_runs_a_whole_dialogue(sizes: Registry) -> None:
    engine = Engine.from_text(FLOW, registry=sizes)
    scene = _scene()
    for target in scene.objects:
        session = engine.start(scene)
        assert session.prompt.kind == "size" and session.prompt.known == ("big", "small")
        with sizes.active():  # the simulated person looks the prompt's kind up by name
            result = play(session, target)
        assert result.outcome == "identified" and result.object == target
        assert session.transcript[0]["text"] == "Is it big or small? (4 objects)"


def test_the_toy_kind_gets_reprompts_and_guards_like_any_other(sizes: Registry) -> None:
    session = Engine.from_text(FLOW, registry=sizes).start(_scene())
    assert session.answer("medium").text == "Big or small? (I know: big, small)"
    assert session.answer("small").kind == "choose"
    assert truthful_answer(session.prompt, _scene().objects[1], _scene()) == "2"


def test_two_engines_in_one_process_have_their_own_kinds(sizes: Registry) -> None:
    from itr_engine import FlowValidationError

    session = Engine.from_text(FLOW, registry=sizes).start(_scene())
    with pytest.raises(FlowValidationError, match="size"):
        Engine.from_text(FLOW)  # the process's registry has no such kind
    assert "size" not in KINDS and "size" in kinds(sizes)
    snapshot = session.to_dict()
    assert Engine.from_text(FLOW, registry=sizes).resume(snapshot).prompt.kind == "size"
    assert session.answer("big").kind in ("confirm", "choose")  # the first engine goes on


def test_the_kinds_table_is_read_only() -> None:
    with pytest.raises(TypeError):
        del KINDS["say"]  # type: ignore[attr-defined]
    with pytest.raises(PluginError, match="not an InquiryKind"):
        register("size", registry=Registry())  # type: ignore[arg-type]


def test_a_flow_naming_an_unregistered_kind_is_refused() -> None:
    with pytest.raises(FlowValidationError, match="size"):
        Engine.from_text(FLOW)


# -- a kind with a key of its own and a slot of session state, in this file only ---------------

TALLY_FLOW = FLOW.replace("inquiry: size", "inquiry: tally\n    cut: 500").replace(
    '"Is it big or small? ({count} objects)"', '"Big or small? (said so far: {said})"')


@dataclass(frozen=True)
class TallyOptions(KindOptions):
    """``cut``: the area that is big."""

    cut: float = 1000.0


@dataclass
class Tally:
    """What the person said at the tally question so far (kept in the session's narrowing)."""

    said: list[str]

    def to_dict(self) -> dict[str, object]:
        return {"said": list(self.said)}

    def reset(self, scene: Scene) -> None:
        self.said = []


@dataclass(frozen=True)
class TallyKind(SizeKind):
    """Big or small against the state's own ``cut``, remembering every answer it was given."""

    keys: frozenset[str] = frozenset({"cut"})
    placeholders: frozenset[str] = frozenset({"said"})

    def read_options(self, keys: StateKeys) -> TallyOptions | None:
        cut = keys.data.get("cut")
        if isinstance(cut, bool) or not isinstance(cut, (int, float)) or cut <= 0:
            keys.fail(keys.at("cut"), f"'cut' must be a positive area, got {cut!r}")
            return None
        return TallyOptions(float(cut))

    def fresh_state(self, scene: Scene) -> Tally:
        return Tally([])

    def load_state(self, data: Any, scene: Scene) -> Tally:
        said = data.get("said") if isinstance(data, dict) else None
        if not isinstance(said, list) or not all(s in ("big", "small") for s in said):
            raise SessionError("malformed session snapshot: said must be a list of big or small")
        return Tally(list(said))

    def question(self, ctx: Context, state: StateSpec) -> Question:
        own: Tally = self.own_state(ctx)
        return Question({"said": ", ".join(own.said) or "nothing"}, known="big, small")

    def apply(self, ctx: Context, state: StateSpec, q: Question, value: str) -> Guards:
        own: Tally = self.own_state(ctx)
        own.said.append(value)
        cut, n = state.own(TallyOptions).cut, ctx.narrowing
        return n.filter_to([i for i in n.candidates if (_area(ctx.scene.by_id(i)) >= cut) == (value == "big")])


@pytest.fixture
def tally() -> Registry:
    """A registry of this test's own with the tally kind (nothing to clean up after)."""
    registry = Registry()
    register(TallyKind(KindName("tally")), registry=registry)
    return registry


def test_a_toy_kind_reads_its_own_key_keeps_its_own_state_and_a_snapshot_keeps_it(tally: Registry) -> None:
    """A kind with a state key of its own (``cut``), a slot of session state of its own and
    that slot in the snapshot, added by this file alone (``register``), no engine module edited."""
    engine = Engine.from_text(TALLY_FLOW, registry=tally)
    assert engine.flow.spec.states["size"].kind_options == TallyOptions(500.0)
    session = engine.start(_scene())
    assert session.prompt.text == "Big or small? (said so far: nothing)"
    assert session.answer("big").kind == "choose"  # 30x30 and 40x40 are over the cut of 500, not the median
    assert session.prompt.candidates == [2, 3]
    data = json.loads(json.dumps(session.to_dict()))
    assert data["kinds"] == {"tally": {"said": ["big"]}}
    session.close()
    again = Session.from_dict(engine, data)
    assert again.to_dict()["kinds"] == {"tally": {"said": ["big"]}}  # read back by the kind, written again
    assert again.answer("none").kind == "say"  # the flow's "lost": nothing else to check; the slot went on
    data["kinds"] = {"tally": {"said": ["huge"]}}
    with pytest.raises(SessionError, match="said must be a list of big or small"):
        Session.from_dict(engine, data)


def test_a_toy_kinds_own_key_is_checked_by_the_kind_and_refused_elsewhere(tally: Registry) -> None:
    with pytest.raises(FlowValidationError, match=r"'cut' must be a positive area, got -3") as bad:
        Engine.from_text(TALLY_FLOW.replace("cut: 500", "cut: -3"), registry=tally)
    assert (bad.value.problems[0].line, bad.value.problems[0].column) == (10, 10)  # at the key's value
    on_confirm = TALLY_FLOW.replace('prompt: "Is it this one?"', 'prompt: "Is it this one?"\n    cut: 3')
    with pytest.raises(FlowValidationError, match=r"'cut' has no meaning for a confirm state \(only tally\)"):
        Engine.from_text(on_confirm, registry=tally)


def test_the_toy_kinds_need_only_public_names() -> None:
    """This file is the docs' example of a plug-in kind: it imports no private module of the engine."""
    import ast
    from pathlib import Path

    private = [node.module for node in ast.walk(ast.parse(Path(__file__).read_text("utf-8")))
               if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("itr_engine.")
               and node.module not in ("itr_engine.inquiry", "itr_engine.plugins", "itr_engine.simulate")]
    assert private == []


# -- a kind that breaks the contract is told so by name, when the engine first meets it ----------------

@dataclass
class NoReset:
    """A slot without ``reset(scene)`` (the contract: ``to_dict()`` and ``reset(scene)``)."""

    said: list[str]

    def to_dict(self) -> dict[str, object]:
        return {"said": list(self.said)}


@dataclass(frozen=True)
class NoResetKind(TallyKind):
    def fresh_state(self, scene: Scene) -> Tally:
        return NoReset([])  # type: ignore[return-value]  # the mistake under test


@dataclass(frozen=True)
class TupleSlotKind(TallyKind):
    def load_state(self, data: Any, scene: Scene) -> Tally:
        return tuple(data["said"])  # type: ignore[return-value]  # the mistake under test


SAY_RESET_FLOW = TALLY_FLOW.replace("no: lost}\n  done:", "no: again}\n  again:\n    inquiry: say\n"
                                    '    prompt: "Again."\n    reset: all\n    next: {always: size}\n  done:')


def test_a_slot_without_reset_is_a_plugin_error_naming_the_kind_as_the_dialogue_starts() -> None:
    """It once crashed mid-dialogue, at the first reset: AttributeError 'NoReset' has no attribute 'reset'."""
    registry = Registry()
    register(NoResetKind(KindName("tally")), registry=registry)
    engine = Engine.from_text(SAY_RESET_FLOW, registry=registry)
    with pytest.raises(PluginError, match=r"'tally' \(inquiry kinds\): fresh_state\(\) returned a NoReset, which has "
                                          r"no reset\(\).*KindState") as err:
        engine.start(_scene())
    assert err.value.plugin == "tally" and err.value.code == "plugin"


def test_the_contracts_slot_goes_through_a_reset(tally: Registry) -> None:
    session = Engine.from_text(SAY_RESET_FLOW, registry=tally).start(_scene())
    assert session.answer("big").kind == "choose"
    assert session.answer("1").kind == "confirm"
    assert session.answer("no").text == "Big or small? (said so far: nothing)"  # the say state's reset: all


def test_a_slot_read_back_as_a_non_slot_is_a_plugin_error_naming_the_kind(tally: Registry) -> None:
    session = Engine.from_text(TALLY_FLOW, registry=tally).start(_scene())
    session.answer("big")
    data = session.to_dict()
    registry = Registry()
    register(TupleSlotKind(KindName("tally")), registry=registry)
    with pytest.raises(PluginError, match=r"'tally' .*load_state\(\) returned a tuple, which has no to_dict\(\) "
                                          r"and no reset\(\)"):
        Engine.from_text(TALLY_FLOW, registry=registry).resume(data)


def test_a_kind_name_is_registered_once_unless_replaced() -> None:
    registry = Registry()
    first = register(SizeKind(KindName("size")), registry=registry)
    with pytest.raises(PluginError, match=r"'size' .*registered already.*replace=True"):
        register(TallyKind(KindName("size")), registry=registry)
    assert kinds(registry)["size"] is first
    with pytest.raises(PluginError, match=r"'say' .*registered already"):
        register(SizeKind(KindName("say")), registry=registry)  # a built-in is not shadowed by accident
    second = register(TallyKind(KindName("size")), registry=registry, replace=True)
    assert kinds(registry)["size"] is second


def test_validating_a_flow_with_an_unknown_kind_says_the_cause_alone() -> None:
    """Once, the unknown kind's state counted as a silent say state: "states size -> size never
    wait for an answer" came first, the real cause second."""
    with pytest.raises(FlowValidationError) as bad:
        Engine.from_text(FLOW)
    assert [p.message for p in bad.value.problems] == [
        "'inquiry' must be one of shape, color, location, best, choose, confirm, menu, say, attribute, got 'size'"]
