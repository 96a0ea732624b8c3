"""examples/ros_person.py against a real ``itr ros`` node, as docs/ros.md's walk-through runs
it: kitchen detections, the answers typed on its input, the result with its detection."""

from __future__ import annotations

import subprocess
import sys
from typing import Any

from ..helpers import DETECTED, ROOT, RosNode

NODE_PARAMS = {"flow": "kitchen"}
SCRIPT = ROOT / "examples" / "ros_person.py"


def _person(ros_node: RosNode, answers: str, *extra: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(SCRIPT), *extra, "--namespace", ros_node.ns], input=answers,
                          capture_output=True, text=True, timeout=60, env=ros_node.env, check=False)


def test_the_person_script_finds_the_black_mug_and_names_its_detection(ros_node: RosNode, client: Any) -> None:
    run = _person(ros_node, "a mug\nblack\nyes\n", str(DETECTED / "kitchen_01.jpg"), "--detections",
                  str(DETECTED / "kitchen_01.json"))
    assert run.returncode == 0, run.stderr
    assert "robot: I see 2 white plates" in run.stdout and "1 black mug" in run.stdout and "you: black" in run.stdout
    assert "result: identified after 2 questions: the black mug" in run.stdout
    assert "detection yolo-1063)" in run.stdout


def test_the_person_script_says_what_the_node_did_not_understand_and_end_of_input_cancels(
        ros_node: RosNode, client: Any) -> None:
    run = _person(ros_node, "a teapot\n", str(DETECTED / "kitchen_01.jpg"))
    assert run.returncode == 0, run.stderr
    assert "you: a teapot" in run.stdout and "you: (end of input)" in run.stdout
    assert "result: abandoned" in run.stdout
