"""Predicted workload: the questions a flow and its policy would ask, found by running them."""

from __future__ import annotations

import statistics

from ..engine import Engine
from ..scene import Scene
from ..session import Session
from ..simulate import play

__all__ = ["expected_questions", "mean_expected", "predict_questions"]


def predict_questions(engine: Engine, scene: Scene, *, prior: dict[int, float] | None = None) -> dict[int, int]:
    """For every object as the target, the questions of a whole dialogue with truthful answers
    (run through a real session, so the flow's order, numbered choice and limits all count).
    An object the dialogue does not find counts the flow's ``max_questions``, as the thesis
    counts one (a simulated person gives up on a flow that would loop for ever)."""
    out = {}
    for target in scene.objects:
        session = engine.start(scene, prior=prior)
        try:
            result = play(session, target)
            out[target.id] = result.questions if result.outcome == "identified" else engine.flow.spec.max_questions
        finally:
            session.close()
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
        asked_before = copy.questions
        try:
            out[cid] = play(copy, copy.scene.by_id(cid)).questions - asked_before
        finally:
            copy.close()
    return out


def mean_expected(engine: Engine, session: Session) -> float:
    """The mean of :func:`expected_questions` (0 when nothing is left to ask)."""
    values = expected_questions(engine, session)
    return statistics.mean(values.values()) if values else 0.0
