"""A kind of question is one object: a toy kind, defined and registered here, runs a dialogue.
It is registered in a registry of its own, which the test's engines are given: no other engine
sees it, and nothing needs cleaning up afterwards."""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from itr_engine import Engine, PluginError, Prompt, Scene, SceneObject
from itr_engine.flow.spec import StateSpec
from itr_engine.inquiry import KINDS, Context, InquiryKind, KindName, Question, register
from itr_engine.inquiry.attribute import FILTER_CASES, FILTER_GUARDS
from itr_engine.inquiry.narrowing import Guards
from itr_engine.inquiry.registry import kinds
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
    cases: tuple[tuple[str, frozenset[str]], ...] = FILTER_CASES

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
    from itr_engine import FlowValidationError

    with pytest.raises(FlowValidationError, match="size"):
        Engine.from_text(FLOW)
