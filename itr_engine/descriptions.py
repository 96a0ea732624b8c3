"""Words for a scene: where an object is, what it is, what the scene holds."""

from __future__ import annotations

from collections import Counter

from .scene import UNKNOWN, Scene, SceneObject
from .vocabulary import vocabulary

__all__ = ["describe", "distinct_count", "inventory", "position"]


def position(obj: SceneObject, scene: Scene) -> str:
    """Where ``obj`` is in the image, on a 3 x 3 grid: "top left", "middle", "bottom right"."""
    vocab = vocabulary()
    cx, cy = obj.center
    col = min(2, max(0, int(3 * cx / scene.width)))
    row = min(2, max(0, int(3 * cy / scene.height)))
    if row == 1 and col == 1:
        return vocab.centre
    if row == 1:
        return f"{vocab.rows[1]} {vocab.columns[col]}"
    if col == 1:
        return vocab.rows[row]
    return f"{vocab.rows[row]} {vocab.columns[col]}"


def _noun(shape: str, n: int = 1) -> str:
    word = "object" if shape == UNKNOWN else shape
    return word if n == 1 else f"{word}s"


def describe(obj: SceneObject, scene: Scene) -> str:
    """"the red square at top left"."""
    return f"the {obj.color} {_noun(obj.shape)} at {position(obj, scene)}"


def inventory(scene: Scene, ids: list[int] | None = None) -> str:
    """"2 red squares, 1 blue circle" for the objects ``ids`` (all by default)."""
    wanted = set(scene.ids if ids is None else ids)
    counts = Counter((o.color, o.shape) for o in scene.objects if o.id in wanted)
    if not counts:
        return "nothing"
    return ", ".join(f"{n} {color} {_noun(shape, n)}" for (color, shape), n in counts.most_common())


def distinct_count(scene: Scene) -> int:
    """How many objects are the only one of their colour and shape."""
    counts = Counter((o.color, o.shape) for o in scene.objects)
    return sum(1 for o in scene.objects if counts[(o.color, o.shape)] == 1)
