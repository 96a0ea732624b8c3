"""Detection ids survive (DESIGN "Robot stacks"): an object made from a detection keeps the
detection's own id as ``detection_id`` beside the engine's ``id``, in the scene, its JSON,
``itr perceive --json``, the protocol's options and results."""

from __future__ import annotations

import json
from typing import Any

import pytest

from itr_engine import Engine, Scene, SceneError, SceneObject
from itr_engine.prompts import Option, Prompt
from itr_engine.serve.server import Server
from itr_engine.serve.store import MemoryStore

from .helpers import DETECTED, run

IMAGE = DETECTED / "kitchen_01.jpg"
DETECTIONS = DETECTED / "kitchen_01.json"


def _boxes() -> dict[str, tuple[str, tuple[float, float]]]:
    """The example file's detections by their own id: (class, box centre)."""
    data = json.loads(DETECTIONS.read_text("utf-8"))
    return {d["id"]: (d["results"][0]["hypothesis"]["class_id"],
                      (d["bbox"]["center"]["position"]["x"], d["bbox"]["center"]["position"]["y"]))
            for d in data["detections"]}


def test_each_object_keeps_the_id_of_the_detection_it_was_made_from() -> None:
    scene = Scene.from_detections(DETECTIONS, image=IMAGE)
    boxes = _boxes()
    assert sorted(str(o.detection_id) for o in scene.objects) == sorted(boxes)
    assert [o.id for o in scene.objects] == list(range(len(boxes)))  # renumbered by score ...
    assert [o.detection_id for o in scene.objects] != sorted(boxes)  # ... so only detection_id tells them apart
    for o in scene.objects:
        category, centre = boxes[str(o.detection_id)]
        assert o.category == category
        assert abs(o.center[0] - centre[0]) <= 1 and abs(o.center[1] - centre[1]) <= 1


def test_coco_annotation_ids_are_kept_as_numbers_and_detections_without_ids_have_none() -> None:
    coco = [{"id": 9001, "image_id": 1, "category_id": 1, "bbox": [10, 10, 40, 40], "score": 0.5},
            {"id": 77, "image_id": 1, "category_id": 2, "bbox": [100, 10, 40, 40], "score": 0.9},
            {"image_id": 1, "category_id": 1, "bbox": [200, 10, 40, 40], "score": 0.7}]
    scene = Scene.from_detections(coco, {"1": "mug", "2": "plate"}, width=320, height=240)
    assert [(o.category, o.detection_id) for o in scene.objects] == [("plate", 77), ("mug", None), ("mug", 9001)]
    assert "detection_id" not in scene.objects[1].to_dict()
    ros = {"detections": [{"id": "", "results": [{"hypothesis": {"class_id": "cup", "score": 0.9}}],
                           "bbox": {"center": {"position": {"x": 20, "y": 20}}, "size_x": 10, "size_y": 10}}]}
    assert Scene.from_detections(ros, width=64, height=64).objects[0].detection_id is None  # ROS' default ""


@pytest.mark.parametrize("ref", [True, 1.5, "x" * 65, 2**60, ["a"]])
def test_a_bad_detection_id_is_refused_with_the_field_named(ref: Any) -> None:
    coco = [{"id": ref, "image_id": 1, "category_id": "cup", "bbox": [10, 10, 40, 40], "score": 0.5}]
    with pytest.raises(SceneError, match=r"\[0\]\.id"):
        Scene.from_detections(coco, width=64, height=64)
    with pytest.raises(SceneError, match="detection_id"):
        Scene.from_dict({"width": 64, "height": 64, "objects": [{"id": 0, "bbox": [1, 1, 5, 5], "detection_id": ref}]})


def test_scene_json_writes_and_reads_detection_ids() -> None:
    scene = Scene.from_detections(DETECTIONS, image=IMAGE)
    again = Scene.from_json(scene.to_json())
    assert [o.detection_id for o in again.objects] == [o.detection_id for o in scene.objects]
    assert SceneObject(id=3, bbox=(0, 0, 4, 4), detection_id=12).to_dict()["detection_id"] == 12


def test_itr_perceive_json_gives_each_objects_detection_id() -> None:
    code, out, _ = run("perceive", str(IMAGE), "--detections", str(DETECTIONS), "--json")
    assert code == 0
    boxes = _boxes()
    objects = json.loads(out)["objects"]
    assert {o["detection_id"] for o in objects} == set(boxes)
    assert all(o["attributes"]["category"] == boxes[o["detection_id"]][0] for o in objects)


def test_the_protocols_options_and_result_carry_the_detection_id() -> None:
    server = Server(MemoryStore(), default_flow="kitchen", image_dirs=[DETECTED])

    def ask(**request: Any) -> dict[str, Any]:
        reply: dict[str, Any] = json.loads(server.handle(json.dumps({"id": 1, **request})))
        assert "error" not in reply, reply
        return reply

    detections = json.loads(DETECTIONS.read_text("utf-8"))
    started = ask(op="start", detections=detections, image=str(IMAGE))
    sid = started["session"]
    reply = ask(op="answer", session=sid, text="a mug")
    assert reply["prompt"]["kind"] == "color"
    reply = ask(op="answer", session=sid, text="black")
    assert reply["prompt"]["kind"] == "confirm"
    reply = ask(op="answer", session=sid, text="yes")
    obj = reply["result"]["object"]
    assert reply["result"]["outcome"] == "identified" and obj["detection_id"] == "yolo-1063"
    assert _boxes()["yolo-1063"][0] == "mug"

    mugs = Scene(width=640, height=480, objects=[
        SceneObject(id=i, color="red", attributes={"category": "mug"}, bbox=(10 + 150 * i, 100, 50, 50),
                    detection_id=f"det-{9 - i}") for i in range(3)])
    prompt = ask(op="start", flow="adaptive", scene=mugs.to_dict())["prompt"]
    assert prompt["kind"] == "choose"  # three alike: the flow lists them
    assert [(o["object_id"], o["detection_id"]) for o in prompt["options"]] == [(0, "det-9"), (1, "det-8"),
                                                                                (2, "det-7")]
    session = Engine.from_yaml("adaptive").start(mugs)
    assert [o.detection_id for o in session.prompt.options] == ["det-9", "det-8", "det-7"]


def test_an_option_round_trips_its_detection_id_through_the_prompts_json() -> None:
    prompt = Prompt.from_dict(Prompt(kind="choose", text="Which?",  # type: ignore[arg-type]
                                     options=[Option("1", "the red mug", 4, "det-4"), Option("2", "none")]).to_dict())
    assert [(o.object_id, o.detection_id) for o in prompt.options] == [(4, "det-4"), (None, None)]
    assert "detection_id" not in prompt.options[1].to_dict()
