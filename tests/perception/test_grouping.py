"""Segmentation geometry first (perception/grouping.py): a colour boundary inside a blob is a
cut between two objects only where it is a cut of the blob's shape too, or where both sides
are good block shapes by themselves."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from itr_engine.perception.blocks import BlocksPerceiver

PHOTOS2 = Path(__file__).resolve().parents[1] / "data" / "photos2"
TABLE = (170, 175, 178)  # BGR: a light grey table
RED, YELLOW, BLUE = (30, 30, 200), (40, 210, 230), (190, 80, 30)


def _ball_of_panels() -> np.ndarray:
    """A ball seen from the side: red, with a yellow lune down its middle and a blue one on its left."""
    img = np.full((480, 640, 3), TABLE, np.uint8)
    ball = np.zeros((480, 640), np.uint8)
    cv2.circle(ball, (320, 240), 90, 1, -1)
    panels = np.zeros_like(img)
    panels[:] = RED
    cv2.ellipse(panels, (330, 240), (28, 95), 0, 0, 360, YELLOW, -1)
    cv2.ellipse(panels, (250, 240), (30, 95), 0, 0, 360, BLUE, -1)
    img[ball.astype(bool)] = panels[ball.astype(bool)]
    return img


def test_a_ball_of_coloured_panels_is_one_object() -> None:
    """The three panels' union is convex and none of them (lunes) is a block shape by itself:
    one circle, named by its largest colour, the others its alternatives (before: three
    objects, a red triangle, a blue triangle and a yellow rectangle)."""
    found = BlocksPerceiver().perceive(_ball_of_panels()).objects
    assert len(found) == 1
    ball = found[0]
    assert ball.shape == "circle" and ball.color == "red"
    colours = ball.alternatives["color"]
    assert set(colours) == {"red", "yellow", "blue"} and next(iter(colours)) == "red"
    assert sum(colours.values()) <= 1.0


def test_blocks_of_two_colours_side_by_side_stay_two() -> None:
    """A red square against a blue rectangle along a whole side: their union is convex (a
    rectangle), but each is a good block shape by itself, so the colour boundary is a cut; a
    red ball against a blue one (a concavity at each end of their boundary) is two; and so is a
    yellow disc lying over a pink one, whose visible crescent is a body beside it, no strip."""
    img = np.full((480, 640, 3), TABLE, np.uint8)
    cv2.rectangle(img, (100, 150), (199, 249), RED, -1)
    cv2.rectangle(img, (200, 150), (399, 249), BLUE, -1)
    found = sorted(BlocksPerceiver().perceive(img).objects, key=lambda o: o.bbox[0])
    assert [(o.shape, o.color) for o in found] == [("square", "red"), ("rectangle", "blue")]
    img = np.full((480, 640, 3), TABLE, np.uint8)
    cv2.circle(img, (250, 240), 70, RED, -1)
    cv2.circle(img, (385, 240), 70, BLUE, -1)
    found = sorted(BlocksPerceiver().perceive(img).objects, key=lambda o: o.bbox[0])
    assert [(o.shape, o.color) for o in found] == [("circle", "red"), ("circle", "blue")]
    img = np.full((480, 640, 3), TABLE, np.uint8)
    cv2.circle(img, (330, 230), 45, (180, 110, 240), -1)
    cv2.circle(img, (310, 250), 36, YELLOW, -1)
    found = BlocksPerceiver().perceive(img).objects
    assert sorted(o.color for o in found) == ["pink", "yellow"]
    assert next(o.shape for o in found if o.color == "yellow") == "circle"


def test_one_colour_over_two_objects_is_cut_at_its_concavities() -> None:
    """iitp_prisms_cube (development half): the navy cube and the shaded face of the yellow prism
    behind it are both dark, one colour piece, which no neck of its distance transform parts;
    the straight cut between its two deepest concavities parts two hues (navy, dark yellow),
    and the cube is an object of its own (before: one 344 x 374 px 'black' blob of both)."""
    img = cv2.imread(str(PHOTOS2 / "iitp_prisms_cube.jpg"))
    holding = [o for o in BlocksPerceiver().perceive(img).objects
               if o.bbox[0] <= 575 < o.bbox[0] + o.bbox[2] and o.bbox[1] <= 400 < o.bbox[1] + o.bbox[3]]
    assert len(holding) == 1
    x, _, w, _ = holding[0].bbox
    assert x >= 420 and w <= 300  # the cube spans x 435-705 px


def test_the_contact_shadows_along_a_ragged_ball_are_part_of_it() -> None:
    """iitp_wool_sphere (development half): the yellow ball of wool on a grey cloth, whose
    ragged outline fits no shape surely, has dark strips of contact shadow along its foot (at
    most 0.3 of its thickness); with them its union is nearly convex (a dent of 0.12-0.24 of
    its radius), and they are part of it (before: two 'brown' objects beneath it)."""
    img = cv2.imread(str(PHOTOS2 / "iitp_wool_sphere.jpg"))
    right = [o for o in BlocksPerceiver().perceive(img).objects if o.center[0] > 480]
    assert [o.color for o in right] == ["yellow"]
