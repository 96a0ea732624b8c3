"""Shape from contour geometry, rotation invariant: how well each ideal shape fills the blob.

For a blob of area A: fill of its minimum-area rectangle, of its minimum enclosing circle,
of its minimum enclosing triangle. An ideal shape fills its own enclosure (1.0) and clearly
less of the others (a circle fills pi/4 of its rectangle, a square 2/pi of its circle, a
triangle at most 1/2 of its rectangle), so the best fill names the shape. Below ``MIN_FILL``
(a ragged outline: studs, a brick seen at an angle, a soft shadow) the convex hull is tried;
if that fits nothing either, the blob is the shape its hull fills best, a guess that carries
the other shapes as alternatives weighed by their fills (in the blocks world every block has
a shape); ``unknown`` is left for blobs whose hull fills no enclosure even ``GUESS_FILL``.
Square or rectangle is decided by the rectangle's side ratio.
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
    guess: tuple[tuple[str, float], ...] = ()  # a best guess: how well each shape fills the hull

    @property
    def sure(self) -> bool:
        """A shape the outline fits (not a best guess, not ``unknown``)."""
        return self.shape != "unknown" and not self.guess


ASPECT_DOUBT = 0.06  # how sharply a side ratio near SQUARE_RATIO goes from square to rectangle
GUESS_FILL = 0.6  # a ragged blob whose hull fills some shape's enclosure this well is guessed to be that shape
GUESS_SPREAD = 0.05  # fill: how far below the best a guessed shape's rival keeps a chance (1/e of the best's)
LEAST_CHANCE = 0.1  # shapes less likely than this are left out of the alternatives


def _square_share(aspect: float) -> float:
    """The chance that a rectangle-like blob of this side ratio is a square."""
    # (clamped: a degenerate blob's side ratio may be any size, a fuzzed frame's found one 1e6)
    return 1.0 / (1.0 + math.exp(min(max((aspect - SQUARE_RATIO) / ASPECT_DOUBT, -50.0), 50.0)))


def shape_alternatives(fit: ShapeFit) -> dict[str, float]:
    """The shapes a blob may be, with their chances, when it is in doubt (else ``{}``): a best
    guess (a ragged outline no shape fits, named by its hull) weighs every shape by how well it
    fills the hull; square or rectangle, when the side ratio is near the line between them (a
    brick seen a little from the side)."""
    if fit.guess:
        best = max(f for _, f in fit.guess)
        weights = {name: math.exp((f - best) / GUESS_SPREAD) for name, f in fit.guess}
    elif fit.shape in ("square", "rectangle"):
        weights = {"rectangle": 1.0}
    else:
        return {}
    if "rectangle" in weights:
        w, square = weights.pop("rectangle"), _square_share(fit.aspect)
        weights.update(square=w * square, rectangle=w * (1.0 - square))
    total = sum(weights.values())
    chances = {n: math.floor(v / total * 1000) / 1000 for n, v in weights.items() if v / total >= LEAST_CHANCE}
    return dict(sorted(chances.items(), key=lambda kv: -kv[1])) if len(chances) > 1 else {}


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
    if boxy.shape != "unknown":
        return ShapeFit(boxy.shape, fit.fill, boxy.aspect)
    # in the blocks world every block has one of the shapes: a ragged one is the shape its hull
    # fills best (when it fills it at all well), with the others as alternatives by their fills
    fills = {k: min(v, 1.0) for k, v in _fills(cv2.convexHull(contour)).items()}
    if not fills or max(fills.values()) < GUESS_FILL:
        return fit
    best = max(fills, key=lambda k: fills[k])
    named = "square" if best == "rectangle" and fit.aspect <= SQUARE_RATIO else best
    return ShapeFit(named, fit.fill, fit.aspect, tuple(sorted(fills.items())))


def _fills(contour: np.ndarray) -> dict[str, float]:
    """How much of each shape's minimum enclosure the contour fills ({} for a degenerate one)."""
    area = float(cv2.contourArea(contour))
    if area <= 4 or len(contour) < 3:
        return {}
    (_, _), (rw, rh), _ = cv2.minAreaRect(contour)
    (_, _), radius = cv2.minEnclosingCircle(contour)
    tri_area, _ = cv2.minEnclosingTriangle(contour.astype(np.float32))
    return {"rectangle": area / max(rw * rh, 1e-6), "circle": area / max(math.pi * radius * radius, 1e-6),
            "triangle": area / max(float(tri_area), 1e-6)}


def _fit(contour: np.ndarray, least: float, only: tuple[str, ...] = ()) -> ShapeFit:
    fills = _fills(contour)
    if not fills:
        return ShapeFit("unknown", 0.0, 1.0)
    (_, _), (rw, rh), _ = cv2.minAreaRect(contour)
    aspect = max(rw, rh) / max(min(rw, rh), 1e-6)
    best = max(fills, key=lambda k: fills[k])
    if only and (best not in only or fills[best] - max(v for k, v in fills.items() if k != best) < HULL_RECT_LEAD):
        return ShapeFit("unknown", min(fills[best], 1.0), aspect)
    fill = min(fills[best], 1.0)
    if fill < least:
        return ShapeFit("unknown", fill, aspect)
    if best == "rectangle" and aspect <= SQUARE_RATIO:
        best = "square"
    return ShapeFit(best, fill, aspect)
