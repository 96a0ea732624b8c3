"""``itr bench ros``: an ``itr ros`` node and an rclpy client as two processes on loopback (the
packaged FastDDS profile, a ROS domain of its own): frame -> first prompt for 640x480 frames
(publish, ``start``, the prompt back: transfer, perception, the first turn stored) and answer ->
next prompt (publish, the prompt back), a simulated person answering truthfully."""

from __future__ import annotations

import json
import os
import random
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

from ..prompts import Prompt
from ..scene import Scene
from ..simulate import truthful_answer

__all__ = ["bench_ros", "show_ros"]


def _ms(samples: list[float]) -> dict[str, float]:
    s = sorted(samples)
    return {"n": len(s), "p50": round(1000 * statistics.median(s), 2),
            "p99": round(1000 * s[min(int(0.99 * len(s)), len(s) - 1)], 2), "max": round(1000 * s[-1], 2)}


def _boxes(truth: Scene, stamp: tuple[int, int]) -> dict[str, Any]:
    """A detector's boxes for a generated scene (its blocks' shapes as the classes), as JSON."""
    return {"header": {"stamp": {"sec": stamp[0], "nanosec": stamp[1]}}, "detections": [
        {"id": f"det-{o.id}", "results": [{"hypothesis": {"class_id": o.shape, "score": 0.9}}],
         "bbox": {"center": {"position": {"x": o.center[0], "y": o.center[1]}}, "size_x": o.bbox[2],
                  "size_y": o.bbox[3]}} for o in truth.objects]}


def _dialogue(client: Any, seed: int, size: tuple[int, int], detected: bool, firsts: list[float],
              answers: list[float]) -> str:
    """One dialogue to its end: the frame (and a detector's boxes, if ``detected``) out, start,
    truthful answers; the times appended to ``firsts`` and ``answers``."""
    from ..perception import generate_scene, perceive

    made = generate_scene(seed, width=size[0], height=size[1])
    stamp = (10 * seed, 0)  # seconds apart: an earlier dialogue's boxes lag far more than max_lag
    boxes = _boxes(made.truth, stamp) if detected else None
    # what the node sees in these pixels
    scene = Scene.from_detections(boxes, image=made.image) if boxes else perceive(made.image, backend="blocks")
    text = json.dumps(boxes) if boxes else None
    _, prompt, seconds = client.start_on(made.image, stamp, text)
    firsts.append(seconds)
    alike = [o for o in scene.objects if sum(p.category == o.category and p.color == o.color
                                             for p in scene.objects) == 1] or scene.objects
    target = alike[seed % len(alike)] if alike else None  # one the simulated person can tell apart by its words
    while not prompt["finished"]:
        client.drain("candidates")
        text = truthful_answer(Prompt.from_dict(prompt), target, scene) if target is not None else "quit"
        t0 = time.perf_counter()
        client.answer(text)
        arrived, prompt = client.timed("prompt")
        answers.append(arrived - t0)
    outcome = str(client.next("result")["outcome"])
    client.drain()
    return outcome


def bench_ros(dialogues: int = 40, *, seed: int = 30_000, size: tuple[int, int] = (640, 480),
              flow: str = "adaptive", domain: int | None = None) -> dict[str, Any]:
    from ..ros.client import NodeClient, localhost_env, spawn_node

    domain = domain if domain is not None else random.SystemRandom().randint(1, 101)
    saved = dict(os.environ)
    firsts: dict[bool, list[float]] = {False: [], True: []}
    answers: list[float] = []
    outcomes: dict[str, int] = {}
    with tempfile.TemporaryDirectory(prefix="itr-bench-ros-") as tmp:
        env = localhost_env(domain, {**saved, "XDG_STATE_HOME": tmp})
        os.environ.update(env)  # the client in this process reads them at its init
        namespace = f"/itr_bench_{os.getpid()}"
        node = spawn_node(namespace, {"flow": flow, "store": str(Path(tmp) / "sessions.db")}, env)
        client = None
        try:
            client = NodeClient(namespace, name="bench_person")
            client.wait_ready()
            _dialogue(client, seed - 1, size, False, [], [])  # warm-up: the node's first perception imports more
            t0 = time.perf_counter()
            for i in range(dialogues):  # the first half perceived by the node, the second from a detector's boxes
                detected = i >= dialogues // 2
                outcome = _dialogue(client, seed + i, size, detected, firsts[detected], answers)
                outcomes[outcome] = outcomes.get(outcome, 0) + 1
            wall = time.perf_counter() - t0
        finally:
            if client is not None:
                client.close()
            node.terminate()
            node.wait(timeout=20)
            os.environ.clear()
            os.environ.update(saved)
    return {"dialogues": dialogues, "flow": flow, "frame": f"{size[0]}x{size[1]}", "domain": domain,
            "store": "sqlite", "seconds": round(wall, 2), "frame_to_first_prompt_ms": _ms(firsts[False]),
            "frame_and_detections_to_first_prompt_ms": _ms(firsts[True]),
            "answer_to_prompt_ms": _ms(answers), "outcomes": dict(sorted(outcomes.items()))}


def show_ros(report: dict[str, Any], out: Any) -> int:
    """The report as a table."""
    print(f"itr ros on loopback ({report['flow']}, {report['store']} store, ROS domain {report['domain']}): "
          f"{report['dialogues']} dialogues on {report['frame']} frames in {report['seconds']} s, outcomes "
          f"{report['outcomes']}", file=out)
    print(f"  {'':<30} {'n':>5} {'p50 ms':>9} {'p99 ms':>9} {'max ms':>9}", file=out)
    for key, name in (("frame_to_first_prompt_ms", "frame -> first prompt"),
                      ("frame_and_detections_to_first_prompt_ms", "frame + boxes -> first prompt"),
                      ("answer_to_prompt_ms", "answer -> next prompt")):
        row = report[key]
        print(f"  {name:<30} {row['n']:>5} {row['p50']:>9.2f} {row['p99']:>9.2f} {row['max']:>9.2f}", file=out)
    return 0
