"""A shadow cast on a coloured surface is the surface under less light, not an object: its
chromaticity (normalised rgb in linear light) is the surface's. A black block on the same
surface has no hue and is an object; on a white table the test is not made (a black block
and a shadow are alike there)."""

from __future__ import annotations

import cv2
import numpy as np

from itr_engine.perception.blocks import BlocksPerceiver
from itr_engine.perception.colorspace import linear_to_srgb, srgb_to_linear


def _under_less_light(bgr: tuple[int, int, int], share: float, grey: float = 0.0) -> tuple[int, int, int]:
    """The colour ``bgr`` under ``share`` of the light, a ``grey`` part of it light reflected from around."""
    lin = srgb_to_linear(np.array(bgr, np.float32) / 255.0)
    lit = lin * share * (1 - grey) + float(lin.mean()) * share * grey
    out = np.round(linear_to_srgb(lit) * 255.0).astype(int)
    return int(out[0]), int(out[1]), int(out[2])


def _scene(surface: tuple[int, int, int]) -> np.ndarray:
    img = np.full((480, 640, 3), surface, np.uint8)
    cv2.rectangle(img, (120, 140), (220, 240), (200, 90, 30), -1)  # a blue block ...
    shadow = np.array([[220, 240], [220, 170], [300, 200], [330, 270]])  # ... its shadow beside it
    cv2.fillPoly(img, [shadow], _under_less_light(surface, 0.2, grey=0.2))
    cv2.rectangle(img, (430, 300), (510, 380), (25, 25, 25), -1)  # a black block
    return cv2.GaussianBlur(img, (0, 0), 1.0)


def test_a_shadow_on_a_coloured_surface_is_not_an_object() -> None:
    """On orange cloth and on wood: the blue block and the black block are found, the shadow
    (a fifth of the light, a little desaturated) is not (before: a third object, black or brown)."""
    for surface in ((40, 120, 220), (60, 110, 150)):  # orange cloth, wood (BGR)
        found = sorted(BlocksPerceiver().perceive(_scene(surface)).objects, key=lambda o: o.bbox[0])
        assert [o.color for o in found] == ["blue", "black"], surface


def test_on_a_white_table_a_dark_region_stays_an_object() -> None:
    """A neutral surface gives no hue to compare: what is dark on a white table is kept."""
    found = BlocksPerceiver().perceive(_scene((225, 228, 230))).objects
    assert len(found) == 3
