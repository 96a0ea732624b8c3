"""Natural answers, first step (issue 15): a whole description in one answer, read by the
rule-based reference parser, applied at once (mixed initiative); "start over" anywhere."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from itr_engine import Engine, Scene
from itr_engine.answers import hear, nearest
from itr_engine.inquiry.attribute import attribute_kind
from itr_engine.plugins import PARSERS, Registry
from itr_engine.reference import Reference, parse_reference, resolve
from itr_engine.simulate import play
from itr_engine.testing import adaptive_without_choice, kitchen_scene, plugin_distribution, random_scene

from .helpers import SCENES, dialogue_figures

KITCHEN = Scene.load(SCENES / "kitchen_02.json")


def _lexicons(scene: Scene) -> dict[str, dict[str, tuple[str, ...]]]:
    session = Engine.from_yaml("kitchen").start(scene)  # its kinds see it through its context
    return {a: attribute_kind(a).values(session._ctx) for a in ("category", "color", "material", "size")}


@pytest.mark.parametrize(("text", "meant"), [
    ("the red mug", {"attributes": {"color": "red", "category": "mug"}}),
    ("could you bring me the red mug, please?", {"attributes": {"color": "red", "category": "mug"}}),
    ("I'd like a small blue plate", {"attributes": {"size": "small", "color": "blue", "category": "plate"}}),
    ("it's a spoon", {"attributes": {"category": "spoon"}}),
    ("the green one", {"attributes": {"color": "green"}}),
    ("the plate on the left", {"attributes": {"category": "plate"}, "side": "left"}),
    ("the mug at the back on the right", {"attributes": {"category": "mug"}, "side": "top right"}),
    ("the leftmost spoon", {"attributes": {"category": "spoon"}, "extreme": "left"}),
    ("the second plate from the left", {"attributes": {"category": "plate"}, "ordinal": [2, "left"]}),
    ("the third from the right", {"ordinal": [3, "right"]}),
    ("the second one", {"ordinal": [2, ""]}),
    ("the last one", {"ordinal": [-1, ""]}),
    ("the biggest plate", {"attributes": {"category": "plate"}, "size": "large"}),
    ("the plate between the blue mug and the black mug", {
        "attributes": {"category": "plate"}, "relation": "between",
        "landmark": {"attributes": {"color": "blue", "category": "mug"}},
        "second": {"attributes": {"color": "black", "category": "mug"}}}),
    ("the mug next to the grey pan", {"attributes": {"category": "mug"}, "relation": "next_to",
                                      "landmark": {"attributes": {"color": "grey", "category": "pan"}}}),
    ("the spoon to the left of the red mug", {"attributes": {"category": "spoon"}, "relation": "left_of",
                                              "landmark": {"attributes": {"color": "red", "category": "mug"}}}),
    ("not the red one", {"negated": {"color": ["red"]}}),
    ("not red or blue", {"negated": {"color": ["red", "blue"]}}),
    ("not red, blue", {"attributes": {"color": "blue"}, "negated": {"color": ["red"]}}),
    ("any but the spoon", {"negated": {"category": ["spoon"]}}),
    ("the other mug", {"attributes": {"category": "mug"}, "other": True}),
])
def test_the_parser_reads_a_whole_description(text: str, meant: dict[str, object]) -> None:
    ref = parse_reference(text, _lexicons(KITCHEN))
    assert ref.to_dict() == meant
    assert Reference.from_dict(ref.to_dict()) == ref


@pytest.mark.parametrize(("text", "ids"), [
    ("the red mug", [5]),
    ("the plate on the left", [1, 7, 15]),
    ("the white plate in the middle", [3]),
    ("the leftmost mug", [10]),
    ("the second plate from the left", [7]),
    ("the biggest plate", [1]),
    ("the smallest mug", [10]),
    ("the mug next to the grey pan", [5]),
    ("the spoon to the right of the red mug", [9]),
    ("the plate between the blue mug and the black mug", [0, 3, 7, 11, 12]),
    ("a mug, not the red one", [2, 10, 13]),
    ("the purple plate", []),
])
def test_a_reference_resolves_to_the_objects_it_fits(text: str, ids: list[int]) -> None:
    found = resolve(parse_reference(text, _lexicons(KITCHEN)), KITCHEN, KITCHEN.ids)
    assert sorted(found) == sorted(ids)


def test_between_two_landmarks_of_one_kind() -> None:
    scene = Scene.from_dict({"width": 640, "height": 480, "objects": [
        {"id": 0, "category": "bowl", "bbox": [60, 60, 80, 80]},
        {"id": 1, "category": "bowl", "bbox": [460, 60, 80, 80]},
        {"id": 2, "category": "spoon", "bbox": [290, 80, 20, 60]},
        {"id": 3, "category": "spoon", "bbox": [290, 350, 20, 60]},
        {"id": 4, "category": "spoon", "bbox": [600, 80, 20, 60]}]})
    ref = parse_reference("the spoon between the two bowls", _lexicons(scene))
    assert ref.relation == "between" and resolve(ref, scene, scene.ids) == [2]


def test_a_unique_description_takes_two_answers_the_description_and_yes() -> None:
    session = Engine.from_yaml("kitchen").start(KITCHEN)
    prompt = session.answer("could you bring me the red mug please")
    assert prompt.kind == "confirm" and prompt.highlight == 5
    session.answer("yes")
    assert session.result is not None and session.result.object is not None and session.result.object.id == 5
    assert session.result.questions == 1


def test_what_a_description_said_is_not_asked_again() -> None:
    session = Engine.from_yaml("kitchen").start(KITCHEN)
    prompt = session.answer("the green one")  # asked what kind of thing; said the colour instead
    assert prompt.kind == "choose" and prompt.candidates == [13, 15]  # "What colour?" is skipped


def test_over_answering_at_a_blocks_question_in_adaptive() -> None:
    scene = Scene.load(SCENES / "figure6.json")
    session = Engine.from_yaml("adaptive").start(scene)
    assert session.prompt.kind == "color"
    prompt = session.answer("the purple square at the top")
    assert prompt.kind == "confirm" and prompt.highlight == 0


def test_the_thesis_flow_stays_one_attribute_at_a_time() -> None:
    session = Engine.from_yaml("thesis").start(Scene.load(SCENES / "figure6.json"))
    prompt = session.answer("the purple square at the top")
    assert prompt.kind == "color" and len(prompt.candidates) == 4  # the thesis asks the colour anyway


def test_start_over_works_at_every_question() -> None:
    for flow, answers in (("kitchen", ["plates", "white"]), ("thesis", ["square"]), ("adaptive", ["purple"])):
        scene = KITCHEN if flow == "kitchen" else Scene.load(SCENES / "figure6.json")
        session = Engine.from_yaml(flow).start(scene)
        first = session.prompt
        for a in answers:
            session.answer(a)
        assert session.prompt.candidates != first.candidates
        again = session.answer("let's start over")
        assert (again.kind, again.candidates, again.state) == (first.kind, first.candidates, first.state), flow
        result = play(session, scene.by_id(3 if flow == "kitchen" else 0))
        assert result.outcome == "identified"


def test_near_misspellings_only_of_nearly_the_same_length() -> None:
    colors = {"brown": ("brown",), "green": ("green",)}
    assert hear("how big", colors).value is None  # "how" is not "brown"
    assert hear("gren", colors).value == "green"
    assert nearest("bring", ["big", "bring me"]) is None
    assert nearest("sqaure", ["square", "circle"]) == "square"


def test_a_person_who_describes_first_needs_about_two_answers() -> None:
    for make, fixed in ((kitchen_scene, "kitchen"), (random_scene, "thesis")):
        scenes = [make(950 + i, 3 + i % 10) for i in range(30)]  # test seeds; the benchmark starts at 20000
        figures = {flow: dialogue_figures(engine, scenes, describing=True) for flow, engine in (
            ("fixed", Engine.from_yaml(fixed)), ("adaptive", Engine.from_yaml("adaptive")),
            ("adaptive_no_choice", adaptive_without_choice()))}
        assert all(f["found_describing"] == 1.0 for f in figures.values()), figures
        adaptive = figures["adaptive"]
        assert adaptive["answers_describing"] <= 2.1 < adaptive["answers"], adaptive
        if fixed == "thesis":  # the thesis' flow reads one attribute at a time: describing gains nothing
            assert figures["fixed"]["answers_describing"] == figures["fixed"]["answers"]


def test_the_described_words_denote_the_object_they_were_made_for() -> None:
    from itr_engine.inquiry.understand import understand
    from itr_engine.reference.parse import RulesParser
    from itr_engine.simulate import describing_answer

    session = Engine.from_yaml("kitchen").start(KITCHEN)
    for obj in KITCHEN.objects:
        words = describing_answer(obj, KITCHEN)
        assert resolve(understand(session._ctx, words, RulesParser()), KITCHEN, KITCHEN.ids) == [obj.id], words


def test_help_says_what_can_be_said_now_and_changes_nothing() -> None:
    session = Engine.from_yaml("kitchen").start(KITCHEN)
    before = session.prompt
    prompt = session.answer("what can I say?")
    said = " ".join(prompt.messages)
    assert "You can answer: mug, pan, plate, spoon." in said and "describe it in one go" in said
    assert "start over" in said and prompt.candidates == before.candidates and session.questions == 0
    session.answer("the red mug")
    assert "describe it" in " ".join(session.answer("help").messages)  # "is this it?" takes a correction too
    thesis = Engine.from_yaml("thesis").start(Scene.load(SCENES / "figure6.json"))
    said = " ".join(thesis.answer("help").messages)
    assert "circle, square, rectangle" in said and "describe" not in said


HOST_PARSER = '''
from itr_engine.reference import Reference


class ColourWords:
    """A host's own parser: reads only "colour <word>" (as an NLU service might answer)."""

    name = "colour_words"

    def parse(self, text, lexicons, locale):
        words = text.lower().split()
        if "colour" in words and words.index("colour") + 1 < len(words):
            return Reference({"color": words[words.index("colour") + 1]})
        return Reference()


class Broken:
    name = "broken"

    def parse(self, text, lexicons, locale):
        raise RuntimeError("the NLU service is down")
'''


@pytest.fixture
def host_parsers(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Registry]:
    """A distribution with two reference parsers, installed for this test only, and a registry
    that finds them (the process's found its entry points before, and keeps them)."""

    plugin_distribution(tmp_path, "itr_parser_fixture", HOST_PARSER, {PARSERS: {
        "colour_words": "itr_parser_fixture:ColourWords", "broken": "itr_parser_fixture:Broken"}})
    monkeypatch.syspath_prepend(str(tmp_path))
    yield Registry()


def test_a_host_brings_its_own_reference_parser(host_parsers: Registry) -> None:
    from itr_engine import FlowError, PluginError

    text = (SCENES.parent.parent / "itr_engine" / "dialogs" / "kitchen.yaml").read_text("utf-8")
    engine = Engine.from_text(text.replace("descriptions: true", "descriptions: true\nparser: colour_words"),
                              registry=host_parsers)
    session = engine.start(KITCHEN)
    assert session.answer("colour green").candidates == [13, 15]  # read by the host's parser
    broken = Engine.from_text(text.replace("descriptions: true", "descriptions: true\nparser: broken"),
                              registry=host_parsers)
    session = broken.start(KITCHEN)
    with pytest.raises(PluginError, match=r"broken.*the NLU service is down"):
        session.answer("the red mug")
    assert session.prompt.kind == "category" and not session.finished  # the session goes on
    assert session.answer("repeat").kind == "category"
    with pytest.raises(FlowError, match=r"unknown parser 'colour_word'.*did you mean 'colour_words'"):
        Engine.from_text(text.replace("descriptions: true", "descriptions: true\nparser: colour_word"),
                         registry=host_parsers)


@pytest.mark.parametrize(("first", "correction", "then"), [
    ("the red mug", "no, I meant the blue one", ("confirm", [10])),  # the colour replaced, the mug kept
    ("the red mug", "not red, blue", ("confirm", [10])),
    ("the red mug", "the other mug", ("choose", [2, 10, 13])),  # any other mug
    ("the red mug", "no", ("color", [0, 1, 2, 3, 4, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15])),  # a plain no
    ("the red mug", "no, the purple one", ("color", [0, 1, 2, 3, 4, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15])),  # fits none
])
def test_a_correction_at_is_this_it_replaces_what_it_corrects(first: str, correction: str,
                                                              then: tuple[str, list[int]]) -> None:
    session = Engine.from_yaml("kitchen").start(KITCHEN)
    assert session.answer(first).kind == "confirm"
    prompt = session.answer(correction)
    assert (prompt.kind, prompt.candidates) == then
    again = Engine.from_yaml("kitchen").resume(session.to_dict())  # a snapshot carries it all
    assert again.prompt.candidates == prompt.candidates


def test_yes_with_words_after_it_is_yes_and_the_other_one_is_another_of_those_said() -> None:
    session = Engine.from_yaml("kitchen").start(KITCHEN)
    session.answer("the red mug")
    assert session.answer("yes, the red one").kind == "say" and session.result is not None
    blocks = Engine.from_yaml("adaptive").start(Scene.load(SCENES / "figure6.json"))
    assert blocks.answer("the purple square at the top").highlight == 0
    prompt = blocks.answer("no, the other one")
    assert prompt.kind == "confirm" and prompt.highlight == 1  # the other purple square
