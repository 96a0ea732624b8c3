"""``size`` from the objects' areas: small, medium or large, as a person would say it.

An object is sized among the objects of its category when there are at least two of them
("the big plate"), else among all the objects of the scene ("the big one"). Within that
group, by log-area between the smallest and the largest: the lowest third is ``small``, the
highest ``large``, the rest ``medium``; a group whose largest is less than ``ALIKE`` times
its smallest is all ``medium`` (no one would call one of them big).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

__all__ = ["ALIKE", "size_words"]

ALIKE = 1.3


def _group_words(areas: Sequence[float]) -> list[str]:
    lo, hi = min(areas), max(areas)
    if lo <= 0 or hi < ALIKE * lo:
        return ["medium"] * len(areas)
    span = math.log(hi) - math.log(lo)
    out = []
    for a in areas:
        t = (math.log(a) - math.log(lo)) / span
        out.append("small" if t < 1 / 3 else "large" if t > 2 / 3 else "medium")
    return out


def size_words(objects: Sequence[tuple[str, float]]) -> list[str]:
    """The size word of each (category, area), in order."""
    by_category: dict[str, list[int]] = {}
    for i, (category, _) in enumerate(objects):
        by_category.setdefault(category, []).append(i)
    out = [""] * len(objects)
    alone = [i for ids in by_category.values() if len(ids) < 2 for i in ids]
    groups = [ids for ids in by_category.values() if len(ids) >= 2] + ([alone] if alone else [])
    everyone = list(range(len(objects)))
    for ids in groups:
        pool = ids if ids is not alone else everyone
        words = _group_words([objects[i][1] for i in pool])
        members = set(ids)
        for i, word in zip(pool, words, strict=True):
            if i in members:
                out[i] = word
    return out
