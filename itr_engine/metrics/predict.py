"""Predicted workload: the questions a flow and its policy would ask, found by running them."""

from __future__ import annotations

import statistics

from ..engine import Engine
from ..scene import Scene
from ..session import Session
from ..simulate import truthful_answer

__all__ = ["expected_questions", "mean_expected", "predict_questions"]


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


def expected_questions(engine: Engine, session: Session) -> dict[int, int]:
    """For each candidate still possible, the questions still to come if it is the one meant
    (the session is copied through its snapshot; the real one is left as it is)."""
    if session.finished:
        return {}
    snapshot = session.to_dict()
    out = {}
    for cid in session.prompt.candidates:
        copy = engine.resume(snapshot)
        target = copy.scene.by_id(cid)
        asked_before = copy.questions
        try:
            while not copy.finished:
                copy.answer(truthful_answer(copy.prompt, target, copy.scene))
        finally:
            copy.close()
        assert copy.result is not None
        out[cid] = copy.result.questions - asked_before
    return out


def mean_expected(engine: Engine, session: Session) -> float:
    """The mean of :func:`expected_questions` (0 when nothing is left to ask)."""
    values = expected_questions(engine, session)
    return statistics.mean(values.values()) if values else 0.0
