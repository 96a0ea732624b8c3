"""Kitchen detections through a real ``itr ros`` node (kitchen flow): the detector's boxes on
``detections/json`` matched to their frame by stamp, the target found with its detection id."""

from __future__ import annotations

import json
from typing import Any

import cv2
import numpy as np

from itr_engine import Scene

from ..helpers import DETECTED
from .play import new_stamp, play, start_on

NODE_PARAMS = {"flow": "kitchen"}
IMAGE = DETECTED / "kitchen_01.jpg"
DETECTIONS = json.loads((DETECTED / "kitchen_01.json").read_text("utf-8"))


def _detections(stamp: tuple[int, int] | None) -> str:
    header = {"stamp": {"sec": stamp[0], "nanosec": stamp[1]}, "frame_id": "camera"} if stamp else {}
    return json.dumps({**DETECTIONS, "header": header})


def test_detections_are_matched_to_their_frame_by_stamp_and_the_result_names_the_detection(client: Any) -> None:
    kitchen = cv2.imread(str(IMAGE))
    later = np.full_like(kitchen, 128)  # a grey frame after it: measured there, every colour would be grey
    stamp = new_stamp()
    work, first = start_on(client, kitchen, _detections(stamp), stamp=stamp, then=later)
    assert work["detections_stamp"] == list(stamp)
    ids = {d["id"] for d in DETECTIONS["detections"]}
    assert {o["detection_id"] for o in work["objects"]} == ids
    assert first["kind"] == "category"
    client.next("candidates")
    client.answer("a mug")
    assert client.next("prompt")["kind"] == "color"
    client.next("candidates")
    client.answer("black")
    confirm = client.next("prompt")
    assert confirm["kind"] == "confirm"
    seen = client.next("candidates")
    assert [o["detection_id"] for o in seen["candidates"]] == ["yolo-1063"]
    client.answer("yes")
    client.next("prompt")
    client.next("candidates")
    result = client.next("result")
    assert result["outcome"] == "identified"
    assert result["object"]["detection_id"] == "yolo-1063" and result["object"]["attributes"]["category"] == "mug"
    assert result["object"]["color"] == "black" and "mug" in result["object"]["description"]


def test_unstamped_detections_go_with_the_latest_frame_and_any_object_is_found(client: Any) -> None:
    kitchen = cv2.imread(str(IMAGE))
    scene = Scene.from_detections(DETECTIONS, image=kitchen)
    for target in (scene.objects[2], scene.objects[-1]):
        work, first = start_on(client, kitchen, _detections(None))
        assert work["detections_stamp"] is None
        result, _, candidates = play(client, scene, target, first)
        assert result["outcome"] == "identified", result
        assert result["object"]["detection_id"] == target.detection_id and result["object"]["id"] == target.id
        assert all(o["detection_id"] == scene.by_id(o["id"]).detection_id for c in candidates
                   for o in c["candidates"])


def test_detections_lagging_the_latest_frame_by_more_than_max_lag_are_not_used(client: Any) -> None:
    stamp = new_stamp()
    client.detections(_detections(stamp))
    work, _ = start_on(client, cv2.imread(str(IMAGE)), stamp=(stamp[0] + 5, stamp[1]))  # 5 s on: a stopped detector
    assert work["detections_stamp"] is None and not any(o["detection_id"] for o in work["objects"])
