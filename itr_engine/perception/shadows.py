"""Shadows cast on a coloured surface, told from objects by their chromaticity.

A shadow is the surface under less light: darker than the surface next to it, with the same
chromaticity (normalised rgb in linear light, r / (r + g + b) ...), which a change of the
light's amount leaves alone. Under a room's diffuse light the shadow's light is partly
reflected from around it, so its saturation may drop somewhat; its hue stays. This is the
classic test (Salvador et al., Finlayson et al.); it is made blob by blob against a ring of the
surface around the blob, where per pixel the chromaticity of deep shadows is noise.
"""

from __future__ import annotations

import cv2
import numpy as np

from .colorspace import linear_table

__all__ = ["cast_shadow", "chromatic"]

RING = 6  # px: the surface next to a blob is a ring this wide around it
SHADOW_LIGHT = 0.7  # a blob with less than this share of the light of the surface next to it ...
SHADOW_HUE = 12.0  # ... its chromaticity's hue within this many degrees of the surface's ...
SHADOW_SAT = (0.4, 1.25)  # ... and its saturation this share of the surface's is a cast shadow ...
SHADOW_SURFACE_SAT = 0.35  # ... on a clearly coloured surface (wood, orange cloth; not a grey one under a tinted light)


def cast_shadow(part: np.ndarray, at: tuple[int, int], image: np.ndarray, mask: np.ndarray,
                light: np.ndarray) -> bool:
    """Whether a blob is a shadow cast on a coloured surface, not an object: darker than the
    surface next to it (a ring around it, off the foreground) with the surface's chromaticity
    (normalised rgb in linear light: the same hue, a saturation near it; less light of the
    same kind changes neither). Chromaticities are offsets from neutral and from the light's
    (``light``: linear BGR of the scene's brightest pixels, which look white): on a surface of
    neutral or of the light's colour (a white or grey table) the test cannot tell a shadow from
    a black or grey object, which has no hue of its own either, and is not made."""
    x, y = at
    ph, pw = part.shape
    h, w = mask.shape
    pad = RING + 2
    x0, y0, x1, y1 = max(x - pad, 0), max(y - pad, 0), min(x + pw + pad, w), min(y + ph + pad, h)
    own = np.zeros((y1 - y0, x1 - x0), np.uint8)
    own[y - y0:y - y0 + ph, x - x0:x - x0 + pw] = part
    ring = cv2.dilate(own, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * RING + 1, 2 * RING + 1))).astype(bool)
    ring &= ~mask[y0:y1, x0:x1]
    if ring.sum() < 20:
        return False
    table = linear_table()
    crop = image[y0:y1, x0:x1]
    inside = np.median(table[crop[own.astype(bool)]], axis=0)
    around = np.median(table[crop[ring]], axis=0)
    if float(inside.sum()) >= SHADOW_LIGHT * float(around.sum()) or float(inside.sum()) <= 0.0:
        return False
    # against neutral and against the light: a shadow only if both say so (the light's estimate,
    # the brightest pixels, may be tinted by a bright coloured block; neutral is wrong under a
    # coloured light, where a grey block on a grey table has the light's tint as the table has)
    return all(_same_chromaticity(inside, around, white) for white in (np.full(3, 1 / 3), _chromaticity(light)))


def _same_chromaticity(inside: np.ndarray, around: np.ndarray, white: np.ndarray) -> bool:
    """The shadow's chromaticity test with ``white`` taken for neutral."""
    a, b = chromatic(inside, white), chromatic(around, white)
    sat_in, sat_out = float(np.linalg.norm(a)), float(np.linalg.norm(b))
    if sat_out < SHADOW_SURFACE_SAT or not SHADOW_SAT[0] <= sat_in / sat_out <= SHADOW_SAT[1]:
        return False
    cos = float(a @ b) / (sat_in * sat_out)
    return cos >= float(np.cos(np.radians(SHADOW_HUE)))


def _chromaticity(linear_bgr: np.ndarray) -> np.ndarray:
    """Normalised rgb (b, g, r order, summing to 1)."""
    out: np.ndarray = (linear_bgr / max(float(linear_bgr.sum()), 1e-6)).astype(np.float64)
    return out


def chromatic(linear_bgr: np.ndarray, white: np.ndarray) -> np.ndarray:
    """A colour's normalised rgb chromaticity as an offset from the light's, in the chromatic plane."""
    b, g, r = _chromaticity(linear_bgr) - white
    return np.array([r - g, (2 * b - r - g) / np.sqrt(3)], np.float64)
