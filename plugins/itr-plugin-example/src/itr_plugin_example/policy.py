"""A question policy that asks colour first (some people see colour before shape)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from itr_engine import SceneObject
from itr_engine.policies import InformationGainPolicy, Inquiry, partition

__all__ = ["ColorFirstPolicy"]


class ColorFirstPolicy:
    """Colour, then shape, then whatever tells most; never a question that changes nothing."""

    name = "color_first"

    def __init__(self) -> None:
        self._fallback = InformationGainPolicy()

    def choose(self, candidates: Sequence[SceneObject], *, prior: Mapping[int, float] | None = None,
               asked: Sequence[str] = (), order: Sequence[str] = ("shape", "color", "location")) -> Inquiry | None:
        if len(candidates) <= 1:
            return None
        for kind in ("color", "shape"):
            if kind in order and kind not in asked and len(partition(Inquiry(kind), candidates)) > 1:
                return Inquiry(kind)
        return self._fallback.choose(candidates, prior=prior, asked=(*asked, "shape", "color"), order=order)
