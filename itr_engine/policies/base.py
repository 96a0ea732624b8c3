"""Inquiries a policy can choose, what each answer keeps, and the policy interface."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from ..attributes import UNKNOWN
from ..scene import SceneObject
from ..vocabulary import vocabulary

__all__ = [
    "ANY_ATTRIBUTE",
    "ATTRIBUTES",
    "DEFAULT_ORDER",
    "LOCATION",
    "Inquiry",
    "Policy",
    "asked_attributes",
    "cuts",
    "entropy",
    "information",
    "median_cut",
    "partition",
]

#: The thesis' attributes (its flow asks these, in this order).
ATTRIBUTES = ("shape", "color")
#: The yes/no location cut.
LOCATION = "location"
#: In a flow's ``order``: every attribute the candidates carry (in the vocabulary's order).
ANY_ATTRIBUTE = "attributes"
DEFAULT_ORDER = (ANY_ATTRIBUTE, LOCATION)
_SIDES = {"x": ("left", "right"), "y": ("top", "bottom")}


@dataclass(frozen=True)
class Inquiry:
    """One question: an open question about the attribute ``kind`` (``category``, ``color``,
    ...), or a yes/no ``location`` cut.

    A cut asks whether the object is one of ``members`` (the candidates on ``side`` of
    ``threshold`` along ``axis``); the rest are on the other side.
    """

    kind: str
    axis: str = ""
    threshold: float = 0.0
    side: str = ""
    members: tuple[int, ...] = ()

    @property
    def key(self) -> str:
        return self.kind if self.kind != LOCATION else f"{self.axis}<{self.threshold:g}"


def asked_attributes(candidates: Sequence[SceneObject], order: Sequence[str]) -> list[str]:
    """The attributes ``order`` names, in its order; ``attributes`` there stands for every
    attribute some candidate carries (a known value), in the vocabulary's order."""
    out: list[str] = []
    for entry in order:
        if entry == ANY_ATTRIBUTE:
            carried = {a for o in candidates for a, v in o.attributes.items() if v != UNKNOWN}
            out += sorted(carried - set(order) - set(out), key=vocabulary().rank)
        elif entry != LOCATION and entry not in out:
            out.append(entry)
    return out


def partition(inquiry: Inquiry, candidates: Sequence[SceneObject]) -> dict[str, list[int]]:
    """The candidates each possible answer would keep (answers with none are left out)."""
    groups: dict[str, list[int]] = {}
    if inquiry.kind != LOCATION:
        for o in candidates:
            groups.setdefault(o.attribute(inquiry.kind), []).append(o.id)
        return groups
    inside = set(inquiry.members)
    yes = [o.id for o in candidates if o.id in inside]
    no = [o.id for o in candidates if o.id not in inside]
    return {k: v for k, v in (("yes", yes), ("no", no)) if v}


def entropy(groups: Mapping[str, Sequence[int]], weight: Mapping[int, float]) -> float:
    """Expected information (bits) of an answer that picks one of ``groups``, objects weighted."""
    total = sum(weight[i] for g in groups.values() for i in g)
    if total <= 0:
        return 0.0
    h = 0.0
    for g in groups.values():
        p = sum(weight[i] for i in g) / total
        if p > 0:
            h -= p * math.log2(p)
    return h


def information(inquiry: Inquiry, candidates: Sequence[SceneObject], weight: Mapping[int, float],
                groups: Mapping[str, Sequence[int]] | None = None) -> float:
    """Expected information (bits) of ``inquiry``'s answer about which candidate is meant: the
    entropy over the candidates less what is expected to remain after the answer. Perception's
    alternatives count: an object seen as brown that may be white (0.4) would stay, less
    likely, after "white" too. With no alternatives this is :func:`entropy` of the partition
    (``groups``, if the caller has made it already)."""
    if inquiry.kind == LOCATION or not any(o.alternatives and inquiry.kind in o.alternatives for o in candidates):
        return entropy(partition(inquiry, candidates) if groups is None else groups, weight)
    total = sum(weight[o.id] for o in candidates)
    if total <= 0:
        return 0.0
    values = {v for o in candidates for v in (o.attribute(inquiry.kind), *o.alternatives.get(inquiry.kind, {}))}
    before = _spread([weight[o.id] for o in candidates])
    after = 0.0
    for v in values:
        joint = [weight[o.id] * o.chance(inquiry.kind, v) for o in candidates]
        p = sum(joint) / total
        if p > 0:
            after += p * _spread(joint)
    return before - after


def _spread(weights: Sequence[float]) -> float:
    """Entropy (bits) of weights taken as a distribution."""
    total = sum(weights)
    return -sum(w / total * math.log2(w / total) for w in weights if w > 0) if total > 0 else 0.0


def _cut(axis: str, ordered: Sequence[SceneObject], k: int) -> Inquiry:
    coord = 0 if axis == "x" else 1
    lo, hi = ordered[k - 1].center[coord], ordered[k].center[coord]
    members = tuple(sorted(o.id for o in ordered[:k]))
    return Inquiry(LOCATION, axis, (lo + hi) / 2, _SIDES[axis][0], members)


def cuts(candidates: Sequence[SceneObject], axis: str) -> list[Inquiry]:
    """Every yes/no cut of the candidates along ``axis`` (between distinct centroid coordinates)."""
    coord = 0 if axis == "x" else 1
    ordered = sorted(candidates, key=lambda o: (o.center[coord], o.id))
    return [_cut(axis, ordered, k) for k in range(1, len(ordered))
            if ordered[k - 1].center[coord] < ordered[k].center[coord]]


def median_cut(candidates: Sequence[SceneObject], axis: str) -> Inquiry | None:
    """The cut along ``axis`` nearest the median of the centroids, or ``None`` if they all line up
    (the one of :func:`cuts` with the most even split, the lower threshold first; only that
    cut is made, so this is linear in the candidates after one sort)."""
    coord = 0 if axis == "x" else 1
    ordered = sorted(candidates, key=lambda o: (o.center[coord], o.id))
    n = len(ordered)
    at = [o.center[coord] for o in ordered]
    options = [k for k in range(1, n) if at[k - 1] < at[k]]
    if not options:
        return None
    return _cut(axis, ordered, min(options, key=lambda k: (abs(2 * k - n), (at[k - 1] + at[k]) / 2)))


@runtime_checkable
class Policy(Protocol):
    """A question policy, registered in the ``itr_engine.policies`` entry-point group.

    ``choose`` picks the next inquiry for the candidates still possible, or ``None`` when
    nothing is left to ask. ``prior`` weighs the objects (uniform when ``None``); ``asked``
    holds the keys of the inquiries already answered since the candidates were last reset;
    ``order`` is the flow's inquiry order (the ``fixed`` policy follows it): attribute names
    and ``location``; a session has replaced the flow's ``attributes`` by the attributes the
    candidates carry (:func:`asked_attributes`), so a policy sees names only.
    """

    name: str

    def choose(self, candidates: Sequence[SceneObject], *, prior: Mapping[int, float] | None = None,
               asked: Sequence[str] = (), order: Sequence[str] = DEFAULT_ORDER
               ) -> Inquiry | None: ...
