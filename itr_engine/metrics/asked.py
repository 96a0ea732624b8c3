"""The attributes a flow asks about: what the workload's V is computed over."""

from __future__ import annotations

from ..flow.spec import FlowSpec
from ..inquiry.attribute import AttributeKind
from ..inquiry.best import BestOptions
from ..inquiry.registry import find
from ..policies.base import asked_attributes
from ..scene import Scene
from .workload import THESIS_ATTRIBUTES

__all__ = ["flow_attributes"]


def flow_attributes(flow: FlowSpec, scene: Scene) -> tuple[str, ...]:
    """The attributes ``flow`` may ask about in ``scene``: its attribute states', and what its
    ``best`` states' policies may choose among (the attributes the objects carry). The thesis'
    shape and colour when it asks none. The workload's V is computed over these."""
    out: list[str] = []
    for state in flow.states.values():
        kind, best = find(state.kind), state.own(BestOptions)
        names = [kind.attribute] if isinstance(kind, AttributeKind) else \
            asked_attributes(scene.objects, best.order) if best.prompts else []
        out += [a for a in names if a not in out]
    return tuple(out) or THESIS_ATTRIBUTES
