"""Helpers for tests and benchmarks: deterministic random scenes (no image needed)."""

from __future__ import annotations

import random

from .scene import Scene, SceneObject
from .vocabulary import vocabulary

__all__ = ["random_scene"]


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
