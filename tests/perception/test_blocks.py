"""The `blocks` backend: accuracy on generated scenes, the bundled scenes, rotations, real photos."""

from __future__ import annotations

import json
import math

import pytest

from itr_engine import Scene
from itr_engine.bench.photos import bench_photos
from itr_engine.perception.blocks import BlocksPerceiver
from itr_engine.perception.evaluate import Score, match, score_scene
from itr_engine.perception.generate import Block, Style, generate_scene, render

from ..helpers import FC, SCENES

PERCEIVER = BlocksPerceiver()


def test_accuracy_on_generated_scenes_apart() -> None:
    total = Score()
    for seed in range(30):  # test seeds; the benchmark uses seeds from 10000
        g = generate_scene(seed, border=0.1)
        total.add(score_scene(g.truth, PERCEIVER.perceive(g.image), g.visible))
    assert total.truth > 150
    assert total.precision >= 0.98 and total.recall >= 0.98, total.summary()
    assert total.shape_accuracy >= 0.98 and total.color_accuracy >= 0.98, total.summary()
    assert total.alpha_accuracy >= 0.95, total.summary()


def test_touching_blocks_are_mostly_split() -> None:
    total = Score()
    for seed in range(30, 45):
        g = generate_scene(seed, touching=0.3, border=0.1)
        total.add(score_scene(g.truth, PERCEIVER.perceive(g.image), g.visible))
    assert total.recall >= 0.85 and total.precision >= 0.9, total.summary()
    assert total.shape_accuracy >= 0.95 and total.color_accuracy >= 0.98, total.summary()


@pytest.mark.parametrize("name", sorted(p.stem for p in SCENES.glob("*.jpg")))
def test_bundled_scenes(name: str) -> None:
    truth = Scene.load(SCENES / f"{name}.json")
    data = json.loads((SCENES / f"{name}.json").read_text())
    found = PERCEIVER.perceive(SCENES / data["image"])
    visible = [o.get("visible", 1.0) for o in data["objects"]]
    s = score_scene(truth, found, visible)
    assert s.shape_ok == s.visible and s.color_ok == s.visible, s.summary()
    if "touching" in data.get("description", ""):  # piles: blocks of one colour lying over each other merge
        assert s.recall >= 0.6 and s.precision >= 0.8, s.summary()
    else:
        assert s.recall == 1.0 and s.precision == 1.0, s.summary()


def test_figure23_the_red_square_is_the_only_red_square() -> None:
    found = PERCEIVER.perceive(SCENES / "figure23.jpg")
    assert sorted((o.shape, o.color) for o in found.objects) == sorted(
        [("rectangle", "red"), ("rectangle", "red"), ("rectangle", "blue"), ("square", "red"),
         ("square", "blue"), ("circle", "green")])


def test_figure26_the_hidden_green_rectangle_is_found_as_occluded() -> None:
    found = PERCEIVER.perceive(SCENES / "figure26.jpg")
    hidden = [o for o in found.objects if o.color == "green" and o.alpha == 4]
    assert len(hidden) == 1
    assert 280 <= hidden[0].center[0] <= 360


@pytest.mark.parametrize("shape", ["square", "rectangle", "triangle"])
def test_shape_is_rotation_invariant(shape: str) -> None:
    size = (150.0, 70.0) if shape == "rectangle" else (100.0, 100.0)
    for angle in range(0, 180, 15):
        blocks = [Block(shape, "blue", (320.0, 240.0), size, float(angle))]
        g = render(blocks, Style(table="oak", light=(1.0, 0.3, 45.0)), seed=angle)
        found = PERCEIVER.perceive(g.image)
        assert [(o.shape, o.color) for o in found.objects] == [(shape, "blue")], angle


def test_uneven_light_and_strong_shadow() -> None:
    blocks = [Block("circle", "white", (160.0, 240.0), (100.0, 100.0)),
              Block("square", "grey", (320.0, 240.0), (90.0, 90.0), 20.0),
              Block("rectangle", "black", (490.0, 240.0), (140.0, 60.0), 70.0)]
    style = Style(table="concrete", light=(0.95, 0.6, 0.0), vignette=0.3, shadow=0.25,
                  shadow_offset=(10.0, 12.0), noise=4.0, blur=1.0, jpeg=70)
    found = PERCEIVER.perceive(render(blocks, style, seed=5).image)
    assert sorted((o.shape, o.color) for o in found.objects) == [
        ("circle", "white"), ("rectangle", "black"), ("square", "grey")]


def test_coordinates_scale_back_for_large_images() -> None:
    g = generate_scene(11, width=1280, height=960)
    found = PERCEIVER.perceive(g.image)
    assert (found.width, found.height) == (1280, 960)
    assert len(match(g.truth, found)) == len(g.truth.objects)
    for t, f in match(g.truth, found):
        assert math.dist(t.center, f.center) < 6


def test_real_lego_photos_are_reported_not_hidden() -> None:
    """Four real photos, labelled by hand (tests/data/fc_reference/lego_labels.yaml).

    The numbers are what `itr bench perception --photos` reports; this guards them against
    regressions: 15 of 15 bricks found, 15 shapes and 14 colours right, 1 false detection
    (a sliver of the chair at the top left of lego_image_605). Before the local surface model,
    the hull rectangles and the palette's LEGO colours: 12 found, 8 shapes, 6 colours, 4 false;
    before the guessed shapes, the dark green and the exposure: 14 shapes, 13 colours (the round
    brick 'unknown', the dark green one 'brown')."""
    r = bench_photos(FC / "lego_labels.yaml", backends=["blocks"], dialogue=False)["blocks"]
    assert r["bricks"] == 15
    assert r["found"] >= 15 and r["shape_ok"] >= 15 and r["color_ok"] >= 14
    assert r["false_positives"] <= 1


def test_two_surfaces_and_their_edge_are_not_objects() -> None:
    """A board on a floor: two surfaces, each textured; the blocks on both are found, and
    neither the second surface nor the edge between them is an object."""
    import cv2
    import numpy as np

    rng = np.random.default_rng(3)
    img = np.empty((480, 640, 3), np.uint8)
    img[:, :400] = (70, 130, 200)  # a warm wooden board (BGR)
    img[:, 400:] = (190, 190, 185)  # a light grey floor
    grain = rng.normal(0, 6, (480, 640, 1)).repeat(3, axis=2)
    img = np.clip(img + cv2.GaussianBlur(grain, (0, 0), 2).astype(np.float32) * 1.5, 0, 255).astype(np.uint8)
    blocks = [((80, 100), (60, 60), (40, 40, 200)), ((250, 300), (90, 45), (200, 80, 20)),
              ((480, 120), (50, 50), (30, 160, 30)), ((520, 330), (70, 40), (40, 200, 230))]
    for (x, y), (w, h), color in blocks:
        cv2.rectangle(img, (x, y), (x + w, y + h), color, thickness=-1)
    found = PERCEIVER.perceive(img)
    assert len(found.objects) == len(blocks), [(o.bbox, o.shape, o.color) for o in found.objects]
    assert sorted(o.color for o in found.objects) == ["blue", "green", "red", "yellow"]


def test_the_palette_names_the_bricks_of_real_photos() -> None:
    """The colour at the middle of each hand-labelled brick (a 13 x 13 median, no
    segmentation involved) takes its label's name for 14 of the 15 bricks; the one left is a
    blue-violet round brick called purple by its labeller and blue here (hue 296 in L*a*b*,
    bluer than a pure blue's)."""
    import cv2
    import numpy as np

    from itr_engine.perception.colorspace import to_lab
    from itr_engine.perception.palette import palette
    from itr_engine.yaml12 import load_yaml12

    pal, right, wrong = palette(), 0, []
    for name, spec in load_yaml12((FC / "lego_labels.yaml").read_text("utf-8")).items():
        bgr = cv2.imread(str(FC / name)).astype(np.float32)
        for brick in spec["bricks"]:
            x, y = brick["at"]
            rgb = np.median(bgr[y - 6:y + 7, x - 6:x + 7].reshape(-1, 3), axis=0)[::-1] / 255.0
            said = pal.name(to_lab(rgb.reshape(1, 3).astype(np.float32)))
            if said == brick["color"] or said in brick.get("also", []):
                right += 1
            else:
                wrong.append((name, brick["note"], said))
    assert right >= 14, wrong


def test_the_shipped_colour_name_table_is_the_palettes_own() -> None:
    """data/palette_lut.npz must be made from data/palette.yaml as it is now; if this fails,
    run 'python -m itr_engine.perception.palette' to write it again."""
    from dataclasses import replace

    import numpy as np

    from itr_engine.perception.palette import palette

    p = palette()
    assert np.array_equal(p.lut, p.compute_lut())
    stale = replace(p, digest="other")
    assert np.array_equal(stale.lut, p.compute_lut())  # a table of another palette is not used


@pytest.mark.parametrize(("second", "edge"), [("walnut", (45.0, 0.85)), ("board", (45.0, 0.85)),
                                              ("walnut", (-45.0, 0.85)), ("walnut", (20.0, 0.9))])
def test_a_wedge_of_a_second_surface_at_the_frame_is_no_object(second: str, edge: tuple[float, float]) -> None:
    """A corner of the picture that is another surface (a dark or a white board beyond a line) is
    narrower than the surface model's window, which takes the first surface there; the wedge
    is the colour of the second surface seen elsewhere, so it is not an object (it was two
    "triangles" in each of these scenes)."""
    from itr_engine.perception.generate import Block, Style, render

    blocks = [Block("square", "red", (150, 150), (70, 70)), Block("circle", "blue", (330, 200), (80, 80)),
              Block("rectangle", "yellow", (200, 360), (110, 55))]
    g = render(blocks, Style(table="oak", second_table=second, second_edge=edge, studs=True), seed=7)
    found = BlocksPerceiver().perceive(g.image)
    assert len(found.objects) == 3 and len(match(g.truth, found)) == 3
