"""``itr bench serve``: many sessions at once over TCP from one client process, each to the end."""

from __future__ import annotations

import asyncio
import json
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

from ..prompts import Prompt
from ..simulate import truthful_answer
from ..testing import random_scene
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
