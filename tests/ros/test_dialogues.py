"""Dialogues through a real ``itr ros`` node (adaptive flow, blocks perception) on the bundled
images: the target found, the candidates and workload messages, start while running, cancel."""

from __future__ import annotations

from typing import Any

import cv2
import pytest

from itr_engine.metrics import flow_attributes, scene_workload
from itr_engine.perception import perceive

from ..helpers import SCENES
from .play import play, start_on

NODE_PARAMS = {"flow": "adaptive"}
IMAGES = ("blocks_01.jpg", "blocks_07.jpg", "figure23.jpg")


@pytest.mark.parametrize("name", IMAGES)
def test_a_dialogue_on_a_bundled_image_finds_the_object_meant(client: Any, name: str) -> None:
    bgr = cv2.imread(str(SCENES / name))
    scene = perceive(bgr, backend="blocks")  # what the node sees in the same pixels
    target = scene.objects[len(scene.objects) // 2]
    work, first = start_on(client, bgr)
    assert first["turn"] == 0 and first["session"]
    result, prompts, candidates = play(client, scene, target, first)
    assert result["outcome"] == "identified" and result["session"] == first["session"]
    assert result["object"]["id"] == target.id and result["object"]["bbox"] == list(target.bbox)
    assert result["object"]["description"] and result["questions"] >= 0
    assert [p["turn"] for p in prompts] == list(range(len(prompts)))
    for p, c in zip(prompts, candidates, strict=True):  # each turn: the prompt's candidates, with their boxes
        assert c["turn"] == p["turn"] and [o["id"] for o in c["candidates"]] == p["candidates"]
        assert all(o["bbox"] == list(scene.by_id(o["id"]).bbox) and o["detection_id"] is None
                   for o in c["candidates"])
    from itr_engine import Engine

    expected = scene_workload(scene, flow_attributes(Engine.from_yaml("adaptive").flow.spec, scene))
    assert [o["id"] for o in work["objects"]] == scene.ids
    assert [round(o["W"], 9) for o in work["objects"]] == [round(o["W"], 9) for o in expected["objects"]]
    assert work["scene_clutter"] == expected["scene_clutter"] and work["session"] == first["session"]


def test_a_start_while_a_dialogue_runs_says_so_and_cancel_abandons_it(client: Any) -> None:
    _, first = start_on(client, cv2.imread(str(SCENES / "blocks_02.jpg")))
    client.next("candidates")
    ok, why = client.call("start")
    assert not ok and "running" in why and first["session"] in why
    ok, sid = client.call("cancel")
    assert ok and sid == first["session"]
    client.next("prompt")
    result = client.next("result")
    assert result["outcome"] == "abandoned" and result["object"] is None and result["session"] == sid
    ok, why = client.call("cancel")
    assert not ok and "no dialogue" in why
