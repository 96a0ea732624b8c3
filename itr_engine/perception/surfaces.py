"""Blobs that are pieces of a surface, not objects: what a camera's view of bricks on a table
shows besides bricks.

* A blob running along most of a side of the frame, or across the frame from one side to the
  opposite one, is a piece of a scene going on past the frame (another table, a wall, the edge
  between two surfaces): bigger than any brick of a photo of bricks on a table can be.
* A blob of the colour of the surface right beside it, not of the one under it, is a piece of
  that neighbouring surface the surface model's window was too wide to follow (the corner of a
  baseplate, whose middle the model takes for a surface).
"""

from __future__ import annotations

import cv2
import numpy as np

__all__ = ["FRAME_SPAN", "LAB_SCALE", "along_the_frame", "beside_its_own_surface", "blob_on_surface"]

FRAME_SPAN = 2 / 3  # a blob at a side of the frame, along this much of it, is a surface
RING = 16  # px: the ring around a blob where the surface beside it is read (past the model's blend)
RING_SHARE = 0.2  # a blob this much of whose ring is a surface of its own colour is a piece of it
LAB_SCALE = np.array([100 / 255, 1, 1], np.float32)  # OpenCV's 8-bit L*a*b* to delta E units


def blob_on_surface(lab: np.ndarray, part: np.ndarray, at: tuple[int, int], size: tuple[int, int],
                    surfaces: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A blob (crop mask ``part`` at ``at`` in an image of ``size``) on the smaller copies
    ``lab`` and ``surfaces`` (the surface model): its pixels there (row and column indices) and
    their L*a*b* values (float), and the median of the surface model under it."""
    (x, y), (w, h) = at, size
    sh, sw = lab.shape[:2]
    ys, xs = np.nonzero(part)
    hy, hx = np.clip((ys + y) * sh // h, 0, sh - 1), np.clip((xs + x) * sw // w, 0, sw - 1)
    return np.stack([hy, hx]), lab[hy, hx].astype(np.float32), np.median(surfaces[hy, hx], axis=0)


def along_the_frame(part: np.ndarray, at: tuple[int, int], size: tuple[int, int], margin: int = 2) -> bool:
    """Whether the crop mask ``part`` (at ``at`` in an image of ``size``) runs along most of a
    side of the frame or across it."""
    (x, y), (w, h) = at, size
    ys, xs = np.nonzero(part)
    x0, x1, y0, y1 = xs.min() + x, xs.max() + x, ys.min() + y, ys.max() + y
    left, right, top, bottom = x0 <= margin, x1 >= w - 1 - margin, y0 <= margin, y1 >= h - 1 - margin
    tall, wide = y1 - y0 + 1 >= FRAME_SPAN * h, x1 - x0 + 1 >= FRAME_SPAN * w
    return bool((left and right) or (top and bottom) or ((left or right) and tall) or ((top or bottom) and wide))


def beside_its_own_surface(lab: np.ndarray, part: np.ndarray, at: tuple[int, int], size: tuple[int, int],
                           surfaces: np.ndarray, apart: float, match: float) -> bool:
    """Whether a blob (crop mask ``part`` at ``at`` in an image of ``size``; ``lab`` and the
    surface model ``surfaces`` in L*a*b* at a smaller size) differs from the surface under it
    by ``apart`` (delta E) or more and is within ``match`` of the surface model on a share of
    the ring around it: the colour of the surface beside it."""
    (x, y), (w, h) = at, size
    sh, sw = lab.shape[:2]
    big = cv2.copyMakeBorder(part.astype(np.uint8), RING, RING, RING, RING, cv2.BORDER_CONSTANT, value=0)
    grown = cv2.dilate(big, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * RING + 1, 2 * RING + 1)))
    ry, rx = np.nonzero(grown & ~big.astype(bool))
    ry, rx = ry + y - RING, rx + x - RING
    inside = (ry >= 0) & (ry < h) & (rx >= 0) & (rx < w)
    _, pixels, under = blob_on_surface(lab, part, at, size, surfaces)
    gy, gx = np.clip(ry[inside] * sh // h, 0, sh - 1), np.clip(rx[inside] * sw // w, 0, sw - 1)
    # the blob's colour by its median, and by its mean: the surface model averages a textured
    # surface (a plate's studs, lit and shadowed) over a small copy before its median is taken
    for seen in (np.median(pixels, axis=0), pixels.mean(axis=0)):
        if float(np.linalg.norm((seen - under) * LAB_SCALE)) < apart or not inside.any():
            continue
        beside = np.linalg.norm((surfaces[gy, gx] - seen) * LAB_SCALE, axis=1) < match
        if float(beside.mean()) >= RING_SHARE:
            return True
    return False
