"""The host API: events, threads, asyncio."""

from __future__ import annotations

import asyncio
import threading

import pytest

from itr_engine import AnswerError, AsyncSession, Engine, Scene, SessionError
from itr_engine.simulate import truthful_answer
from itr_engine.testing import random_scene

from .helpers import SCENES


def test_events_prompt_candidates_result_and_error() -> None:
    engine = Engine.default()
    s = engine.start(Scene.load(SCENES / "figure6.json"))
    seen: dict[str, list[object]] = {"prompt": [], "candidates": [], "result": [], "error": []}
    for name, got in seen.items():
        s.on(name, got.append)
    s.answer("square")
    s.answer("nonsense words")  # a reprompt: a prompt, no candidate change
    for text in ("purple", "yes", "yes"):
        s.answer(text)
    assert len(seen["prompt"]) == 5
    assert seen["candidates"] == [[0, 1, 2, 3], [0, 1], [0]]
    assert len(seen["result"]) == 1
    with pytest.raises(AnswerError):
        s.answer("again")
    assert len(seen["error"]) == 1 and isinstance(seen["error"][0], AnswerError)
    with pytest.raises(SessionError, match="unknown event"):
        s.on("nope", print)


def test_many_sessions_from_many_threads() -> None:
    engine = Engine.from_yaml("adaptive")
    scenes = [random_scene(s, 3 + s % 10) for s in range(20)]
    failures: list[str] = []

    def worker(k: int) -> None:
        for i in range(25):
            scene = scenes[(k * 25 + i) % len(scenes)]
            target = scene.objects[i % len(scene.objects)]
            s = engine.start(scene)
            while not s.finished:
                s.answer(truthful_answer(s.prompt, target, scene))
            if s.result is None or s.result.object is None or s.result.object.id != target.id:
                failures.append(f"{k}/{i}")

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert failures == []
    assert engine.flow.live_sessions == 0


async def test_asyncio_sessions_run_together() -> None:
    engine = Engine.from_yaml("adaptive")
    scene = random_scene(3, 9)

    async def one(target_index: int) -> int:
        s = await AsyncSession.start(engine, scene)
        assert isinstance(s, AsyncSession)
        target = scene.objects[target_index]
        while not s.finished:
            await s.answer(truthful_answer(s.prompt, target, scene))
        assert s.result is not None and s.result.object is not None
        return s.result.object.id

    found = await asyncio.gather(*(one(i) for i in range(len(scene.objects))))
    assert found == scene.ids
