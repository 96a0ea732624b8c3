"""The built-in policies: ``fixed`` (the flow's order, as the thesis) and ``information_gain``."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from ..scene import SceneObject
from .base import DEFAULT_ORDER, LOCATION, Inquiry, asked_attributes, information, median_cut, partition

__all__ = ["FixedPolicy", "InformationGainPolicy"]


def _weights(candidates: Sequence[SceneObject], prior: Mapping[int, float] | None) -> dict[int, float]:
    if prior is None:
        return {o.id: 1.0 for o in candidates}
    return {o.id: max(float(prior.get(o.id, 0.0)), 0.0) or 1e-9 for o in candidates}


class FixedPolicy:
    """The thesis' way: each attribute of ``order`` once (shape, colour), then location cuts at
    the median, alternating x and y, whatever their answers can change."""

    name = "fixed"

    def choose(self, candidates: Sequence[SceneObject], *, prior: Mapping[int, float] | None = None,
               asked: Sequence[str] = (), order: Sequence[str] = DEFAULT_ORDER
               ) -> Inquiry | None:
        if len(candidates) <= 1:
            return None
        for kind in asked_attributes(candidates, order):
            if kind not in asked:
                return Inquiry(kind)
        if LOCATION not in order:
            return None
        n_cuts = sum(1 for a in asked if "<" in a)
        for axis in (("x", "y") if n_cuts % 2 == 0 else ("y", "x")):
            cut = median_cut(candidates, axis)
            if cut is not None:
                return cut
        return None


class InformationGainPolicy:
    """The inquiry whose answer is expected to tell the most (entropy of the split it makes;
    with perception's alternatives, the information expected, :func:`~.base.information`),
    over the attributes of ``order`` (every one the candidates carry, by default) and a median
    cut on each axis. A question whose every answer would
    leave the candidates as they are carries no information and is never asked."""

    name = "information_gain"

    def choose(self, candidates: Sequence[SceneObject], *, prior: Mapping[int, float] | None = None,
               asked: Sequence[str] = (), order: Sequence[str] = DEFAULT_ORDER
               ) -> Inquiry | None:
        if len(candidates) <= 1:
            return None
        weight = _weights(candidates, prior)
        options = [Inquiry(k) for k in asked_attributes(candidates, order) if k not in asked]
        if LOCATION in order:
            options += [c for c in (median_cut(candidates, "x"), median_cut(candidates, "y")) if c is not None]
        best: Inquiry | None = None
        best_h = 1e-9
        for rank, q in enumerate(options):
            groups = partition(q, candidates)
            if len(groups) < 2:
                continue
            h = information(q, candidates, weight, groups) - rank * 1e-9  # ties go to the earlier (simpler) question
            if h > best_h:
                best, best_h = q, h
        return best
