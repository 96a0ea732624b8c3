"""Bad input on every topic of a real ``itr ros`` node: each gives one ``error`` message naming
the topic, and the node answers the next ``start`` (it never dies of a message)."""

from __future__ import annotations

import json
import queue
from typing import Any

import cv2
import pytest

from ..helpers import SCENES
from .play import start_on

GOOD = SCENES / "blocks_03.jpg"
ROW = 64 * 3
NAN_DETECTIONS = ('{"detections": [{"id": "a", "results": [{"hypothesis": {"class_id": "cup", "score": NaN}}], '
                  '"bbox": {"center": {"position": {"x": 5, "y": 5}}, "size_x": 4, "size_y": 4}}]}')
BAD = {  # what is sent -> (the topic the error names, its code, words of its message)
    "a wrong encoding": (("image", 64, 48, "yuv422", 128, bytes(128 * 48)), "bad_image", "encoding 'yuv422'"),
    "a step smaller than the row": (("image", 64, 48, "bgr8", ROW - 1, bytes((ROW - 1) * 48)), "bad_image",
                                    "smaller than a row"),
    "a 0x0 frame": (("image", 0, 0, "bgr8", 0, b""), "bad_image", "got 0x0"),
    "10000x10000": (("image", 10000, 10000, "rgb8", 30000, bytes(30000)), "bad_image", "got 10000x10000"),
    "data shorter than step x height": (("image", 64, 48, "mono8", 64, bytes(64 * 47)), "bad_image", "data has"),
    "garbage JSON": (("detections/json", "{this is not json"), "bad_json", "not JSON"),
    "NaN in the JSON": (("detections/json", NAN_DETECTIONS), "bad_json", "NaN"),
    "JSON that is no detections": (("detections/json", json.dumps({"boxes": []})), "bad_scene", "Detection2DArray"),
    "a detection without a box": (("detections/json", json.dumps({"detections": [{"results": [
        {"hypothesis": {"class_id": "cup", "score": 0.9}}]}]})), "bad_scene", "bbox"),
    "an answer before start": (("answer", "the red one"), "no_dialogue", "start"),
}


def _send(client: Any, what: tuple[Any, ...]) -> None:
    topic, *args = what
    if topic == "image":
        client.image(*args)
    elif topic == "detections/json":
        client.detections(*args)
    else:
        client.answer(*args)


@pytest.mark.parametrize("case", list(BAD))
def test_each_bad_message_gives_one_error_and_the_node_answers_the_next_start(client: Any, case: str) -> None:
    what, code, words = BAD[case]
    _send(client, what)
    error = client.next("error")
    assert error["code"] == code and error["topic"] == what[0] and words in error["message"], error
    with pytest.raises(queue.Empty):  # one error, not one per retry or per field
        client.inbox["error"].get(timeout=0.3)
    work, first = start_on(client, cv2.imread(str(GOOD)))  # a bad message replaced nothing: no detections held
    assert first["session"] and work["objects"]


def test_an_answer_after_the_dialogue_ended_is_an_error_too(client: Any) -> None:
    start_on(client, cv2.imread(str(GOOD)))
    assert client.call("cancel")[0]
    client.next("result")
    client.answer("yes")
    assert client.next("error")["code"] == "no_dialogue"
