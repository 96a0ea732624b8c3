"""Scene objects carry attributes (issue 14, first step): any names, shorthand keys, nothing
dropped, category words open, shape and colour from the vocabulary."""

from __future__ import annotations

from pathlib import Path

import pytest

from itr_engine import Scene, SceneError, SceneObject, describe
from itr_engine.descriptions import inventory
from itr_engine.metrics import scene_workload

MUG = {"id": 0, "category": "mug", "color": "red", "bbox": [10, 20, 50, 50]}


def _scene(*objects: dict[str, object]) -> Scene:
    return Scene.from_dict({"width": 300, "height": 300, "objects": list(objects)})


def test_a_detectors_object_is_a_valid_object() -> None:
    obj = _scene(MUG).objects[0]
    assert obj.category == "mug" and obj.color == "red" and obj.shape == "unknown"
    assert obj.attributes == {"category": "mug", "color": "red", "shape": "unknown", "size": "medium"}  # sized
    assert describe(obj, _scene(MUG)) == "the red mug at top left"


def test_attributes_of_any_name_round_trip_and_shorthand_is_the_same_attribute() -> None:
    data = {"id": 1, "bbox": [0, 0, 5, 5], "score": 0.8,
            "attributes": {"Category": " Coffee  Mug ", "material": "ceramic", "colour": "blue"}}
    obj = _scene(data).objects[0]
    assert obj.attributes == {"category": "coffee mug", "material": "ceramic", "color": "blue", "shape": "unknown",
                              "size": "medium"}
    again = SceneObject.from_dict(obj.to_dict())
    assert again == obj and again.score == 0.8 and again.attribute("pattern") == "unknown"
    assert SceneObject.from_dict({"id": 2, "shape": "square", "colour": "red", "bbox": [0, 0, 5, 5]}).color == "red"


@pytest.mark.parametrize(("data", "why"), [
    ({**MUG, "label": "mug"}, "unknown key 'label' in an object"),
    ({**MUG, "colr": "red"}, "did you mean 'color'"),
    ({**MUG, "attributes": {"category": "cup"}}, "category is 'mug' but attributes say 'cup'"),
    ({**MUG, "attributes": {"color": "blue"}}, "color is 'red' but attributes say 'blue'"),
    ({**MUG, "attributes": {"2d": "x"}}, "an attribute name is a word"),
    ({**MUG, "attributes": {"x": 5}}, "x must be a non-empty string"),
    ({**MUG, "attributes": {f"a{i}": "v" for i in range(40)}}, "at most 32 attributes"),
    ({**MUG, "color": "reddish"}, "unknown color 'reddish'"),
    ({**MUG, "score": 1.5}, "score must be a finite number from 0 to 1"),
    ({"id": 0, "category": "mug"}, "missing bbox"),
])
def test_nothing_a_caller_sends_is_dropped_silently(data: dict[str, object], why: str) -> None:
    with pytest.raises(SceneError, match=why):
        _scene(data)


def test_words_for_objects_of_categories() -> None:
    scene = _scene(MUG, {**MUG, "id": 1, "bbox": [200, 200, 40, 40]}, {"id": 2, "category": "plate",
                                                                       "bbox": [100, 100, 80, 80]})
    assert inventory(scene) == "2 red mugs, 1 plate"
    assert describe(scene.by_id(2), scene) == "the plate at centre"


def test_the_workload_over_any_attributes_is_the_thesis_for_shape_and_colour() -> None:
    scene = _scene({"id": 0, "shape": "square", "color": "red", "category": "mug", "bbox": [0, 0, 9, 9]},
                   {"id": 1, "shape": "square", "color": "blue", "category": "mug", "bbox": [50, 0, 9, 9]},
                   {"id": 2, "shape": "circle", "color": "red", "category": "plate", "bbox": [100, 0, 9, 9]})
    thesis = scene_workload(scene)["objects"]
    assert [o["V"] for o in thesis] == [1 / 4, 1 / 2, 1 / 2]  # V = 1/(s h)
    same = scene_workload(scene, ("shape", "color"))["objects"]
    assert [o["V"] for o in same] == [o["V"] for o in thesis]
    kitchen = scene_workload(scene, ("category", "color"))["objects"]
    assert [o["V"] for o in kitchen] == [1 / 4, 1 / 2, 1 / 2] and kitchen[2]["shared"] == {"category": 1, "color": 2}


def test_workload_over_chosen_attributes_from_the_cli_and_the_server(tmp_path: Path) -> None:
    import json

    from itr_engine.serve.server import Server
    from itr_engine.serve.store import MemoryStore

    from .helpers import run

    scene = {"width": 300, "height": 300, "objects": [MUG, {**MUG, "id": 1, "color": "blue",
                                                             "bbox": [200, 20, 50, 50]}]}
    path = tmp_path / "kitchen.json"
    path.write_text(json.dumps(scene))
    code, out, _ = run("workload", str(path), "--attributes", "category,color", "--json")
    assert code == 0 and [o["shared"] for o in json.loads(out)["objects"]] == [{"category": 2, "color": 1}] * 2
    code, out, _ = run("workload", str(path), "--attributes", "category,color")
    assert code == 0 and "red mug" in out and "category" in out.splitlines()[0]
    reply = json.loads(Server(MemoryStore()).handle(json.dumps({"op": "workload", "id": 1, "scene": scene,
                                                                 "attributes": ["category"]})))
    assert [o["V"] for o in reply["workload"]["objects"]] == [0.5, 0.5]
    bad = json.loads(Server(MemoryStore()).handle(json.dumps({"op": "workload", "id": 1, "scene": scene,
                                                               "attributes": "category"})))
    assert bad["error"]["code"] == "bad_request"
