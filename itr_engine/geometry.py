"""Boxes and regions in image pixels: one type for both, and the few operations on them."""

from __future__ import annotations

from collections.abc import Sequence

__all__ = ["Region", "halves", "inside", "region_of"]

#: ``(x0, y0, x1, y1)`` in image pixels, x to the right, y down; a point is inside when
#: ``x0 <= x < x1`` and ``y0 <= y < y1``.
Region = tuple[float, float, float, float]


def region_of(values: Sequence[float]) -> Region:
    """Four numbers as a region (e.g. from JSON); a ValueError when there are not four."""
    if len(values) != 4:
        raise ValueError(f"a region is four numbers (x0, y0, x1, y1), got {len(values)}")
    return (float(values[0]), float(values[1]), float(values[2]), float(values[3]))


def halves(region: Region, axis: str) -> tuple[Region, Region]:
    """(first, second) halves of ``region``: left/right for x, top/bottom for y."""
    x0, y0, x1, y1 = region
    if axis == "x":
        mid = (x0 + x1) / 2
        return (x0, y0, mid, y1), (mid, y0, x1, y1)
    mid = (y0 + y1) / 2
    return (x0, y0, x1, mid), (x0, mid, x1, y1)


def inside(point: tuple[float, float], region: Region) -> bool:
    x, y = point
    return region[0] <= x < region[2] and region[1] <= y < region[3]
