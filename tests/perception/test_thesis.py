"""The `thesis` backend is a faithful port of Appendix C and D, weaknesses included."""

from __future__ import annotations

import colorsys

import cv2
import numpy as np
import pytest

from itr_engine.perception.generate import figure_scene, generate_scene
from itr_engine.perception.thesis import ThesisPerceiver, matlab_hsv, regionprops_perimeter, vibgyor_name


def test_hsv_is_matlabs_rgb2hsv() -> None:
    rng = np.random.default_rng(0)
    px = rng.integers(0, 256, (40, 1, 3)).astype(np.uint8)
    ours = matlab_hsv(px)[:, 0]
    for (r, g, b), (h, s, v) in zip(px[:, 0], ours, strict=True):
        eh, es, ev = colorsys.rgb_to_hsv(r / 255, g / 255, b / 255)
        assert (abs(h - eh) < 1e-4 or abs(abs(h - eh) - 1) < 1e-4) and abs(s - es) < 1e-4 and abs(v - ev) < 1e-4


@pytest.mark.parametrize(("rgb", "name"), [
    ((230, 40, 40), "red"), ((240, 150, 40), "orange"), ((250, 240, 100), "yellow"), ((40, 180, 60), "green"),
    ((40, 60, 200), "blue"), ((100, 180, 230), "blue"),  # indigo's range
    ((180, 100, 200), "purple"), ((255, 255, 255), "unknown"),
    ((128, 128, 128), "green"),  # grey passes the green test (G is, jointly, the largest): kept
    ((210, 200, 40), "unknown"),  # a darker yellow is in no range: one of the appendix's gaps
])
def test_vibgyor_ranges(rgb: tuple[int, int, int], name: str) -> None:
    assert vibgyor_name(tuple(float(v) for v in rgb)) == name  # type: ignore[arg-type]


def test_perimeter_of_a_square_is_about_four_sides() -> None:
    m = np.zeros((100, 100), np.uint8)
    m[20:70, 20:70] = 1
    assert regionprops_perimeter(m) == pytest.approx(4 * 49, rel=0.01)


def _white_sheet() -> np.ndarray:
    img = np.full((480, 640, 3), 255, np.uint8)
    cv2.rectangle(img, (330, 60), (450, 180), (200, 80, 30), -1)  # blue square (BGR)
    cv2.circle(img, (160, 340), 80, (50, 160, 40), -1)  # green circle
    cv2.rectangle(img, (380, 280), (600, 420), (30, 200, 240), -1)  # yellow rectangle
    cv2.rectangle(img, (40, 40), (240, 160), (40, 40, 200), -1)  # red rectangle
    return img


def test_on_axis_aligned_blocks_on_white_it_works_as_in_the_thesis() -> None:
    found = ThesisPerceiver().perceive(_white_sheet())
    got = sorted((o.shape, o.color) for o in found.objects)
    # the square, circle and rectangle are classified; the yellow's centre pixel (240, 200, 30)
    # falls in Appendix D's orange range; the red rectangle's hue (0) is not above the mean hue,
    # so the mean-threshold vote of Appendix C loses it: the baseline's weaknesses, kept
    assert got == [("circle", "green"), ("rectangle", "orange"), ("square", "blue")]


def test_a_rotated_square_is_called_a_circle() -> None:
    """Appendix C's bbox-fill rule is not rotation invariant: a square at 45 degrees fills half its box."""
    img = np.full((480, 640, 3), 255, np.uint8)
    pts = np.array([[320, 100], [460, 240], [320, 380], [180, 240]], np.int32)
    cv2.fillPoly(img, [pts], (200, 80, 30))
    found = ThesisPerceiver().perceive(img)
    assert [o.shape for o in found.objects] == ["circle"]


def test_on_a_wood_table_it_fails_as_a_mean_threshold_must() -> None:
    found = ThesisPerceiver().perceive(figure_scene("figure23").image)
    assert len(found.objects) < 6


def test_never_crashes_on_generated_scenes() -> None:
    """What it finds is a well-formed scene (it finds little here: the thesis' mean threshold)."""
    p = ThesisPerceiver()
    total = 0
    for seed in range(5):
        generated = generate_scene(seed, touching=0.3, border=0.3)
        found = p.perceive(generated.image)
        h, w = generated.image.shape[:2]
        assert (found.width, found.height) == (w, h)
        total += len(found.objects)
        for o in found.objects:
            x, y, bw, bh = o.bbox
            assert x >= 0 and y >= 0 and x + bw <= w and y + bh <= h and bw > 0 and bh > 0
            assert o.shape in {"square", "rectangle", "circle", "triangle", "unknown"}
    assert total >= 3
