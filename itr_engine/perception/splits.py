"""Cutting one blob of foreground into the objects it holds: along its colours, along the
seams between pieces of one colour, and at the necks of its distance transform."""

from __future__ import annotations

import cv2
import numpy as np

__all__ = ["largest_contour", "split_by_color", "split_by_necks", "split_by_seams"]

_RIM = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (9, 9))
SEAM_SHARE = 0.6  # pieces of a blob split along seams must hold this much of it between them
_SEAM = np.ones((3, 3), np.uint8)  # a seam this thin (px) or thicker is cut ...
_SEAM_WIDTH = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (11, 11))  # ... and no thicker than this


def split_by_color(names: np.ndarray, comp: np.ndarray, min_piece: int) -> list[np.ndarray]:
    """Split a blob (crop mask ``comp``) where its pixels take different colour names."""
    inside = names[comp]
    # at least two bins, so the runner-up exists (zero) when every pixel has one colour name
    counts = np.bincount(inside, minlength=max(int(names.max()) + 1, 2))
    order = np.argsort(counts)[::-1]
    if counts[order[1]] < max(0.12 * comp.sum(), min_piece):
        return [comp]
    lab_img = np.where(comp, names + 1, 0).astype(np.uint8)
    lab_img = cv2.medianBlur(lab_img, 5)
    seeds = np.zeros(comp.shape, np.int32)
    pieces = 0
    for value in np.unique(lab_img[comp]):
        if value == 0:
            continue
        # opening drops the thin rims where a block's edge blends with the table
        body = cv2.morphologyEx((lab_img == value).astype(np.uint8), cv2.MORPH_OPEN, _RIM)
        n, cc, stats, _ = cv2.connectedComponentsWithStats(body, connectivity=4)
        for k in range(1, n):
            if stats[k, cv2.CC_STAT_AREA] >= min_piece:
                pieces += 1
                seeds[cc == k] = pieces
    return [comp] if pieces < 2 else _to_nearest(comp, seeds, pieces)


def _to_nearest(blob: np.ndarray, seeds: np.ndarray, count: int) -> list[np.ndarray]:
    """The blob's pixels given each to its nearest seed (``seeds``: 1 to ``count``, 0 elsewhere)."""
    _, nearest = cv2.distanceTransformWithLabels((seeds == 0).astype(np.uint8), cv2.DIST_L2, 5,
                                                 labelType=cv2.DIST_LABEL_PIXEL)
    ys, xs = np.nonzero(seeds)
    owner = np.zeros(int(nearest.max()) + 1, np.int32)
    owner[nearest[ys, xs]] = seeds[ys, xs]
    assigned = owner[nearest]
    return [blob & (assigned == k) for k in range(1, count + 1)]


def split_by_necks(piece: np.ndarray, min_piece: int) -> tuple[list[np.ndarray], int]:
    """Watershed on the distance transform; returns the parts and how many cores were found."""
    m = piece.astype(np.uint8)
    dist = cv2.distanceTransform(m, cv2.DIST_L2, 5)
    cores = (dist >= 0.55 * float(dist.max())).astype(np.uint8)
    n, markers = cv2.connectedComponents(cores)
    if n <= 2:
        return [piece], n - 1
    markers = markers.astype(np.int32) + 1
    markers[(m > 0) & (cores == 0)] = 0
    relief = cv2.cvtColor(cv2.normalize(-dist, None, 0, 255, cv2.NORM_MINMAX).astype(np.uint8), cv2.COLOR_GRAY2BGR)
    cv2.watershed(relief, markers)
    parts = [piece & (markers == k) for k in range(2, n + 1)]
    parts = [p for p in parts if p.sum() >= min_piece]
    return (parts if len(parts) >= 2 else [piece]), n - 1


def largest_contour(mask: np.ndarray) -> np.ndarray:
    contours, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    return max(contours, key=cv2.contourArea)


def split_by_seams(piece: np.ndarray, names: np.ndarray, min_piece: int) -> list[np.ndarray]:
    """Split a blob of one colour (crop mask ``piece``; ``names``: each pixel's colour name)
    along its seams: blocks of one colour side by side are apart by a thin line of another
    name (the table between them, their light rims, the dark line of their shadows) that the
    foreground mask closed over. Each part of the blob's own colour of at least ``min_piece``
    px becomes a piece, every pixel of the blob going to the nearest; ``[piece]`` when there
    are not two such parts or they hold too little of the blob (a ragged, mottled outline,
    not bodies side by side)."""
    own = np.bincount(names[piece]).argmax()
    body = cv2.morphologyEx((piece & (names == own)).astype(np.uint8), cv2.MORPH_OPEN, _SEAM)
    n, cc, stats, _ = cv2.connectedComponentsWithStats(body, connectivity=4)
    big = [k for k in range(1, n) if stats[k, cv2.CC_STAT_AREA] >= min_piece]
    if len(big) < 2 or sum(int(stats[k, cv2.CC_STAT_AREA]) for k in big) < SEAM_SHARE * float(piece.sum()):
        return [piece]
    seeds = np.zeros(piece.shape, np.int32)
    for i, k in enumerate(big, start=1):
        seeds[cc == k] = i
    # a seam is thin: the parts, grown by its width, are one body again (two pieces of one
    # block seen on either side of another block are not cut apart, they were never joined)
    grown = cv2.dilate(body, _SEAM_WIDTH) & piece.astype(np.uint8)
    if cv2.connectedComponents(grown, connectivity=8)[0] > 2:
        return [piece]
    return _to_nearest(piece, seeds, len(big))
