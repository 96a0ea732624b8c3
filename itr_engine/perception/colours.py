"""An object's colour measured from its own pixels inside a detector's box.

A box holds the object and some of the table. The table's colour is read from a ring just
outside the box (other boxes masked out), so two surfaces in one photo are each measured
where they are; the box's pixels far from it (ΔE in L*a*b*) are the object's, and its
colour is the palette name most of them have. When too few pixels stand out (an object the
colour of the table), the middle half of the box is used.
"""

from __future__ import annotations

from collections.abc import Sequence

import cv2
import numpy as np

from .palette import palette

__all__ = ["MIN_DELTA_E", "object_colors"]

#: Pixels at least this far (ΔE, CIE76) from the table's colour are the object's.
MIN_DELTA_E = 18.0
_MIN_SHARE = 0.08  # of the box: fewer standing-out pixels than this, and the middle is used


def _ring(mask_h: int, mask_w: int, box: Sequence[int], margin: int) -> tuple[slice, slice, np.ndarray]:
    x, y, w, h = box
    x0, y0 = max(0, x - margin), max(0, y - margin)
    x1, y1 = min(mask_w, x + w + margin), min(mask_h, y + h + margin)
    ring = np.ones((y1 - y0, x1 - x0), bool)
    ring[y - y0:y - y0 + h, x - x0:x - x0 + w] = False
    return slice(y0, y1), slice(x0, x1), ring


def object_colors(image: np.ndarray, boxes: Sequence[Sequence[int]]) -> list[str]:
    """The colour name of the object in each box (x, y, w, h) of the BGR ``image``."""
    pal = palette()
    h_img, w_img = image.shape[:2]
    lab = cv2.cvtColor(image, cv2.COLOR_BGR2LAB).astype(np.float32)
    lab[..., 0] *= 100.0 / 255.0
    lab[..., 1:] -= 128.0
    covered = np.zeros((h_img, w_img), bool)
    for x, y, w, h in boxes:
        covered[y:y + h, x:x + w] = True
    rgb = image[..., ::-1]
    out = []
    for box in boxes:
        x, y, w, h = box
        ys, xs, ring = _ring(h_img, w_img, box, max(4, round(0.15 * max(w, h))))
        ring &= ~covered[ys, xs]
        inner = lab[y:y + h, x:x + w].reshape(-1, 3)
        pixels = rgb[y:y + h, x:x + w].reshape(-1, 3)
        table = lab[ys, xs][ring]
        if len(table) >= 8:
            far = np.linalg.norm(inner - np.median(table, axis=0), axis=1) >= MIN_DELTA_E
        else:
            far = np.zeros(len(inner), bool)
        if far.sum() < _MIN_SHARE * len(inner):
            middle = rgb[y + h // 4:y + h - h // 4 or y + h, x + w // 4:x + w - w // 4 or x + w].reshape(-1, 3)
            chosen = middle if len(middle) else pixels
        else:
            chosen = pixels[far]
        names = pal.name_rgb8(np.ascontiguousarray(chosen))
        out.append(pal.names[int(np.bincount(names, minlength=len(pal.names)).argmax())])
    return out
