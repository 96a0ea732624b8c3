"""The scene generator: deterministic, truthful, and the thesis figures as the thesis counts them."""

from __future__ import annotations

from collections import Counter
from dataclasses import replace

import numpy as np

from itr_engine.perception.generate import Block, Style, figure_scene, generate_scene, render


def test_same_seed_same_scene_other_seed_other_scene() -> None:
    a, b, c = generate_scene(5), generate_scene(5), generate_scene(6)
    assert np.array_equal(a.image, b.image) and a.truth.to_dict() == b.truth.to_dict()
    assert not np.array_equal(a.image, c.image)


def test_truth_is_what_is_visible() -> None:
    blocks = [Block("rectangle", "green", (300.0, 240.0), (200.0, 60.0)),
              Block("square", "blue", (230.0, 240.0), (80.0, 80.0))]  # covers the left of the green one
    g = render(blocks, Style(jpeg=None, noise=0.0), seed=1)
    green, blue = g.truth.objects
    assert g.visible[1] == 1.0 and 0.5 < g.visible[0] < 0.9
    assert green.bbox[0] >= 265  # the hidden part is not in the bbox
    assert green.alpha == 1 and blue.alpha == 1  # each touches one other object


def test_alpha_follows_contacts() -> None:
    blocks = [Block("square", "red", (320.0, 240.0), (80.0, 80.0)),
              Block("square", "blue", (400.0, 240.0), (80.0, 80.0)),  # touches red
              Block("square", "green", (240.0, 240.0), (80.0, 80.0)),  # touches red: red has two contacts
              Block("circle", "pink", (100.0, 80.0), (80.0, 80.0)),  # free
              Block("circle", "white", (630.0, 400.0), (80.0, 80.0))]  # cut by the border
    g = render(blocks, Style(), seed=2)
    alphas = [o.alpha for o in g.truth.objects]
    assert alphas == [4, 1, 1, 0, 1]


def test_figures_have_the_thesis_counts() -> None:
    f23 = figure_scene("figure23").truth.objects
    assert Counter(o.color for o in f23) == {"red": 3, "blue": 2, "green": 1}
    assert Counter(o.shape for o in f23) == {"rectangle": 3, "square": 2, "circle": 1}
    f26 = figure_scene("figure26").truth.objects
    assert Counter(o.color for o in f26) == {"purple": 2, "yellow": 1, "green": 4, "blue": 1, "red": 3}
    assert Counter(o.shape for o in f26) == {"circle": 2, "rectangle": 6, "square": 3}
    hidden = [o for o in f26 if o.color == "green" and o.alpha == 4]
    assert len(hidden) == 1


def test_sizes_scale_with_the_image() -> None:
    g = generate_scene(4, width=1280, height=720)
    assert g.image.shape == (720, 1280, 3)
    assert all(o.bbox[0] + o.bbox[2] <= 1280 for o in g.truth.objects)


def test_photo_like_scenes_have_what_photos_have() -> None:
    """``photo=True``: a warm or cool illuminant, a second surface in some scenes, bricks with
    studs, low-contrast blocks; the other scenes are drawn exactly as before seed by seed
    (their tables are never the photo-only ones)."""
    from itr_engine.perception.generate import scene_colors

    styles = [generate_scene(10_000 + i, photo=True).style for i in range(12)]
    assert all(s.studs for s in styles)
    assert {s.illuminant for s in styles} > {(1.0, 1.0, 1.0)}
    assert any(s.second_table is not None for s in styles) and any(s.second_table is None for s in styles)
    photo_only = {t for t, spec in scene_colors()["tables"].items() if spec.get("photo")}
    assert photo_only and not {generate_scene(10_000 + i).style.table for i in range(30)} & photo_only
    plain = generate_scene(10_003, n=4)
    again = generate_scene(10_003, n=4)
    assert np.array_equal(plain.image, again.image) and not plain.style.studs
    warm = generate_scene(10_003, n=4, style=replace(plain.style, illuminant=(1.0, 0.67, 0.40)))
    b, g, r = (float(warm.image[..., c].mean() / max(plain.image[..., c].mean(), 1)) for c in range(3))
    assert r > g > b  # the tungsten cast reaches the pixels
