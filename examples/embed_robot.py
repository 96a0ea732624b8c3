"""A robot stack embedding itr_engine: perceive, tell the person the workload, ask, fetch.

The robot side (camera frame, picking the object up) is simulated; everything else is the
real engine. It shows the host API: events, a prior over objects, several sessions at once
from threads, the asyncio variant, and a snapshot carried over a restart.
Run: python examples/embed_robot.py
"""

from __future__ import annotations

import asyncio
import tempfile
import threading
from pathlib import Path

import cv2

from itr_engine import AsyncSession, Engine, Scene, Session, describe
from itr_engine.metrics import predict_questions, scene_workload
from itr_engine.perception import generate_scene
from itr_engine.simulate import truthful_answer


def camera_frame(folder: Path) -> Path:
    """Stands in for the robot's camera: a photo-like scene of blocks on a table."""
    path = folder / "frame.jpg"
    cv2.imwrite(str(path), generate_scene(42, n=7).image)
    return path


def person_wants(scene: Scene) -> int:
    """Stands in for the person: they want the last object the robot sees."""
    return scene.objects[-1].id


def main() -> None:
    engine = Engine.from_yaml("adaptive")
    with tempfile.TemporaryDirectory() as tmp:
        scene = engine.perceive(camera_frame(Path(tmp)))
    print(f"robot: I see {len(scene.objects)} objects.")

    # before asking anything, say how hard each one is to single out
    workload = {o["id"]: o for o in scene_workload(scene)["objects"]}
    asks = predict_questions(engine, scene)
    for obj in scene.objects:
        cat = workload[obj.id]["category"]
        print(f"  {describe(obj, scene)}: W {workload[obj.id]['W']:.2f} ({cat['words']}), "
              f"about {asks[obj.id]} questions")

    target = scene.by_id(person_wants(scene))
    fetched_before = {target.id: 3.0}  # the host knows this person often fetches it
    def watch(s: Session) -> Session:  # events: the robot reacts without polling
        s.on("candidates", lambda ids: print(f"  (candidates now {ids})"))
        s.on("result", lambda r: print(f"robot: fetching {describe(r.object, scene)}" if r.object else
                                       "robot: I could not find it."))
        return s

    session = watch(engine.start(scene, prior=fetched_before))
    while not session.finished:
        print("robot:", session.prompt.text)
        reply = truthful_answer(session.prompt, target, scene)
        print("person:", reply)
        session.answer(reply)
        if session.prompt.kind != "say" and not session.finished:
            snapshot = session.to_dict()  # e.g. the robot software restarts here
            session = watch(engine.resume(snapshot))  # listeners belong to the process, not the snapshot
    assert session.result is not None
    print(f"result: {session.result.outcome} after {session.result.questions} questions")

    # many people at once: sessions of one engine are safe from several threads
    results: list[str] = []

    def one(seed: int) -> None:
        s = engine.start(scene)
        wanted = scene.objects[seed % len(scene.objects)]
        while not s.finished:
            s.answer(truthful_answer(s.prompt, wanted, scene))
        results.append(s.result.outcome if s.result else "?")

    threads = [threading.Thread(target=one, args=(i,)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    print(f"8 sessions from 8 threads: {results.count('identified')} identified")

    async def with_asyncio() -> str:
        s = await AsyncSession.start(engine, scene)
        while not s.finished:
            await s.answer(truthful_answer(s.prompt, target, scene))
        return s.result.outcome if s.result else "?"

    print("asyncio session:", asyncio.run(with_asyncio()))


if __name__ == "__main__":
    main()
