"""``itr bench serve``: many sessions at once over TCP from one client process, each to the end."""

from __future__ import annotations

import asyncio
import json
import math
import os
import random
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

from ..errors import SceneError
from ..prompts import Prompt
from ..scene import Scene, SceneObject
from ..serve.client import Client
from ..simulate import truthful_answer
from ..testing import random_scene
from ..vocabulary import vocabulary
from .processes import running_server

__all__ = ["bench_serve"]


async def _dialogue(port: int, seed: int, flow: str, latencies: list[float]) -> tuple[int, str]:
    reader, writer = await asyncio.open_connection("127.0.0.1", port, limit=1 << 22)
    scene = random_scene(seed, 3 + seed % 10)
    target = scene.objects[seed % len(scene.objects)]
    turns = 0

    async def ask(request: dict[str, Any]) -> dict[str, Any]:
        t0 = time.perf_counter()
        writer.write((json.dumps(request) + "\n").encode())
        await writer.drain()
        line = await reader.readline()
        latencies.append(time.perf_counter() - t0)
        reply: dict[str, Any] = json.loads(line)
        if "error" in reply:
            raise RuntimeError(reply["error"])
        return reply

    reply = await ask({"op": "start", "id": 0, "scene": scene.to_dict(), "flow": flow})
    while not reply["finished"]:
        turns += 1
        text = truthful_answer(Prompt.from_dict(reply["prompt"]), target, scene)
        reply = await ask({"op": "answer", "id": turns, "session": reply["session"], "text": text})
    writer.close()
    await writer.wait_closed()
    return turns, reply["result"]["outcome"]


async def _run(port: int, sessions: int, flow: str) -> dict[str, Any]:
    latencies: list[float] = []
    t0 = time.perf_counter()
    results = await asyncio.gather(*(_dialogue(port, 1000 + i, flow, latencies) for i in range(sessions)))
    wall = time.perf_counter() - t0
    requests = len(latencies)
    ordered = sorted(latencies)
    return {"sessions": sessions, "flow": flow, "requests": requests, "turns": sum(t for t, _ in results),
            "seconds": round(wall, 3), "requests_per_second": round(requests / wall, 1),
            "latency_ms": {"p50": round(1000 * statistics.median(ordered), 2),
                           "p99": round(1000 * ordered[min(int(0.99 * requests), requests - 1)], 2),
                           "max": round(1000 * ordered[-1], 2)},
            "outcomes": {o: sum(1 for _, r in results if r == o) for o in sorted({r for _, r in results})}}


def bench_serve(sessions: int = 200, flow: str = "adaptive", store: str | None = None) -> dict[str, Any]:
    """Start ``itr serve --tcp`` in a child process (SQLite store) and run ``sessions`` dialogues
    at once against it from this process."""
    with tempfile.TemporaryDirectory() as tmp:
        db = store or str(Path(tmp) / "bench.db")
        with running_server("--store", db) as (_, port):
            report = asyncio.run(_run(port, sessions, flow))
        report["store"] = "sqlite" if store is None or not store.startswith("redis") else "redis"
        return report


def large_scene(seed: int, n: int) -> Any:
    """A deterministic scene of ``n`` blocks (up to 10,000) on a square grid, each with a
    shape, a colour and a category, none overlapping: a warehouse shelf seen from the front."""

    rng = random.Random(seed)
    vocab = vocabulary()
    side = max(1, math.ceil(math.sqrt(n)))
    cell = 20
    shapes, colors = list(vocab.shapes)[:3], list(vocab.colors)[:6]
    objects = [SceneObject(id=i, shape=rng.choice(shapes), color=rng.choice(colors),
                           attributes={"category": rng.choice(("box", "tin", "jar", "bag"))},
                           bbox=((i % side) * cell + 2, (i // side) * cell + 2, cell - 4, cell - 4))
               for i in range(n)]
    return Scene(width=side * cell, height=side * cell, objects=objects)


#: Answers that narrow nothing, given at the first question (every object still a candidate)
#: before the dialogue goes on: asking for help, a word not understood (each an answer the
#: server must revive the session for, as any other).
STILL = ("help", "blah", "help", "blah")


def _answers(client: Any, other: Any, scene: Any, target: Any, flow: str, turns: int
             ) -> tuple[float, list[float], list[float]]:
    """One dialogue on ``scene``: :data:`STILL` at the first question, then answers to its end or
    ``turns`` of them: the seconds of its start, of each answer, and of those that narrow
    nothing. With ``other`` (a second server on the same store) the answers alternate between
    the two, so neither has the session's latest version in its cache: each answer is uncached."""
    compact = {"width": scene.width, "height": scene.height, "objects": [  # what a detector sends: under 1 MiB
        {"id": o.id, "bbox": list(o.bbox), "shape": o.shape, "color": o.color, "category": o.category}
        for o in scene.objects]}
    t0 = time.perf_counter()
    reply = client.request("start", scene=compact, flow=flow)
    start = time.perf_counter() - t0
    sid, seconds = reply["session"], list[float]()
    servers = [client] if other is None else [other, client]
    while not reply["finished"] and len(seconds) < len(STILL) + turns:
        text = STILL[len(seconds)] if len(seconds) < len(STILL) else \
            truthful_answer(Prompt.from_dict(reply["prompt"]), target, scene)
        t0 = time.perf_counter()
        reply = servers[len(seconds) % len(servers)].request("answer", session=sid, text=text)
        seconds.append(time.perf_counter() - t0)
    return start, seconds, seconds[:len(STILL)]


def _ms(values: list[float]) -> dict[str, float]:
    ordered = sorted(values)
    return {"answers": len(ordered), "p50": round(1000 * statistics.median(ordered), 1),
            "max": round(1000 * ordered[-1], 1)}


#: Objects of the baseline scene, answered in the same run: what an answer costs on this
#: machine at this moment whatever the scene's size (a shared machine's load moves both).
BASELINE_OBJECTS = 10


def bench_serve_objects(objects: int, dialogues: int = 2, flow: str = "adaptive", turns: int = 8) -> dict[str, Any]:
    """Answer latency on an ``objects``-object scene: cached (the server has the session in
    memory) and uncached (two servers on one SQLite store, answered in turn, so each answer
    revives the session from its stored record), of every answer and (``*_still_ms``) of
    those that narrow nothing (:data:`STILL`, at the first question); and the same on a
    :data:`BASELINE_OBJECTS`-object scene in the same run, on the same servers (dialogues
    to the end, at least as many answers)."""

    if objects < 1:
        raise SceneError(f"the scene to answer on holds at least 1 object, got {objects}")
    report: dict[str, Any] = {"objects": objects, "flow": flow, "dialogues": dialogues,
                              "baseline_objects": BASELINE_OBJECTS}
    with tempfile.TemporaryDirectory() as tmp:
        db = str(Path(tmp) / "bench.db")
        with running_server("--store", db, "--timeout", "600") as (proc_a, port_a), \
                running_server("--store", db, "--timeout", "600") as (proc_b, port_b), \
                Client.connect(port_a, timeout=600) as a, Client.connect(port_b, timeout=600) as b:
            def spent() -> float:
                return _cpu_seconds(proc_a.pid) + _cpu_seconds(proc_b.pid)

            for size, prefix in ((objects, ""), (BASELINE_OBJECTS, "baseline_")):
                starts: list[float] = []
                for mode, other in (("cached", None), ("uncached", b)):
                    seconds: list[float] = []
                    still: list[float] = []
                    before, seed = spent(), 0  # (the start request's CPU counts too: the same in both modes)
                    while seed < dialogues or (prefix and len(seconds) < dialogues * turns and seed < 50):
                        scene = large_scene(seed, size)
                        start, answered, unchanged = _answers(a, other, scene, scene.objects[(seed * 7919) % size],
                                                              flow, turns)
                        starts.append(start)
                        seconds += answered
                        still += unchanged
                        seed += 1
                    report[f"{prefix}{mode}_ms"] = {**_ms(seconds), "server_cpu_per_answer": round(
                        1000 * (spent() - before) / len(seconds), 1)}
                    report[f"{prefix}{mode}_still_ms"] = _ms(still)
                report[f"{prefix}start_ms"] = _ms(starts)
    return report


def _cpu_seconds(pid: int) -> float:
    """A process' CPU time so far (user and system), from /proc: a shared machine's load does not change it."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
