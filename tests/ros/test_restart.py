"""A real ``itr ros`` node killed in the middle of a dialogue and started again on the same
store: it publishes the dialogue's prompt again and goes on from it. Bad parameters stop the
node at its start with a clear message."""

from __future__ import annotations

import signal
from typing import Any

import cv2
import pytest

from itr_engine import ItrError, Prompt
from itr_engine.perception import perceive
from itr_engine.simulate import truthful_answer

from ..helpers import SCENES, RosNode, namespace
from .play import play, start_on

NODE_PARAMS = {"flow": "thesis"}


def test_a_node_killed_mid_dialogue_takes_it_up_again_from_the_store(ros_node: RosNode, client: Any) -> None:
    bgr = cv2.imread(str(SCENES / "figure23.jpg"))
    scene = perceive(bgr, backend="blocks")
    target = scene.objects[-1]
    _, first = start_on(client, bgr)
    client.next("candidates")
    client.answer(truthful_answer(Prompt.from_dict(first), target, scene))
    asked = client.next("prompt")
    client.next("candidates")
    assert asked["turn"] == 1 and not asked["finished"]

    ros_node.restart()  # SIGKILL: nothing is saved at the end, the store has every turn already
    again = client.next("prompt")
    assert again == asked  # the same session, turn, text, candidates
    ok, why = client.call("start")
    assert not ok and asked["session"] in why
    result, prompts, candidates = play(client, scene, target, again)
    assert candidates[0]["turn"] == 1 and [o["id"] for o in candidates[0]["candidates"]] == asked["candidates"]
    assert result["outcome"] == "identified" and result["object"]["id"] == target.id
    assert result["session"] == first["session"] and prompts[-1]["turn"] > 1
    ok, why = client.call("start")  # the frame went with the old process
    assert not ok and "no camera frame" in why

    assert ros_node.kill(signal.SIGTERM) == 0  # a clean stop
    ros_node.restart()
    assert client.call("start") == (False, "no camera frame yet: publish a sensor_msgs/Image on the image topic")
    assert client.drain("prompt") == {"prompt": []}  # the finished dialogue is not taken up


@pytest.mark.parametrize(("params", "words"), [({"flow": "no_such_flow"}, "unknown flow"),
                                              ({"policy": "no_such_policy"}, "no such plug-in"),
                                              ({"store": "redis://127.0.0.1:1/0"}, "Redis"),
                                              ({"min_score": "1"}, "min_score is a number"),
                                              ({"nms": "1.5"}, "nms is from 0 to 1")])
def test_bad_parameters_stop_the_node_at_its_start_with_a_clear_message(ros_env: dict[str, str],
                                                                       params: dict[str, str], words: str) -> None:
    from itr_engine.ros.client import spawn_node

    with pytest.raises(ItrError, match=words) as caught:
        spawn_node(namespace("bad"), params, ros_env)
    assert "Traceback" not in str(caught.value)
