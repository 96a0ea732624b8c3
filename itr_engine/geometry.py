"""Boxes and regions in image pixels: one type for both, and the few operations on them."""

from __future__ import annotations

__all__ = ["CONTACT_PX", "Region", "alpha_for", "halves", "inside"]

#: Objects this close (in pixels) touch.
CONTACT_PX = 3

#: ``(x0, y0, x1, y1)`` in image pixels, x to the right, y down; a point is inside when
#: ``x0 <= x < x1`` and ``y0 <= y < y1``.
Region = tuple[float, float, float, float]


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


def alpha_for(contacts: int, *, separable: bool = True) -> int:
    """The thesis' α for an object with ``contacts`` contacts (other objects, plus one for the border)."""
    if not separable or contacts > 1:
        return 4
    return 1 if contacts == 1 else 0
