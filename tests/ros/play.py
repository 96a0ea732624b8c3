"""Helpers of the ROS tests: a frame the node is sure to have, and a dialogue played as a person."""

from __future__ import annotations

import itertools
import time
from typing import Any

from itr_engine import Prompt, Scene, SceneObject
from itr_engine.simulate import truthful_answer

_STAMPS = itertools.count()


def new_stamp() -> tuple[int, int]:
    """A stamp 10 ms after the last one (as a 100 Hz camera's)."""
    n = next(_STAMPS)
    return (1000 + n // 100, (n % 100) * 10_000_000)


def start_on(client: Any, bgr: Any, detections: str | None = None, *, stamp: tuple[int, int] | None = None,
             then: Any = None, within: float = 15.0) -> tuple[dict[str, Any], dict[str, Any]]:
    """Publish ``bgr`` stamped ``stamp`` (then the frame ``then``, if given, with a later stamp)
    and ``detections``, and start a dialogue: the workload and first prompt. A frame goes
    best-effort and the start service is another channel, so the start is checked to have used
    the frame stamped ``stamp`` (and the detections, if any) and is tried again if not."""
    stamp = stamp or new_stamp()
    end = time.monotonic() + within
    while time.monotonic() < end:
        client.frame(bgr, stamp)
        if then is not None:
            client.frame(then, new_stamp())
        if detections is not None:
            client.detections(detections)
        ok, why = client.call("start")
        if ok:
            work = client.next("workload")
            detected = any(o["detection_id"] for o in work["objects"])
            if work["frame_stamp"] == list(stamp) and detected == (detections is not None):
                return work, client.next("prompt")
            client.call("cancel")
            client.next("result")
            client.drain()
        elif "no camera frame" not in why:
            raise AssertionError(why)
        time.sleep(0.1)
    raise AssertionError(f"the node never started on the frame stamped {stamp}")


def play(client: Any, scene: Scene, target: SceneObject, first: dict[str, Any], *, turns: int = 60
         ) -> tuple[dict[str, Any], list[dict[str, Any]], list[dict[str, Any]]]:
    """Answer as a person wanting ``target`` until the result: it, the prompts and the candidates."""
    prompts, seen = [first], [client.next("candidates")]
    for _ in range(turns):
        if prompts[-1]["finished"]:
            return client.next("result"), prompts, seen
        client.answer(truthful_answer(Prompt.from_dict(prompts[-1]), target, scene))
        prompts.append(client.next("prompt"))
        seen.append(client.next("candidates"))
    raise AssertionError(f"no result after {turns} answers: {prompts[-1]}")
