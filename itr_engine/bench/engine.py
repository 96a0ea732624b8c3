"""``itr bench engine``: memory per live session and time per turn."""

from __future__ import annotations

import gc
import statistics
import time
import tracemalloc
from typing import Any

from ..engine import Engine
from ..scene import Scene, SceneObject
from ..simulate import truthful_answer
from ..testing import random_scene

__all__ = ["bench_engine"]


def bench_engine(flow: str = "thesis", sessions: int = 10_000, seed: int = 7) -> dict[str, Any]:
    """Memory per live session and time per turn, ``sessions`` live at once on one loaded flow."""
    engine = Engine.from_yaml(flow)
    scenes = [random_scene(seed + i, 3 + i % 10) for i in range(50)]
    gc.collect()
    tracemalloc.start()
    before = tracemalloc.take_snapshot()
    live = [engine.start(scenes[i % len(scenes)]) for i in range(sessions)]
    gc.collect()
    after = tracemalloc.take_snapshot()
    tracemalloc.stop()
    grown = sum(stat.size_diff for stat in after.compare_to(before, "filename"))
    per_session = grown / sessions
    live_count = engine.flow.live_sessions
    targets = [rng_target(s.scene, i) for i, s in enumerate(live)]
    turns = 0
    start_all = time.perf_counter()
    samples: list[float] = []
    pending = list(range(sessions))
    while pending:
        still = []
        for i in pending:
            s = live[i]
            answer = truthful_answer(s.prompt, targets[i], s.scene)
            t0 = time.perf_counter()
            s.answer(answer)
            samples.append(time.perf_counter() - t0)
            turns += 1
            if not s.finished:
                still.append(i)
        pending = still
    total = time.perf_counter() - start_all
    outcomes: dict[str, int] = {}
    for s in live:
        assert s.result is not None
        outcomes[s.result.outcome] = outcomes.get(s.result.outcome, 0) + 1
    samples.sort()
    return {
        "flow": engine.name, "sessions": sessions, "live_sessions": live_count,
        "bytes_per_session": round(per_session), "turns": turns,
        "us_per_turn_mean": round(1e6 * statistics.fmean(samples), 1),
        "us_per_turn_p50": round(1e6 * samples[len(samples) // 2], 1),
        "us_per_turn_p99": round(1e6 * samples[int(len(samples) * 0.99)], 1),
        "turns_per_second": round(turns / total), "outcomes": outcomes,
        "machine_after": engine.flow.live_sessions,
    }


def rng_target(scene: Scene, i: int) -> SceneObject:
    return scene.objects[i % len(scene.objects)]
