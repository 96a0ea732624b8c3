"""A flow's workload: the attributes it asks about and the figures over them
(:func:`flow_workload`), and the questions it and its policy would ask, found by running them."""

from __future__ import annotations

import statistics

from ..engine import Engine
from ..flow.load import load_flow
from ..flow.spec import FlowSpec
from ..inquiry.attribute import AttributeKind
from ..inquiry.registry import find
from ..policies.base import asked_attributes
from ..scene import Scene
from ..session import Session
from ..simulate import play
from .report import THESIS_ATTRIBUTES, WorkloadReport
from .workload import workload_report

__all__ = ["expected_questions", "flow_attributes", "flow_workload", "mean_expected", "predict_questions"]


def flow_attributes(flow: FlowSpec, scene: Scene) -> tuple[str, ...]:
    """The attributes ``flow`` may ask about in ``scene``: its attribute states', and what its
    ``best`` states' policies may choose among (the attributes the objects carry). The thesis'
    shape and colour when it asks none. The workload's V is computed over these."""
    out: list[str] = []
    for state in flow.states.values():
        kind = find(state.kind)
        names = [kind.attribute] if isinstance(kind, AttributeKind) else \
            asked_attributes(scene.objects, state.order) if state.prompts else []
        out += [a for a in names if a not in out]
    return tuple(out) or THESIS_ATTRIBUTES


def flow_workload(scene: Scene, flow: Engine | FlowSpec | str) -> WorkloadReport:
    """The workload figures ``flow`` gives ``scene`` (what ``itr tui`` and ``itr workload --dialog``
    show): V, E, C, W and category per object over the attributes the flow asks about here
    (:func:`flow_attributes`), and the scene's clutter. ``flow``: an :class:`Engine`, a loaded
    :class:`FlowSpec`, or a flow file's path or packaged name (``"kitchen"``)."""
    spec = flow.flow.spec if isinstance(flow, Engine) else flow if isinstance(flow, FlowSpec) else load_flow(flow)
    return workload_report(scene, flow_attributes(spec, scene))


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
