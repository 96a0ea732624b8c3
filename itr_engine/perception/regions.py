"""What every perception backend shares: α from contacts, and objects from masks.

α follows the thesis (Section 3.3): 0 when an object stands free; 1 when it touches the image
border or one other object; 4 when it touches more than one (border included), or when it
could not be separated from its neighbours.
"""

from __future__ import annotations

from collections.abc import Sequence

import cv2
import numpy as np

from ..geometry import CONTACT_PX, alpha_for
from ..scene import SceneObject

__all__ = ["CONTACT_PX", "MIN_OBJECT_FRACTION", "alpha_for", "alpha_from_labels", "alpha_from_masks",
           "object_from_mask"]

MIN_OBJECT_FRACTION = 0.0012  # an object shows at least this fraction of the image (370 px at 640 x 480)
_KERNEL = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * CONTACT_PX + 1, 2 * CONTACT_PX + 1))


def alpha_from_labels(labels: np.ndarray, ids: Sequence[int], *, boxes: Sequence[tuple[int, int, int, int]] = (),
                      inseparable: frozenset[int] = frozenset()) -> list[int]:
    """α of each labelled object (``labels`` is 0 for background, an id per object).

    ``boxes`` (x, y, w, h) per id, when known, saves a search of the whole image for each object.
    """
    h, w = labels.shape
    out = []
    for n, i in enumerate(ids):
        if boxes:
            bx, by, bw, bh = boxes[n]
        else:
            ys, xs = np.nonzero(labels == i)
            if len(xs) == 0:
                out.append(0)
                continue
            bx, by, bw, bh = int(xs.min()), int(ys.min()), int(xs.max() - xs.min()) + 1, int(ys.max() - ys.min()) + 1
        x0, x1 = max(bx - CONTACT_PX - 1, 0), min(bx + bw + CONTACT_PX + 1, w)
        y0, y1 = max(by - CONTACT_PX - 1, 0), min(by + bh + CONTACT_PX + 1, h)
        crop = labels[y0:y1, x0:x1]
        own = crop == i
        grown = cv2.dilate(own.astype(np.uint8), _KERNEL).astype(bool)
        near = set(np.unique(crop[grown]).tolist()) - {0, i}
        border = bool(own[:, 0].any() and x0 == 0) or bool(own[0, :].any() and y0 == 0) or \
            bool(own[:, -1].any() and x1 == w) or bool(own[-1, :].any() and y1 == h)
        out.append(alpha_for(len(near) + int(border), separable=i not in inseparable))
    return out


def alpha_from_masks(masks: Sequence[np.ndarray]) -> list[int]:
    """α of each of ``masks`` (boolean, one per object, not overlapping)."""
    if not masks:
        return []
    labels = np.zeros(masks[0].shape, np.int32)
    for i, m in enumerate(masks, start=1):
        labels[m] = i
    return alpha_from_labels(labels, range(1, len(masks) + 1))


def object_from_mask(mask: np.ndarray, *, id: int, shape: str, color: str, alpha: int = 0,
                     scale: float = 1.0, offset: tuple[int, int] = (0, 0)) -> SceneObject:
    """A SceneObject from a boolean mask whose top-left pixel is at ``offset`` of the analysed image;
    ``scale`` maps analysed pixels back to the original image's."""
    m = mask.astype(np.uint8)
    contours, _ = cv2.findContours(m, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    contour = max(contours, key=cv2.contourArea)
    approx = cv2.approxPolyDP(contour, 1.0, True).reshape(-1, 2)
    ox, oy = offset
    x, y, w, h = cv2.boundingRect(m)
    x, y = x + ox, y + oy
    mom = cv2.moments(m, binaryImage=True)
    area = mom["m00"]
    cx, cy = (mom["m10"] / area + ox, mom["m01"] / area + oy) if area else (x + w / 2, y + h / 2)
    s = scale
    return SceneObject(
        id=id, shape=shape, color=color,
        bbox=(round(x * s), round(y * s), max(round(w * s), 1), max(round(h * s), 1)),
        centroid=(round(cx * s, 1), round(cy * s, 1)), area=float(round(area * s * s)), alpha=alpha,
        contour=tuple((round(float(px + ox) * s), round(float(py + oy) * s)) for px, py in approx),
    )
