"""A flow's workload: the attributes it asks about and the figures over them
(:func:`flow_workload`), and the questions it and its policy would ask, found by running them."""

from __future__ import annotations

import statistics

from ..engine import Engine
from ..flow.load import load_flow
from ..flow.spec import FlowSpec
from ..scene import Scene
from ..session import Session
from ..simulate import play
from .asked import flow_attributes
from .categories import Categories
from .outlook import expected_for
from .report import WorkloadReport
from .workload import workload_report

__all__ = ["expected_questions", "flow_attributes", "flow_workload", "mean_expected", "predict_questions"]


def flow_workload(scene: Scene, flow: Engine | FlowSpec | str, *,
                  categories: Categories | None = None) -> WorkloadReport:
    """The workload figures ``flow`` gives ``scene`` (what ``itr tui`` and ``itr workload --dialog``
    show): V, E, C, W and category per object over the attributes the flow asks about here
    (:func:`flow_attributes`), and the scene's clutter. ``flow``: an :class:`Engine` (its
    categories unless ``categories`` is given), a loaded :class:`FlowSpec`, or a flow file's path
    or packaged name (``"kitchen"``); ``categories``: default the thesis'."""
    spec = flow.flow.spec if isinstance(flow, Engine) else flow if isinstance(flow, FlowSpec) else load_flow(flow)
    if categories is None and isinstance(flow, Engine):
        categories = flow.categories
    return workload_report(scene, flow_attributes(spec, scene), categories=categories)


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
