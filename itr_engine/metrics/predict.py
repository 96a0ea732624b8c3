"""Predicted workload: the questions a flow and its policy would ask, found by running them."""

from __future__ import annotations

import statistics

from ..engine import Engine
from ..scene import Scene
from ..session import Session
from ..simulate import play
from .asked import flow_attributes
from .outlook import expected_for

__all__ = ["expected_questions", "flow_attributes", "mean_expected", "predict_questions"]


def predict_questions(engine: Engine, scene: Scene, *, prior: dict[int, float] | None = None) -> dict[int, int]:
    """For every object as the target, the questions of a whole dialogue with truthful answers
    (run through a real session, so the flow's order, numbered choice and limits all count).
    An object the dialogue does not find counts the flow's ``max_questions``, as the thesis
    counts one (a simulated person gives up on a flow that would loop for ever)."""
    out = {}
    for target in scene.objects:
        with engine.lock:  # not engine.start: a flow's announcement would play every object's dialogue again
            session = Session(engine, scene, prior=prior)
        try:
            result = play(session, target)
            out[target.id] = result.questions if result.outcome == "identified" else engine.flow.spec.max_questions
        finally:
            session.close()
    return out


def expected_questions(engine: Engine, session: Session) -> dict[int, int]:
    """For each candidate still possible, the questions still to come if it is the one meant
    (the session is copied through its snapshot; the real one is left as it is)."""
    with engine.lock:
        return expected_for(engine, session)


def mean_expected(engine: Engine, session: Session) -> float:
    """The mean of :func:`expected_questions` (0 when nothing is left to ask)."""
    values = expected_questions(engine, session)
    return statistics.mean(values.values()) if values else 0.0
