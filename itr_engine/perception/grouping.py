"""Pieces of one blob that are one object: geometry first, colour second.

The colour split (:func:`.splits.split_by_color`) cuts a blob wherever its pixels take
different names. That is right for blocks of different colours side by side, each a good
block shape; it is wrong for one object of several colours (a ball of red, yellow and blue
panels) and for one object under uneven light or with what clings to its outline (a
highlight on a ball, a reflection or a contact shadow along a brick), whose pieces are lunes,
crescents and strips. A colour boundary is taken for a cut between two objects only where it
is also a cut of the blob's geometry (the union of the pieces is not convex: a concavity of
its outline, as where two balls meet) or where the pieces are blocks by themselves: two good
block shapes (a square against a rectangle: a convex union, still two bricks), or a good
block shape and a body beside it, not a strip along it (a disc lying over another one, whose
crescent shows). Pieces joined so are one object; its colour is that of its largest colour,
the others its alternatives by their share of it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from .colorspace import linear_table
from .shadows import chromatic
from .shapes import MIN_FILL, fit_shape
from .splits import largest_contour

__all__ = ["Group", "panel_alternatives", "regroup"]

MAX_PIECES = 8  # a blob of more colour pieces than this is left as the colours cut it
CONVEX = 0.12  # a union whose concavities are no deeper than this (of its radius) is convex: no cut
HUE_APART = 30.0  # degrees: a cut through one colour piece parts two hues, one object's lit and shaded sides have one
HUED = 0.1  # a chromaticity this far from neutral has a hue
NEUTRAL = np.full(3, 1.0 / 3.0)
RIM = 0.3  # a strip at most this share of a block's thickness along it is part of it
ALSO_SHARE = 0.15  # another colour holding this share of an object is one of its alternatives
_TOUCH = np.ones((5, 5), np.uint8)  # pieces within 2 px of each other touch
_BODY = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (9, 9))  # strands thinner than this are no body


@dataclass
class Group:
    """An object of one or more colour pieces: its mask, the mask of its main colour (where its
    colour is sampled) and the share of the object each colour name holds."""

    mask: np.ndarray
    main: np.ndarray
    shares: dict[int, float]


def _good(piece: np.ndarray, min_piece: int) -> bool:
    """A piece that is a block by itself: of reasonable size, a shape its outline surely fits."""
    if float(piece.sum()) < 2 * min_piece or _concavity(piece) > CONVEX:
        return False
    fit = fit_shape(largest_contour(piece))
    return fit.sure and fit.fill >= MIN_FILL


def _concavity(mask: np.ndarray) -> float:
    """How deep the deepest concavity of the body of ``mask`` is, over the radius of a disc of
    its area: 0 for a convex body, about 0.7 for two balls side by side (its thin strands, a
    string or a rim, are opened away first: they are no concavity of the body)."""
    body = cv2.morphologyEx(mask.astype(np.uint8), cv2.MORPH_OPEN, _BODY)
    if cv2.connectedComponents(body, connectivity=8)[0] != 2:
        return 1.0  # nothing left, or not one body
    contour = largest_contour(body.astype(bool))
    if len(contour) < 4 or len(cv2.convexHull(contour, returnPoints=False)) < 3:
        return 0.0
    defects = _defects(contour)
    if defects is None:  # a self-touching outline: no reliable defects
        return 1.0
    depth = float(defects[:, 3].max()) / 256.0 if len(defects) else 0.0
    return depth / max(float(np.sqrt(body.sum() / np.pi)), 1.0)


def _defects(contour: np.ndarray) -> np.ndarray | None:
    """The convexity defects of ``contour`` (rows: start, end, farthest point, depth x 256; none
    for a convex one), or None where OpenCV cannot make them (a self-touching outline)."""
    try:
        defects = cv2.convexityDefects(contour, cv2.convexHull(contour, returnPoints=False))
    except cv2.error:
        return None
    return np.zeros((0, 4), np.int32) if defects is None else defects.reshape(-1, 4)


def regroup(pieces: list[np.ndarray], names: np.ndarray, min_piece: int, image: np.ndarray) -> list[Group]:
    """Join touching colour pieces of a blob (``names``: each pixel's colour name) whose union
    is convex and that may be one object by what they are (:func:`_may_join`): the largest
    such set first, again on the pieces left, until no set joins (at most ``MAX_PIECES``).
    Then a piece left alone that is not convex is cut at its necks, where one colour ran over
    two objects, and its parts may join the pieces left as before."""
    if len(pieces) < 2:
        return [_group(p, [p], names) for p in pieces]
    joined, left = _join(pieces, min_piece)
    cut = [part for p in left for part in _convex_parts(p, min_piece, image)]
    if len(cut) > len(left):
        more, left = _join(cut, min_piece)
        joined += more
    return [_group(np.logical_or.reduce(g), g, names) for g in joined] + [_group(p, [p], names) for p in left]


def _join(pieces: list[np.ndarray], min_piece: int) -> tuple[list[list[np.ndarray]], list[np.ndarray]]:
    """The sets of pieces joined (see :func:`regroup`), and the pieces left alone."""
    if len(pieces) < 2 or len(pieces) > MAX_PIECES:
        return [], pieces
    good = [_good(p, min_piece) for p in pieces]
    thick = [float(cv2.distanceTransform(p.astype(np.uint8), cv2.DIST_L2, 3).max()) for p in pieces]
    grown = [cv2.dilate(p.astype(np.uint8), _TOUCH).astype(bool) for p in pieces]
    touch = [{j for j in range(len(pieces)) if j != i and bool((grown[i] & pieces[j]).any())}
             for i in range(len(pieces))]
    left = set(range(len(pieces)))
    out = []
    seen: dict[tuple[int, ...], tuple[float, float]] = {}  # a set's area and concavity, made once

    def measured(members: tuple[int, ...]) -> tuple[float, float]:
        if members not in seen:
            union = np.logical_or.reduce([pieces[i] for i in members])
            seen[members] = float(union.sum()), _concavity(union)
        return seen[members]

    while True:
        best: tuple[float, float, tuple[int, ...]] | None = None
        for members in _connected_sets(sorted(left), touch):
            if not _may_join(members, good, thick):
                continue
            area, dent = measured(members)
            if dent <= _dent_allowed(members, good, thick) and (best is None or (area, -dent) > best[:2]):
                best = (area, -dent, members)
        if best is None:
            break
        out.append([pieces[i] for i in best[2]])
        left -= set(best[2])
    return out, [pieces[i] for i in sorted(left)]


def _convex_parts(piece: np.ndarray, min_piece: int, image: np.ndarray) -> list[np.ndarray]:
    """A colour piece that is not convex cut in two along the straight line between two of
    its deepest concavities, if both parts fit their shapes at least as well as the piece did
    (the best such cut): one colour may run over two objects (the dark face of a prism and a
    navy cube beside it), and they are the units to join."""
    if float(piece.sum()) < 2 * min_piece or _concavity(piece) <= CONVEX:
        return [piece]
    contour = largest_contour(piece)
    defects = _defects(contour)
    if defects is None or not len(defects):  # a self-touching outline, or a convex one
        return [piece]
    radius = float(np.sqrt(piece.sum() / np.pi))
    deep = sorted((d for d in defects if d[3] / 256.0 > CONVEX * radius), key=lambda d: -d[3])[:4]
    best, out = fit_shape(contour).fill, [piece]
    for i in range(len(deep)):
        for j in range(i + 1, len(deep)):
            cut = piece.astype(np.uint8)
            a, b = contour[deep[i][2]][0], contour[deep[j][2]][0]
            cv2.line(cut, (int(a[0]), int(a[1])), (int(b[0]), int(b[1])), 0, 2)
            n, cc, stats, _ = cv2.connectedComponentsWithStats(cut, connectivity=4)
            parts = [cc == k for k in range(1, n) if stats[k, cv2.CC_STAT_AREA] >= min_piece]
            if len(parts) != 2 or any(p.sum() < 2 * min_piece or _concavity(p) > 2 * CONVEX for p in parts) or \
                    _hue_apart(image, parts) < HUE_APART:
                continue
            fill = min(fit_shape(largest_contour(p)).fill for p in parts)
            if fill >= best:
                best, out = fill, [p | (piece & ~(parts[0] | parts[1]) & _near(p)) for p in parts]
    return out


def _hue_apart(image: np.ndarray, parts: list[np.ndarray]) -> float:
    """How far apart in hue (degrees) two parts of ``image`` (BGR) are: the angle between their
    median chromaticities (normalised rgb in linear light, from neutral), which the amount of
    light leaves alone; 0 when either has next to no hue (a grey, a black)."""
    table = linear_table()
    a, b = (chromatic(np.median(table[image[p]], axis=0), NEUTRAL) for p in parts)
    na, nb = float(np.linalg.norm(a)), float(np.linalg.norm(b))
    if min(na, nb) < HUED:
        return 0.0
    return float(np.degrees(np.arccos(np.clip(a @ b / (na * nb), -1.0, 1.0))))


def _near(part: np.ndarray) -> np.ndarray:
    """Pixels within 2 px of ``part`` (to give the cut line back to the parts)."""
    out: np.ndarray = cv2.dilate(part.astype(np.uint8), _TOUCH).astype(bool)
    return out


def _may_join(members: tuple[int, ...], good: list[bool], thick: list[float]) -> bool:
    """Whether pieces may be one object by what they are: at most one good block shape among
    them, and then the others only strips along it (its rim, a reflection, a contact shadow:
    ``thick``, each piece's greatest inner distance, at most ``RIM`` of the block's), not a
    body beside it, as a block partly behind it shows."""
    whole = [i for i in members if good[i]]
    if not whole:
        return True
    return len(whole) == 1 and all(thick[i] <= RIM * thick[whole[0]] for i in members if i != whole[0])


def _dent_allowed(members: tuple[int, ...], good: list[bool], thick: list[float]) -> float:
    """How deep a concavity the union of ``members`` may have and still be one object:
    ``CONVEX``; twice that for a ragged body no shape surely fits (a ball of wool) with only
    strips along it (its contact shadows, at most ``RIM`` of its thickness), whose meeting
    with its outline is as ragged as the outline is. A good block shape has an outline that
    is known, and a sliver beside it that bends its union is a block partly under it."""
    big = max(members, key=lambda i: thick[i])
    strips = not good[big] and all(thick[i] <= RIM * thick[big] for i in members if i != big)
    return 2 * CONVEX if strips else CONVEX


def _connected_sets(items: list[int], touch: list[set[int]]) -> list[tuple[int, ...]]:
    """Every set of two or more of ``items`` that touch each other in a chain."""
    out = []
    for bits in range(1, 1 << len(items)):
        members = tuple(items[k] for k in range(len(items)) if bits >> k & 1)
        if len(members) < 2:
            continue
        seen, todo = {members[0]}, [members[0]]
        while todo:
            for j in touch[todo.pop()] & set(members) - seen:
                seen.add(j)
                todo.append(j)
        if len(seen) == len(members):
            out.append(members)
    return out


def _group(mask: np.ndarray, pieces: list[np.ndarray], names: np.ndarray) -> Group:
    """The object of ``pieces`` (their union ``mask``): sampled where its largest colour is."""
    if len(pieces) == 1:
        return Group(mask, mask, {})
    areas: dict[int, float] = {}
    own: dict[int, np.ndarray] = {}
    for p in pieces:
        name = int(np.bincount(names[p]).argmax())
        areas[name] = areas.get(name, 0.0) + float(p.sum())
        own[name] = own[name] | p if name in own else p
    total = sum(areas.values())
    main = max(areas, key=lambda k: areas[k])
    return Group(mask, own[main], {k: a / total for k, a in areas.items() if a / total >= ALSO_SHARE})


def panel_alternatives(color: str, maybe: dict[str, float], shares: dict[str, float]) -> dict[str, float]:
    """The colour alternatives of an object of several colours (``shares``: each colour name's
    share of it, :attr:`Group.shares` by name; ``color`` and ``maybe``: its main colour's
    reading): the reading's names for the main colour's share, each other colour by its share
    (a ball of red, yellow and blue panels is red, maybe yellow or blue). One colour: ``maybe``."""
    if not shares:
        return maybe
    top = max(shares, key=lambda k: shares[k])
    out = {n: p * shares[top] for n, p in (maybe or {color: 1.0}).items()}
    for name, share in shares.items():
        if name != top:
            out[name] = out.get(name, 0.0) + share
    ranked = sorted(out.items(), key=lambda kv: -kv[1])
    return {n: math.floor(p * 1000) / 1000 for n, p in ranked} if len(ranked) > 1 else {}
