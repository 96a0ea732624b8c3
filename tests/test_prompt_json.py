"""A prompt that came as JSON (the protocol's ``prompt``) is read back checked: what is wrong
is an ItrError naming the field, never a KeyError, ValueError or AttributeError from inside."""

from __future__ import annotations

import json
from typing import Any

import pytest

from itr_engine import Engine, ItrError, Option, Prompt, Result, Scene, SceneObject


def _location_prompt() -> dict[str, Any]:
    """The prompt of a location question (three red circles: shape and colour leave all three)."""
    session = Engine.default().start(Scene(width=640, height=480, objects=[
        SceneObject(id=i, shape="circle", color="red", bbox=box) for i, box in
        enumerate([(40, 40, 40, 40), (40, 400, 40, 40), (200, 300, 40, 40)])]))
    for answer in ("circle", "red"):
        session.answer(answer)
    data: dict[str, Any] = json.loads(json.dumps(session.prompt.to_dict()))
    return data


def test_a_prompt_comes_back_from_its_json_as_it_was(fig6: Scene) -> None:
    session = Engine.default().start(fig6)
    for answer in ("", "square", "purple", "yes"):
        if answer:
            session.answer(answer)
        prompt = session.prompt
        assert Prompt.from_dict(json.loads(json.dumps(prompt.to_dict()))) == prompt
    assert Prompt.from_dict({"kind": "say", "text": "Hello", "newer": 1}) == Prompt("say", "Hello")  # type: ignore[arg-type]
    option = Option("1", "Start", 3, "d-7")
    assert Option.from_dict(option.to_dict()) == option


@pytest.mark.parametrize(("data", "said"), [
    (None, "a prompt: must be a JSON object, not NoneType"),
    ([], "a prompt: must be a JSON object, not list"),
    ({"kind": "shape"}, "a prompt: is missing text"),
    ({"text": "What shape?"}, "a prompt: is missing kind"),
    ({"kind": None, "text": "x"}, "kind must be text, not NoneType"),
    ({"kind": "shape", "text": 7}, "text must be text, not int"),
    ({"kind": "location", "text": "x", "region": [0, 0, float("nan"), 1]}, "region must be a list of 4 finite"),
    ({"kind": "location", "text": "x", "region": [0, 0, float("inf"), 1]}, "region must be a list of 4 finite"),
    ({"kind": "location", "text": "x", "region": [0, 0, 1]}, "region must be a list of 4 finite"),
    ({"kind": "location", "text": "x", "region": [0, 0, True, 1]}, "region must be a list of 4 finite"),
    ({"kind": "location", "text": "x", "region": "left"}, "region must be a list of 4 finite"),
    ({"kind": "shape", "text": "x", "candidates": None}, "candidates must be a list of whole numbers"),
    ({"kind": "shape", "text": "x", "candidates": [1, "2"]}, "candidates must be a list of whole numbers"),
    ({"kind": "shape", "text": "x", "messages": "hi"}, "messages must be a list of text"),
    ({"kind": "shape", "text": "x", "state": None}, "state must be text, not NoneType"),
    ({"kind": "confirm", "text": "x", "highlight": "3"}, "highlight must be a whole number or null"),
    ({"kind": "confirm", "text": "x", "highlight": 3.5}, "highlight must be a whole number or null"),
    ({"kind": "shape", "text": "x", "reprompt": "no"}, "reprompt must be true or false"),
    ({"kind": "shape", "text": "x", "known": [1]}, "known must be a list of text"),
    ({"kind": "menu", "text": "x", "options": {"1": "a"}}, "options must be a list, not dict"),
    ({"kind": "menu", "text": "x", "options": [None]}, r"options\[0\]: must be a JSON object, not NoneType"),
    ({"kind": "menu", "text": "x", "options": [{"key": "1"}]}, r"options\[0\]: is missing label"),
    ({"kind": "menu", "text": "x", "options": [{"key": 1, "label": "a"}]}, r"options\[0\]: key must be text"),
    ({"kind": "menu", "text": "x", "options": [{"key": "1", "label": "a", "object_id": 1.5}]},
     r"options\[0\]: object_id must be a whole number or null"),
    ({"kind": "menu", "text": "x", "options": [{"key": "1", "label": "a", "detection_id": [1]}]},
     r"options\[0\]: detection_id must be text, a whole number or null"),
])
def test_a_prompt_that_is_not_one_is_refused_naming_the_field(data: object, said: str) -> None:
    with pytest.raises(ItrError, match=said):
        Prompt.from_dict(data)  # type: ignore[arg-type]


def test_a_location_prompts_region_comes_back_and_a_forged_one_does_not() -> None:
    data = _location_prompt()
    assert data["kind"] == "location" and Prompt.from_dict(data).region == tuple(data["region"])
    data["region"][2] = float("nan")
    with pytest.raises(ItrError, match="a prompt: region must be a list of 4 finite numbers or null"):
        Prompt.from_dict(data)


def test_a_result_comes_back_from_its_json_and_a_forged_one_is_refused(fig6: Scene) -> None:
    session = Engine.default().start(fig6)
    for answer in ("square", "purple", "yes", "yes"):
        session.answer(answer)
    assert session.result is not None and session.result.object is not None
    data = json.loads(json.dumps(session.result.to_dict()))
    assert Result.from_dict(data) == session.result
    assert Result.from_dict({"outcome": "abandoned", "object": None, "questions": 0}).object is None
    for forged, said in (({**data, "questions": -1}, "a result: questions must be a whole number from 0"),
                         ({**data, "questions": "3"}, "a result: questions must be a whole number"),
                         ({**data, "outcome": None}, "a result: outcome must be text"),
                         ({"outcome": "identified", "questions": 1}, "a result: is missing object"),
                         ({**data, "object": {"id": 1}}, "a result: object: object is missing bbox"),
                         (None, "a result: must be a JSON object")):
        with pytest.raises(ItrError, match=said):
            Result.from_dict(forged)
