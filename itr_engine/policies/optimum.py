"""The exact optimum for a question repertoire, by dynamic programming over candidate subsets.

Repertoire: an open question about each attribute (by default every one the objects carry:
shape and colour for the thesis' blocks, category and colour for a kitchen), and every yes/no
cut between distinct centroid coordinates along x or along y. The cost of a set is the expected number
of questions (uniform target) until one candidate is left; it is the minimum over questions
that split the set of 1 + the size-weighted cost of the parts.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cache

from ..scene import SceneObject
from .base import DEFAULT_ORDER, Inquiry, asked_attributes, cuts, partition

__all__ = ["optimal_questions"]


def optimal_questions(objects: Sequence[SceneObject], attributes: Sequence[str] | None = None) -> dict[int, int]:
    """Questions the optimal decision tree asks for each object as the target (mean = optimum)."""
    by_id = {o.id: o for o in objects}
    asks = [Inquiry(a) for a in (asked_attributes(objects, DEFAULT_ORDER) if attributes is None else attributes)]

    def split(ids: frozenset[int]) -> list[list[frozenset[int]]]:
        cands = [by_id[i] for i in sorted(ids)]
        out = []
        seen = set()
        qs = [*asks, *cuts(cands, "x"), *cuts(cands, "y")]
        for q in qs:
            parts = tuple(sorted((frozenset(g) for g in partition(q, cands).values()), key=sorted))
            if len(parts) < 2 or parts in seen:
                continue
            seen.add(parts)
            out.append(list(parts))
        return out

    @cache
    def cost(ids: frozenset[int]) -> tuple[float, tuple[frozenset[int], ...]]:
        if len(ids) <= 1:
            return 0.0, ()
        best: tuple[float, tuple[frozenset[int], ...]] = (float("inf"), ())
        for parts in split(ids):
            c = 1.0 + sum(len(p) * cost(p)[0] for p in parts) / len(ids)
            if c < best[0] - 1e-12:
                best = (c, tuple(parts))
        return best

    depth: dict[int, int] = {}

    def walk(ids: frozenset[int], d: int) -> None:
        if len(ids) <= 1:
            for i in ids:
                depth[i] = d
            return
        _, parts = cost(ids)
        if not parts:  # indistinguishable objects: no question splits them
            for i in ids:
                depth[i] = d
            return
        for p in parts:
            walk(p, d + 1)

    walk(frozenset(by_id), 0)
    return depth
