"""Shape from contour geometry, rotation invariant: how well each ideal shape fills the blob.

For a blob of area A: fill of its minimum-area rectangle, of its minimum enclosing circle,
of its minimum enclosing triangle. An ideal shape fills its own enclosure (1.0) and clearly
less of the others (a circle fills pi/4 of its rectangle, a square 2/pi of its circle, a
triangle at most 1/2 of its rectangle), so the best fill names the shape; below ``MIN_FILL``
the blob is ``unknown``. Square or rectangle is decided by the rectangle's side ratio.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

__all__ = ["HULL_MARGIN", "MIN_FILL", "SQUARE_RATIO", "ShapeFit", "fit_shape", "shape_alternatives"]

MIN_FILL = 0.84
HULL_MARGIN = 0.06
SQUARE_RATIO = 1.3  # long/short side at or below: a square
HULL_RECT_FILL = 0.78  # a hull filling its minimum-area rectangle this well is a (ragged) rectangle ...
HULL_RECT_LEAD = 0.04  # ... if it fills the rectangle this much better than a circle or triangle


@dataclass(frozen=True)
class ShapeFit:
    shape: str
    fill: float  # how well the named shape fits (0-1)
    aspect: float  # long/short side of the minimum-area rectangle


ASPECT_DOUBT = 0.06  # how sharply a side ratio near SQUARE_RATIO goes from square to rectangle


def shape_alternatives(fit: ShapeFit) -> dict[str, float]:
    """Square or rectangle, when the side ratio is near the line between them (a brick seen a
    little from the side): both with their chances, else nothing (``{}``: sure)."""
    if fit.shape not in ("square", "rectangle"):
        return {}
    # (clamped: a degenerate blob's side ratio may be any size, a fuzzed frame's found one 1e6)
    square = 1.0 / (1.0 + math.exp(min(max((fit.aspect - SQUARE_RATIO) / ASPECT_DOUBT, -50.0), 50.0)))
    if min(square, 1.0 - square) < 0.1:
        return {}
    chances = {"square": math.floor(square * 1000) / 1000, "rectangle": math.floor((1 - square) * 1000) / 1000}
    return dict(sorted(chances.items(), key=lambda kv: -kv[1]))


def fit_shape(contour: np.ndarray) -> ShapeFit:
    """Name the shape of one contour (as ``cv2.findContours`` gives it).

    A ragged outline (texture, studs, soft shadow along an edge) that fits nothing is tried
    again by its convex hull, with a stricter bar (``MIN_FILL + HULL_MARGIN``).
    """
    fit = _fit(contour, MIN_FILL)
    if fit.shape != "unknown":
        return fit
    hull = _fit(cv2.convexHull(contour), MIN_FILL + HULL_MARGIN)
    if hull.shape != "unknown":
        return hull
    # a brick seen from above, its outline ragged with studs and its sides: the minimum-area
    # rectangle of its hull, if the hull fills it nearly as a rectangle does and clearly more
    # than a circle or a triangle would
    # (its fill stays the outline's own: how well a shape fits the blob as it is)
    boxy = _fit(cv2.convexHull(contour), HULL_RECT_FILL, only=("rectangle",))
    return ShapeFit(boxy.shape, fit.fill, boxy.aspect) if boxy.shape != "unknown" else fit


def _fit(contour: np.ndarray, least: float, only: tuple[str, ...] = ()) -> ShapeFit:
    area = float(cv2.contourArea(contour))
    if area <= 4 or len(contour) < 3:
        return ShapeFit("unknown", 0.0, 1.0)
    (_, _), (rw, rh), _ = cv2.minAreaRect(contour)
    aspect = max(rw, rh) / max(min(rw, rh), 1e-6)
    (_, _), radius = cv2.minEnclosingCircle(contour)
    tri_area, _ = cv2.minEnclosingTriangle(contour.astype(np.float32))
    fills = {
        "rectangle": area / max(rw * rh, 1e-6),
        "circle": area / max(math.pi * radius * radius, 1e-6),
        "triangle": area / max(float(tri_area), 1e-6),
    }
    best = max(fills, key=lambda k: fills[k])
    if only and (best not in only or fills[best] - max(v for k, v in fills.items() if k != best) < HULL_RECT_LEAD):
        return ShapeFit("unknown", min(fills[best], 1.0), aspect)
    fill = min(fills[best], 1.0)
    if fill < least:
        return ShapeFit("unknown", fill, aspect)
    if best == "rectangle" and aspect <= SQUARE_RATIO:
        best = "square"
    return ShapeFit(best, fill, aspect)
