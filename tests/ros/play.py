"""Helpers of the ROS tests: a frame the node is sure to have, and a dialogue played as a person."""

from __future__ import annotations

import itertools
from typing import Any

from itr_engine import Prompt, Scene, SceneObject
from itr_engine.simulate import truthful_answer

_STAMPS = itertools.count()


def new_stamp() -> tuple[int, int]:
    """A stamp 10 ms after the last one (as a 100 Hz camera's)."""
    n = next(_STAMPS)
    return (1000 + n // 100, (n % 100) * 10_000_000)


def start_on(client: Any, bgr: Any, detections: str | None = None, *, stamp: tuple[int, int] | None = None,
             then: Any = None) -> tuple[dict[str, Any], dict[str, Any]]:
    """Publish ``bgr`` (then the frame ``then``, 10 ms later) and ``detections``, and start a
    dialogue on that very frame (:meth:`NodeClient.start_on`): the workload and first prompt."""
    stamp = stamp or new_stamp()
    work, prompt, _ = client.start_on(bgr, stamp, detections, then=None if then is None else (then, new_stamp()))
    return work, prompt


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
