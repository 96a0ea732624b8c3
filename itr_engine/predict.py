"""Predicted workload: the questions a flow and its policy would ask for each object, exactly."""

from __future__ import annotations

from .engine import Engine
from .scene import Scene
from .simulate import truthful_answer

__all__ = ["predict_questions"]


def predict_questions(engine: Engine, scene: Scene, *, prior: dict[int, float] | None = None) -> dict[int, int]:
    """For every object as the target, the questions of a whole dialogue with truthful answers
    (run through a real session, so the flow's order, numbered choice and limits all count)."""
    out = {}
    for target in scene.objects:
        session = engine.start(scene, prior=prior)
        try:
            while not session.finished:
                session.answer(truthful_answer(session.prompt, target, scene))
        finally:
            session.close()
        assert session.result is not None
        out[target.id] = session.result.questions
    return out
