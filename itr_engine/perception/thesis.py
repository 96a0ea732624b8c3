"""The ``thesis`` backend: a faithful port of the thesis' Appendix C (shapes) and D (colours).

It is the baseline and keeps its weaknesses; only crashes are fixed.

Appendix C: the image goes to HSV (MATLAB ``rgb2hsv``, every channel in [0, 1]); each channel
is thresholded at its mean, the three votes are averaged and thresholded at their mean
(``BLANK``); white blobs under 3 % of the image area are removed, then black blobs under 10 %
(holes are filled); each remaining region (8-connected) is classified from ``regionprops``:
``Area / (bbox w * bbox h) <= 0.8`` is a circle; otherwise ``|Perimeter - 2 (w + h)| /
max(Perimeter, w + h) < 0.25`` is a rectangle, a square when ``|h - w| / max(h, w) < 0.2``;
anything else is not a known shape (-1, here ``unknown``).

Appendix D: the pixel at the rounded centroid (``impixel``) is tested against the VIBGYOR
RGB ranges in the order r, o, y, g, b, i, v (``cfilter``; for r, o, g, b also "the channel m
is the largest"); the first that accepts it names the colour (indigo is named blue and
violet purple, the nearest words of our vocabulary); none gives ``unknown``.

α is not in the appendices; it is computed from contacts like every backend (:mod:`.regions`).
"""

from __future__ import annotations

from typing import Any

import cv2
import numpy as np

from ..scene import Scene
from .image import load_frame
from .regions import alpha_from_labels, object_from_mask

__all__ = ["VIBGYOR", "ThesisPerceiver", "matlab_hsv", "regionprops_perimeter", "vibgyor_name"]

# name, (Rmax, Rmin, Gmax, Gmin, Bmax, Bmin) as fractions of 255, m (1-based channel), flg
VIBGYOR: tuple[tuple[str, tuple[float, ...], int, int], ...] = (
    ("red", (1, 0.545, 0.42, 0, 0.36, 0), 1, 0),
    ("orange", (1, 0.85, 0.84, 0.39, 0.57, 0), 1, 0),
    ("yellow", (1, 0.93, 1, 0.87, 0.88, 0), 1, 1),
    ("green", (0.68, 0, 1, 0.39, 0.83, 0), 2, 0),
    ("blue", (0.69, 0, 0.65, 0, 1, 0.44), 3, 0),
    ("blue", (0.68, 0, 1, 0.6, 1, 0.6), 1, 1),  # indigo
    ("purple", (0.9, 0.5, 0.9, 0, 0.98, 0.5), 3, 1),  # violet
)
GL = 255


def matlab_hsv(rgb: np.ndarray) -> np.ndarray:
    """MATLAB's ``rgb2hsv`` for an 8-bit RGB image: H, S, V all in [0, 1]."""
    hsv: np.ndarray = cv2.cvtColor(rgb.astype(np.float32) / 255.0, cv2.COLOR_RGB2HSV)  # H in degrees
    hsv[:, :, 0] /= 360.0
    return hsv


def vibgyor_name(rgb: tuple[float, float, float]) -> str:
    """Appendix D's colour for one RGB pixel (0-255), ``unknown`` if no range accepts it."""
    r, g, b = rgb
    for name, (f1, f2, f3, f4, f5, f6), m, flg in VIBGYOR:
        inside = GL * f2 <= r <= GL * f1 and GL * f4 <= g <= GL * f3 and GL * f6 <= b <= GL * f5
        if inside and (flg == 1 or rgb[m - 1] == max(rgb)):
            return name
    return "unknown"


def regionprops_perimeter(mask: np.ndarray) -> float:
    """MATLAB ``regionprops`` Perimeter: the length of the boundary through boundary pixel centres."""
    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    if not contours:
        return 0.0
    return float(cv2.arcLength(max(contours, key=len), True))


def _keep_large(mask: np.ndarray, least: float) -> np.ndarray:
    n, labels, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    big = np.zeros(n, bool)
    big[1:] = stats[1:, cv2.CC_STAT_AREA] >= least
    out: np.ndarray = big[labels]
    return out


class ThesisPerceiver:
    """Appendix C + D, as the thesis ran them."""

    name = "thesis"

    def perceive(self, image: Any) -> Scene:
        bgr = load_frame(image)
        h, w = bgr.shape[:2]
        rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
        area_image = h * w
        hsv = matlab_hsv(rgb)  # Step 2
        votes = sum((hsv[:, :, c] > hsv[:, :, c].mean()).astype(np.float32) for c in range(3)) / 3.0
        blank = votes > votes.mean()  # Step 3
        bw2 = _keep_large(blank, 0.03 * area_image)  # Step 4
        bw3 = ~_keep_large(~bw2, 0.1 * area_image)  # Steps 5-7
        n, labels = cv2.connectedComponents(bw3.astype(np.uint8), connectivity=8)
        found = []
        for i in range(1, n):  # Steps 8-9
            region = labels == i
            x, y, bw, bh = cv2.boundingRect(region.astype(np.uint8))
            region_area = float(region.sum())
            perimeter = regionprops_perimeter(region)
            cir = region_area / (bw * bh)
            sides = bw + bh
            rect = abs(perimeter - 2 * sides) / max(perimeter, sides)
            sqr = abs(bh - bw) / max(bh, bw)
            if cir <= 0.8:
                shape = "circle"
            elif rect < 0.25:
                shape = "square" if sqr < 0.2 else "rectangle"
            else:
                shape = "unknown"
            ys, xs = np.nonzero(region)
            cx, cy = min(round(float(xs.mean())), w - 1), min(round(float(ys.mean())), h - 1)
            r, g, b = (float(v) for v in rgb[cy, cx])
            color = vibgyor_name((r, g, b))  # impixel at the rounded centroid
            found.append((region, i, shape, color, (x, y, bw, bh)))
        alphas = alpha_from_labels(labels, [f[1] for f in found], boxes=[f[4] for f in found])
        objects = [object_from_mask(region, id=k, shape=shape, color=color, alpha=alpha)
                   for k, ((region, _, shape, color, _), alpha) in enumerate(zip(found, alphas, strict=True))]
        return Scene(width=w, height=h, objects=objects)
