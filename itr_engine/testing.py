"""Helpers for tests and benchmarks: deterministic random scenes (no image needed): the
thesis' blocks (:func:`random_scene`) and kitchen tables (:func:`kitchen_scene`)."""

from __future__ import annotations

import random
from functools import lru_cache
from importlib import resources
from typing import Any, cast

from .scene import Scene, SceneObject
from .vocabulary import vocabulary
from .yaml12 import load_yaml12

__all__ = ["kitchen_categories", "kitchen_scene", "random_scene"]


def random_scene(seed: int, n: int, width: int = 640, height: int = 480) -> Scene:
    """A deterministic scene of ``n`` blocks on a grid (no overlaps), for dialogue benchmarks."""
    rng = random.Random(seed)
    vocab = vocabulary()
    cols, rows = 6, 4
    cells = rng.sample(range(cols * rows), n)
    cw, ch = width // cols, height // rows
    objects = []
    for i, cell in enumerate(cells):
        x, y = (cell % cols) * cw, (cell // cols) * ch
        w, h = rng.randint(cw // 3, cw - 8), rng.randint(ch // 3, ch - 8)
        objects.append(SceneObject(id=i, shape=rng.choice(list(vocab.shapes)[:3]),
                                   color=rng.choice(list(vocab.colors)[:6]),
                                   bbox=(x + rng.randint(0, cw - w), y + rng.randint(0, ch - h), w, h)))
    return Scene(width=width, height=height, objects=objects)


@lru_cache(maxsize=1)
def kitchen_categories() -> dict[str, Any]:
    """The kitchen objects of ``data/kitchen.yaml``: category -> weight, colours, materials, size."""
    text = resources.files("itr_engine").joinpath("data/kitchen.yaml").read_text("utf-8")
    data: dict[str, Any] = cast(dict[str, Any], load_yaml12(text))["categories"]
    return data


def kitchen_scene(seed: int, n: int, width: int = 640, height: int = 480) -> Scene:
    """A deterministic kitchen table of ``n`` objects (at most 20) seen from above: categories as
    often as in the thesis' Appendix B, each with a colour and a material it comes in, sized
    as it would be (``data/kitchen.yaml``), on a 5 x 4 grid so none overlap. The objects carry
    ``category``, ``color`` and ``material``, not ``shape``: what a detector and a colour
    measurement give."""
    rng = random.Random(seed)
    kinds = kitchen_categories()
    names = list(kinds)
    weights = [kinds[k]["weight"] for k in names]
    cols, rows = 5, 4
    cw, ch = width // cols, height // rows
    objects = []
    for i, cell in enumerate(rng.sample(range(cols * rows), n)):
        name = rng.choices(names, weights)[0]
        kind = kinds[name]
        (w0, w1), (h0, h1) = kind["size"]
        w = rng.randint(w0, w1)
        h = rng.randint(h0, h1) if kind.get("long") else round(w * rng.uniform(0.92, 1.08))  # round things
        if kind.get("long") and rng.random() < 0.5:
            w, h = h, w
        w, h = w * width // 640, h * height // 480
        w, h = min(w, cw - 4), min(h, ch - 4)
        colors = kind["colors"]
        color = rng.choices(colors, [2.0] + [1.0] * (len(colors) - 1))[0]
        x, y = (cell % cols) * cw, (cell // cols) * ch
        objects.append(SceneObject(id=i, bbox=(x + rng.randint(0, cw - w), y + rng.randint(0, ch - h), w, h),
                                   attributes={"category": name, "color": color,
                                               "material": rng.choice(kind["material"])}))
    return Scene(width=width, height=height, objects=objects)
