from __future__ import annotations

import json

import pytest

from itr_engine import AnswerError, Engine, Scene, SceneObject, Session, SessionError
from itr_engine.bench.engine import bench_engine
from itr_engine.simulate import truthful_answer
from itr_engine.testing import random_scene

from .helpers import DIALOGS, SCENES


def test_snapshot_round_trip_mid_dialogue(fig6: Scene) -> None:
    engine = Engine.default()
    s = engine.start(fig6)
    s.answer("square")
    s.answer("purple")
    data = json.loads(json.dumps(s.to_dict()))
    s.close()
    again = Session.from_dict(engine, data)
    assert again.prompt.kind == "location"
    assert again.prompt.region == (0, 0, 320, 480)
    assert again.candidates == [0, 1]
    again.answer("yes")
    again.answer("yes")
    assert again.result is not None
    assert (again.result.outcome, again.result.object.id if again.result.object else None) == ("identified", 0)
    assert again.result.questions == 3
    assert [t["role"] for t in again.transcript].count("person") == 4


def _format_1(data: dict[str, object]) -> dict[str, object]:
    """A snapshot as format 1 wrote it: the kinds' slots flat beside the other fields."""
    kinds = data.pop("kinds")
    assert isinstance(kinds, dict)
    location = kinds.get("location", {"region": [0, 0, 640, 480], "split_step": 0})
    return {**data, "format": 1, **location, "menu_choice": kinds.get("menu", {}).get("menu_choice")}


def test_a_stored_format_1_snapshot_goes_on_where_it_was() -> None:
    """Sessions stored before the kinds kept their own slots (format 1) still load, with a
    location halving's region and step as they were."""
    scene = Scene(width=640, height=480, objects=[
        SceneObject(id=i, shape="circle", color="red", bbox=box) for i, box in
        enumerate([(40, 40, 40, 40), (40, 400, 40, 40), (200, 300, 40, 40)])])
    engine = Engine.default()
    s = engine.start(scene)
    for answer in ("circle", "red", "yes", "no"):
        s.answer(answer)
    data = s.to_dict()
    assert data["format"] == 2 and data["kinds"]["location"] == {"region": [0.0, 240.0, 320.0, 480.0], "split_step": 2}
    old = _format_1(json.loads(json.dumps(data)))
    s.close()
    again = Session.from_dict(engine, old)
    assert (again.prompt.kind, again.prompt.region, again.candidates) == ("location", (0, 240, 160, 480), [1, 2])
    assert again.to_dict()["kinds"]["location"] == data["kinds"]["location"]
    again.answer("yes")
    assert again.answer("yes").kind == "say" and again.result is not None and again.result.object is not None
    assert again.result.object.id == 1
    old["region"] = [0, 0, "wide", 1]
    with pytest.raises(SessionError, match="region must be four finite numbers"):
        Session.from_dict(engine, old)
    with pytest.raises(SessionError, match="kinds is a field of format 2; format 1 keeps the kinds' state in flat"):
        Session.from_dict(engine, {**old, "region": [0, 240, 320, 480], "kinds": {}})
    with pytest.raises(SessionError, match=r"region must be .* x0 <= x1"):
        Session.from_dict(engine, {**old, "region": [600, 400, 10, 10]})
    with pytest.raises(SessionError, match="split_step must be a whole number"):
        Session.from_dict(engine, {**old, "region": [0, 240, 320, 480], "split_step": -1})


def test_snapshot_of_changed_flow_is_refused(fig6: Scene, thesis_text: str) -> None:
    s = Engine.default().start(fig6)
    changed = Engine.from_text(thesis_text.replace("What shape is the object?", "Which shape?"), "thesis.yaml")
    with pytest.raises(SessionError, match="the flow has changed"):
        Session.from_dict(changed, s.to_dict())
    with pytest.raises(SessionError, match="not a session snapshot"):
        Session.from_dict(changed, {"state": "x"})


def test_finished_session_refuses_answers(fig6: Scene) -> None:
    s = Engine.default().start(fig6)
    s.answer("quit")
    assert s.finished and s.result is not None and s.result.outcome == "abandoned"
    with pytest.raises(AnswerError, match="finished"):
        s.answer("square")
    data = s.to_dict()
    restored = Session.from_dict(Engine.default(), data)
    assert restored.finished and restored.result == s.result


def test_non_text_answer_is_an_error(fig6: Scene) -> None:
    s = Engine.default().start(fig6)
    with pytest.raises(AnswerError):
        s.answer(3)  # type: ignore[arg-type]
    assert s.prompt.kind == "shape"


def test_repeat_does_not_count(fig6: Scene) -> None:
    s = Engine.default().start(fig6)
    first = s.prompt.text
    assert s.answer("repeat").text == first
    s.answer("square")
    assert s.questions == 1


def test_indistinguishable_objects_run_into_max_questions() -> None:
    """Two identical objects at one place: halving can never separate them; NOQ = max (50)."""
    scene = Scene(width=100, height=100, objects=[
        SceneObject(id=0, shape="circle", color="red", bbox=(10, 10, 20, 20)),
        SceneObject(id=1, shape="circle", color="red", bbox=(10, 10, 20, 20)),
    ])
    s = Engine.default().start(scene)
    target = scene.by_id(0)
    while not s.finished:
        s.answer(truthful_answer(s.prompt, target, scene))
    assert s.result is not None
    assert (s.result.outcome, s.result.questions) == ("not_identified", 50)


def test_sessions_leave_the_machine_when_done(fig6: Scene) -> None:
    engine = Engine.default()
    sessions = [engine.start(fig6) for _ in range(20)]
    assert engine.flow.live_sessions == 20
    for s in sessions:
        s.answer("quit")
    assert engine.flow.live_sessions == 0


def test_truthful_person_always_succeeds_on_separable_scenes() -> None:
    engine = Engine.default()
    for seed in range(30):
        scene = random_scene(seed, 3 + seed % 10)
        for target in scene.objects:
            s = engine.start(scene)
            while not s.finished:
                s.answer(truthful_answer(s.prompt, target, scene))
            assert s.result is not None and s.result.object == target, (seed, target)


def test_bench_engine_small() -> None:
    result = bench_engine("thesis", sessions=50)
    assert result["live_sessions"] == 50 and result["machine_after"] == 0
    assert result["outcomes"] == {"identified": 50}
    assert result["bytes_per_session"] > 0


def test_escape_sequences_and_control_characters_are_dropped(fig6: Scene) -> None:
    s = Engine.default().start(fig6)
    s.answer("\x1b[Dsq\x00uare\x07")
    assert s.prompt.kind == "color"
    p = s.answer("\x1b[A")
    assert p.reprompt and "\x1b" not in p.text


def test_repeating_for_ever_does_not_grow_the_session(fig6: Scene) -> None:
    from itr_engine.session import MAX_TRANSCRIPT

    session = Engine.from_yaml("thesis").start(fig6)
    for _ in range(3000):
        session.answer("repeat")
    assert len(session.transcript) == MAX_TRANSCRIPT
    assert session.transcript[-1]["text"] == "What shape is the object?"
    assert len(json.dumps(session.to_dict())) < 200_000
    assert session.answer("circle").kind == "confirm"


@pytest.mark.parametrize(("field", "value", "why"), [
    ("result", {"outcome": "PWNED", "questions": -1, "object": None}, "result must have an outcome"),
    ("result", {"outcome": "identified", "questions": -1, "object": None}, "questions must be a whole number"),
    ("result", {"outcome": "identified", "questions": 1, "object": {"id": 99}}, "object 99"),
    ("reprompt", 5, "reprompt must be text"),
    ("questions", -1, "questions must be a whole number"),
    ("retries", 10**400, "retries must be a whole number"),
    ("questions", True, "questions must be a whole number"),
    ("transcript", [{"role": "root", "state": "x", "text": "y"}], "transcript entries"),
    ("transcript", "everything", "transcript must be a list"),
    ("slots", {"shape": ["a"]}, "slots must map"),
    ("locale", ["en"], "locale must be text"),
    ("candidates", [0, 77], "names object 77"),
    ("candidates", ["0"], "candidates must be a list of object ids"),
    ("kinds", {"location": {"region": [0, 0, float("nan"), 1]}}, "region must be four finite numbers"),
    ("kinds", {"location": {"region": [0, 0, 1, 1], "split_step": -1}}, "split_step must be a whole number"),
    ("kinds", {"menu": {"menu_choice": 7}}, "menu_choice must be text"),
    ("kinds", {"location": {"region": [0, 0, 640, float("inf")]}}, "region must be four finite numbers"),
    ("kinds", {"location": {"region": [0, 0, 1e9, 1e9]}}, r"region must be \[x0, y0, x1, y1\] with 0 <= x0 <= x1"),
    ("kinds", {"location": {"region": [-1, 0, 10, 10]}}, "region must be .*the scene's image"),
    ("kinds", {"location": {"region": [600, 400, 10, 10]}}, "region must be .* x0 <= x1"),
    ("kinds", {"location": {"region": [0, 400, 10, 10]}}, "region must be .* y0 <= y1"),
    ("kinds", {"location": {"region": [0, 0, 640, 480], "asked": -1}}, "location has 'asked', which is none of its"),
    ("kinds", {"location": {"region": [0, 0, 640, 480], "split_step": 10**12}}, "split_step must be a whole number"),
    ("kinds", {"location": {"region": [0, 0, 640, 480], "split_step": 1.0}}, "split_step must be a whole number"),
    ("kinds", {"location": None}, "location must be a mapping of region and split_step"),
    ("kinds", {"menu": {"key": "1"}}, "menu has 'key', which is none of its fields"),
    ("kinds", {"tele port!": {}}, "names 'tele port!', which is no inquiry kind that keeps state"),
    ("kinds", {"__proto__": {}}, "names '__proto__', which is no inquiry kind that keeps state"),
    ("kinds", {"nosuch": {}}, "names 'nosuch', which is no inquiry kind that keeps state"),
    ("kinds", {"confirm": {}}, "names 'confirm', which is no inquiry kind that keeps state"),
    ("prior", [[99, 1.0]], "prior names object 99, which is not in the scene"),
    ("prior", [[True, 1.0]], "prior must be a list of object ids, each with its weight"),
    ("prior", [[1.5, 1.0]], "prior must be a list of object ids, each"),
    ("prior", [[[0], 1.0]], "prior must be a list of object ids, each"),
    ("prior", [[0, 1.0], [0, 2.0]], "prior names an object more than once"),
    ("prior", [[0, "1"]], "prior weights must be numbers"),
    ("prior", [[0, float("nan")]], "prior weight of object 0 must be a number from 0"),
    ("prior", "ab", r"prior must be a list of \[object id, weight\] pairs"),
    ("prior", [[0, 1.0, 2.0]], r"prior must be a list of \[object id, weight\] pairs"),
    ("format", True, "'format' must be the whole number 1 or 2, not True"),
    ("format", 1.0, "'format' must be the whole number 1 or 2, not 1.0"),
    ("format", 2.0, "'format' must be the whole number 1 or 2, not 2.0"),
    ("format", None, "'format' must be the whole number 1 or 2, not None"),
    ("region", [0, 0, 640, 480], "region is a field of format 1; format 2 keeps it in its kind's slot"),
    ("menu_choice", "1", "menu_choice is a field of format 1"),
    ("kinds", [], "kinds must map inquiry kinds"),
    ("messages", [{"a": 1}], "messages must be text"),
    ("scene", {"width": 1}, "scene is missing"),
    ("state", ["start"], "is not in flow"),
])
def test_a_forged_snapshot_is_refused_naming_the_field(fig6: Scene, field: str, value: object, why: str) -> None:
    engine = Engine.default()
    data = engine.start(fig6).to_dict()
    data[field] = value
    with pytest.raises(SessionError, match=why):
        Session.from_dict(engine, data)
    assert Session.from_dict(engine, engine.start(fig6).to_dict()).prompt.kind == "shape"  # the rest go on


def test_a_move_out_of_a_reprompted_question_asks_the_new_state_afresh(fig6: Scene) -> None:
    """"quit" at the sub-flow's reprompt: the menu's own question follows, its first try
    (not the shape reprompt with the menu's buttons, nor the menu's second nomatch text)."""
    s = Engine.from_yaml("menu").start(fig6)
    s.answer("1")
    assert s.answer("blah").reprompt
    p = s.answer("quit")
    assert (p.kind, p.state, p.reprompt) == ("menu", "again", False)
    assert p.text == "1: Try again; 9: Quit. Press * for the main menu."
    assert s.transcript[-1] == {"role": "engine", "state": "again", "text": p.text}
    assert s.answer("square").text.startswith('Sorry, "square" is not an option.')

KITCHEN_TABLE = SCENES / "kitchen_table.json"
FIRST = "There is nothing to go back to: this is the first question."


def test_back_undoes_the_last_answer_and_a_different_one_works(fig6: Scene) -> None:
    """A state with no ``back:`` target: "back" after a colour asks the colour again, over the
    candidates as they were, with the question counter as it was; another colour then narrows."""
    s = Engine.default().start(fig6)
    s.answer("square")
    before = s.prompt
    assert before.text == "I see 4 squares. What colour is it?" and s.questions == 1
    after = s.answer("purple")
    assert after.kind == "location" and s.candidates == [0, 1] and s.questions == 2
    seen: list[list[int]] = []
    s.on("candidates", seen.append)
    again = s.answer("back")
    assert (again.kind, again.text, again.candidates, again.messages) == (before.kind, before.text,
                                                                        before.candidates, [])
    assert (s.state, s.candidates, s.questions, again.reprompt) == ("ask_color", [0, 1, 2, 3], 1, False)
    assert seen == [[0, 1, 2, 3]]
    assert s.answer("go back").text == "What shape is the object?" and s.candidates == [0, 1, 2, 3, 4, 5]
    assert s.questions == 0
    s.answer("square")
    s.answer("yellow")  # a different answer than before: one yellow square, "is this it?"
    assert s.prompt.kind == "confirm" and s.candidates == [2]
    assert s.answer("yes").kind == "say" and s.result is not None and s.result.object is not None
    assert (s.result.object.id, s.result.questions) == (2, 2)  # ("is this it?" is not counted)
    assert [t["text"] for t in s.transcript if t["role"] == "person"] == [
        "square", "purple", "back", "go back", "square", "yellow", "yes"]


def test_back_at_the_first_question_says_so_and_never_counts_as_not_understood(fig6: Scene) -> None:
    s = Engine.default().start(fig6)
    for word in ("back", "previous", "back", "back", "back", "back"):  # more than retries.max
        prompt = s.answer(word)
        assert (prompt.messages, prompt.text, prompt.reprompt) == ([FIRST], "What shape is the object?", False)
        assert not s.finished and s.state == "ask_shape"
    s.answer("blah")  # a reprompt; "back" then asks the question itself again
    prompt = s.answer("back")
    assert (prompt.text, prompt.reprompt) == ("What shape is the object?", False)
    s.answer("square")
    s.answer("back")
    assert s.answer("back").messages == [FIRST]
    s.answer("square")
    s.answer("start over")  # the first question again: nothing to go back over
    assert s.answer("back").messages == [FIRST]


def test_a_state_with_its_own_back_target_still_goes_there(fig6: Scene) -> None:
    """menu.yaml's ``again`` names ``back: main``; its sub-flow's first question does not: "back"
    there undoes the menu's "1"."""
    s = Engine.from_yaml(DIALOGS / "menu.yaml").start(fig6)
    assert (s.answer("1").text, s.state) == ("What shape is the object?", "find/ask_shape")
    assert s.answer("back").state == "main" and s.prompt.messages == []
    s.answer("1")
    s.answer("square")
    assert s.answer("quit").state == "again"
    assert s.answer("back").state == "main" and s.prompt.messages == []


def test_back_after_a_resume_has_nothing_to_go_back_to(fig6: Scene) -> None:
    engine = Engine.default()
    s = engine.start(fig6)
    s.answer("square")
    again = Session.from_dict(engine, s.to_dict())
    s.close()
    prompt = again.answer("back")
    assert (prompt.messages, again.state, again.candidates) == ([FIRST], "ask_color", [0, 1, 2, 3])


@pytest.mark.parametrize(("locale", "words", "colour", "first"), [
    ("es", ("atrás", "volver"), "roja", "No hay nada a lo que volver: esta es la primera pregunta."),
    ("fr", ("retour", "précédent"), "rouge", "Il n'y a rien avant : c'est la première question, on ne peut pas "
                                              "revenir en arrière.")])
def test_back_in_spanish_and_french(locale: str, words: tuple[str, str], colour: str, first: str) -> None:
    engine = Engine.from_yaml(DIALOGS / "adaptive.yaml")
    s = engine.start(Scene.load(KITCHEN_TABLE), locale=locale)
    question = s.prompt.text
    assert s.answer(words[0]).messages == [first] and s.prompt.text == question
    s.answer(colour)
    assert s.candidates == [3, 5, 9] and s.questions == 1
    prompt = s.answer(words[1])
    assert (prompt.text, prompt.messages, s.candidates, s.questions) == (question, [], list(range(10)), 0)
