"""Probes for what the unseen real LEGO photos showed (issue 29, naming and filtering), built
through OpenCV as those photos look: LEGO bricks with studs and specular highlights, under
daylight and under a warm light a camera's white balance took only part of, on light and dark
tables. Each is a general case (colour science, the geometry of a camera's view), not a photo."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from itr_engine.perception.blocks import BlocksPerceiver
from itr_engine.perception.colorspace import linear_to_srgb, srgb_to_linear, to_lab
from itr_engine.perception.generate import Block, Style, render
from itr_engine.perception.lights import planckian_gains
from itr_engine.perception.palette import palette
from itr_engine.perception.shapes import fit_shape

# LEGO's colours (sRGB as the parts catalogues give them): black is a bluish black
LEGO = {"yellow": (242, 205, 55), "orange": (254, 138, 24), "pink": (228, 173, 200), "black": (27, 42, 52),
        "white": (244, 244, 244), "grey": (160, 165, 169)}
PLACES = [(120, 120), (320, 120), (520, 120), (120, 340), (320, 340), (520, 340)]


def _cast(kelvin: float, left: float) -> tuple[float, float, float]:
    """The light a photo keeps of a blackbody at ``kelvin`` once a camera's white balance has
    taken out all but ``left`` of its cast (in log gains)."""
    g = np.exp(np.log(planckian_gains([kelvin])[0]) * left)
    return float(g[0]), float(g[1]), float(g[2])


def _specular(img: np.ndarray, blocks: list[Block]) -> np.ndarray:
    """A small highlight of the light's own colour (near white) on every stud, as glossy plastic has."""
    out = img.astype(np.float32)
    for b in blocks:
        w, h = b.size
        pitch = min(w, h) / 2
        nx, ny = max(1, round(w / pitch)), max(1, round(h / pitch))
        a = math.radians(b.angle)
        spots = np.zeros(img.shape[:2], np.float32)
        for i in range(nx):
            for j in range(ny):
                u, v = (i + 0.5) * w / nx - w / 2, (j + 0.5) * h / ny - h / 2
                x = b.center[0] + u * math.cos(a) - v * math.sin(a) - 0.12 * pitch
                y = b.center[1] + u * math.sin(a) + v * math.cos(a) - 0.12 * pitch
                cv2.circle(spots, (round(x), round(y)), max(1, round(0.08 * pitch)), 0.9, -1, cv2.LINE_AA)
        spots = cv2.GaussianBlur(spots, (0, 0), 1.0)[:, :, None]
        out = out * (1 - spots) + 250.0 * spots
    return np.clip(out, 0, 255).astype(np.uint8)


def _bricks(names: list[str], table: str, light: tuple[float, float, float]) -> tuple[list[Block], np.ndarray]:
    blocks = [Block("rectangle", n, PLACES[i], (110, 55), angle=20.0 * i, rgb=LEGO[n]) for i, n in enumerate(names)]
    g = render(blocks, Style(table=table, illuminant=light, studs=True, shading=0.05), seed=3)
    return blocks, _specular(g.image, blocks)


def _names(blocks: list[Block], image: np.ndarray) -> list[str]:
    found = BlocksPerceiver().perceive(image).objects
    out = []
    for b in blocks:
        x, y = b.center
        hit = [o for o in found if o.bbox[0] <= x <= o.bbox[0] + o.bbox[2] and o.bbox[1] <= y <= o.bbox[1] + o.bbox[3]]
        out.append(hit[0].color if len(hit) == 1 else f"{len(hit)} objects")
    return out


@pytest.mark.parametrize("table", ["oak", "walnut"])
@pytest.mark.parametrize(("kelvin", "left"), [(6504, 0.0), (2700, 0.6)])
def test_lego_bricks_keep_their_names_under_daylight_and_a_warm_light(table: str, kelvin: float,
                                                                       left: float) -> None:
    """Yellow, orange, pink, black, white and grey bricks, studs with highlights, on a light and
    a dark table, in daylight and under a 2700 K bulb whose cast the camera left 60 %
    of. Before: the black brick was "brown" in daylight on both tables (brown 0.89 and 0.83) and
    under the bulb on oak and walnut (brown 0.53-0.61)."""
    names = ["yellow", "orange", "pink", "black", "white", "grey"]
    blocks, image = _bricks(names, table, _cast(kelvin, left))
    assert _names(blocks, image) == names


def test_no_dark_colour_of_a_blue_or_cyan_hue_is_brown() -> None:
    """Dark, weakly coloured colours of hue 200-300 (bluish blacks, navies, dark teals; L* 4-30,
    chroma 8-25) are never "brown": the brown prototypes' hues are 9-66 degrees. Before: the
    near-neutral reddish brown took most of them (a LEGO black at L* 16, chroma 9, hue 250)."""
    rows = [(light, c * math.cos(math.radians(h)), c * math.sin(math.radians(h)))
            for light in (4, 8, 12, 16, 20, 25, 30) for c in (8, 12, 16, 20, 25) for h in range(200, 301, 20)]
    names = [palette().names[i] for i in palette().name_lab(np.array(rows, np.float32))]
    assert "brown" not in names
    assert set(names) <= {"black", "grey", "blue", "green"}


@pytest.mark.parametrize(("rgb", "name"), [((27, 42, 52), "black"), ((36, 34, 34), "black"),
                                           ((77, 54, 62), "brown"), ((34, 56, 47), "green"),
                                           ((20, 50, 130), "blue"), ((88, 42, 18), "brown")])
def test_dark_colours_near_the_neutral_axis(rgb: tuple[int, int, int], name: str) -> None:
    """Below L* 50 the neutral axis competes with the prototypes of a colour's hue: a bluish LEGO
    black (L* 16, chroma 9) is nearer it than any blue, so it is black (before: brown); the
    reddish-brown brick of lego_image_14 (L* 25, chroma 12) lies next to a brown prototype and
    the dark-green brick of lego_image_605 (L* 21, chroma 11) nearer the dark green than the axis
    (chroma doubled at that lightness, as the neutral bar is halved), so they keep their names."""
    assert palette().name(to_lab(np.array([rgb], np.float32) / 255.0)) == name


STRIP_BLOCKS = [Block("square", "red", (170, 170), (80, 80)), Block("circle", "blue", (400, 250), (90, 90)),
                Block("rectangle", "yellow", (250, 450), (130, 65), 15.0)]


@pytest.mark.parametrize(("bgr", "shade", "width", "height", "side"),
                         [((230, 235, 235), 0.5, 130, 589, "right"), ((45, 40, 40), 0.0, 130, 600, "left"),
                          ((60, 110, 150), 0.5, 130, 600, "left")])
def test_a_strip_of_another_surface_along_the_frame_is_no_object(bgr: tuple[int, int, int], shade: float,
                                                                  width: int, height: int, side: str) -> None:
    """A phone photo of bricks on an oak table (800 x 600) with a strip of something else along
    one side of the frame (a wall, a white board in shade, another table): the issue's 130 x 589
    px strip. Before: the white strip darkening to half its light at the top was a 131 x 590
    'grey rectangle', and along the dark and the brown strips the edge between the two surfaces
    was a 21 px wide 'brown rectangle' 390-600 px long. No brick of a photo of bricks on a table
    runs along most of a side of the frame, nor is one at the frame thinner than a 1x8 plate."""
    w, h = 800, 600
    image = render(STRIP_BLOCKS, Style(width=w, height=h, table="oak", studs=True), seed=7).image
    ramp = np.linspace(1.0 - shade, 1.0, height)[:, None, None]
    strip = np.array(bgr, np.float32)[None, None, :] * ramp + np.random.default_rng(1).normal(0, 3, (height, width, 3))
    x0 = w - width if side == "right" else 0
    image[:height, x0:x0 + width] = np.clip(strip, 0, 255).astype(np.uint8)
    image = cv2.GaussianBlur(image, (0, 0), 0.8)
    found = BlocksPerceiver().perceive(image)
    assert len(found.objects) == 3, [(o.shape, o.color, o.bbox) for o in found.objects]
    assert _names(STRIP_BLOCKS, image) == ["red", "blue", "yellow"]


def test_the_edge_between_two_surfaces_across_the_frame_is_no_object() -> None:
    """A pine board beyond a line near the left of the frame, on a grey table: the line between
    them, from the top of the frame to its bottom, was a 28 x 600 px 'grey rectangle' (before);
    a blob from one side of the frame to the other is bigger than any brick in view."""
    g = render(STRIP_BLOCKS, Style(width=800, height=600, table="grey", second_table="pine", second_edge=(180.0, 0.84),
                                   studs=True), seed=7)
    assert len(BlocksPerceiver().perceive(g.image).objects) == 3


def _on_a_baseplate(plate_rgb: tuple[int, int, int], center: tuple[int, int], side: int, angle: float,
                    bricks: list[Block], pitch: int = 16) -> np.ndarray:
    """Bricks standing on a studded baseplate (a stud every ``pitch`` px, each lit on one side and
    shadowed on the other) that lies on an oak table and runs out of the 800 x 600 frame."""
    w, h = 800, 600
    img = render(bricks, Style(width=w, height=h, table="oak", studs=True, shadow=0.0), seed=5).image.astype(np.float32)
    plate = np.zeros((h, w), np.uint8)
    cv2.fillPoly(plate, [np.round(cv2.boxPoints((center, (side, side), angle))).astype(np.int32)], 1)
    under = np.zeros((h, w), np.uint8)
    for b in bricks:
        cv2.fillPoly(under, [np.round(b.polygon()).astype(np.int32)], 1)
    studs = np.ones((h, w), np.float32)
    a, n = math.radians(angle), side // pitch
    for i in range(n):
        for j in range(n):
            u, v = (i + 0.5) * pitch - side / 2, (j + 0.5) * pitch - side / 2
            x, y = center[0] + u * math.cos(a) - v * math.sin(a), center[1] + u * math.sin(a) + v * math.cos(a)
            cv2.circle(studs, (round(x + 1.5), round(y + 1.5)), round(0.3 * pitch), 0.75, -1, cv2.LINE_AA)
            cv2.circle(studs, (round(x), round(y)), round(0.3 * pitch), 1.1, -1, cv2.LINE_AA)
    lin = srgb_to_linear(np.array(plate_rgb[::-1], np.float32) / 255.0)[None, None, :] * studs[:, :, None]
    keep = cv2.GaussianBlur((plate.astype(bool) & ~cv2.dilate(under, np.ones((3, 3), np.uint8)).astype(bool))
                            .astype(np.float32), (0, 0), 0.7)[:, :, None]
    img = img * (1 - keep) + linear_to_srgb(lin) * 255.0 * keep + np.random.default_rng(5).normal(0, 2, img.shape)
    return np.clip(img, 0, 255).astype(np.uint8)


BASEPLATE_BRICKS = [Block("rectangle", "red", (380, 260), (110, 55), 20.0),
                    Block("square", "blue", (520, 380), (70, 70), 5.0),
                    Block("rectangle", "white", (330, 420), (110, 55), -30.0),
                    Block("rectangle", "yellow", (120, 120), (100, 50), 60.0)]


@pytest.mark.parametrize(("plate", "center", "side", "angle"),
                         [((242, 205, 55), (560, 330), 520, -20.0), ((228, 205, 158), (520, 360), 560, 12.0),
                          ((35, 120, 65), (560, 330), 520, -20.0), ((160, 165, 169), (560, 330), 520, -20.0)])
def test_the_corners_of_a_baseplate_are_no_objects(plate: tuple[int, int, int], center: tuple[int, int], side: int,
                                                   angle: float) -> None:
    """A yellow, a tan, a green and a light-grey baseplate running out of the frame, bricks on it and beside it:
    the surface model takes the plate's middle for a surface but not its corner in the frame
    (the window is wider than the corner), so the corner stood out as an object of the plate's
    colour, a 240-260 x 285-320 px 'triangle' (before; on the tan plate two: the issue's "two
    yellow blobs that are parts of a baseplate"). A blob of the colour of the surface right
    beside it, not of the one under it, is a piece of that surface."""
    image = _on_a_baseplate(plate, center, side, angle, BASEPLATE_BRICKS)
    found = BlocksPerceiver().perceive(image)
    assert len(found.objects) == 4, [(o.shape, o.color, o.bbox) for o in found.objects]
    assert _names(BASEPLATE_BRICKS, image) == ["red", "blue", "white", "yellow"]


def _brick_seen_at_an_angle(w: int, h: int, side: tuple[int, int], stud_r: int, angle: float) -> np.ndarray:
    """The outline of a brick seen a little from the side: its top face, the side face the camera
    sees below it (``side``: how far the bottom edge lies from the top's, px), studs standing up
    past the top face's outline; a contour as cv2.findContours gives it."""
    m = np.zeros((500, 500), np.uint8)
    a = math.radians(angle)
    rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    top = np.array([[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2]]) @ rot.T + 250
    cv2.fillPoly(m, [cv2.convexHull(np.vstack([top, top + side]).astype(np.float32)).astype(np.int32)], 1)
    pitch = min(w, h) / 2
    for i in range(max(1, round(w / pitch))):
        for j in range(max(1, round(h / pitch))):
            p = np.array([(i + 0.5) * pitch - w / 2, (j + 0.5) * pitch - h / 2]) @ rot.T + 250 - 0.6 * np.array(side)
            cv2.circle(m, (int(p[0]), int(p[1])), stud_r, 1, -1)
    contours, _ = cv2.findContours(m, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    return max(contours, key=cv2.contourArea)


@pytest.mark.parametrize("size", [(200, 100), (100, 100), (300, 50), (150, 100)])
def test_a_brick_seen_at_an_angle_with_studs_has_a_brick_shape(size: tuple[int, int]) -> None:
    """Bricks of 2x4, 2x2, 1x6 and 2x3 proportions seen from above and a little from the side
    (their side face in view), studs bulging past the outline, turned 0-60 degrees: each is a
    square or a rectangle, never 'unknown' (the issue's ragged bricks; the second round's
    best-guess shape already holds this, kept here as a guard)."""
    for side in [(0, 0), (10, 25), (25, 40), (-30, 20)]:
        for stud_r in (0, 8, 14):
            for angle in (0.0, 25.0, 60.0):
                fit = fit_shape(_brick_seen_at_an_angle(*size, side, stud_r, angle))
                assert fit.shape in ("square", "rectangle"), (size, side, stud_r, angle, fit)
