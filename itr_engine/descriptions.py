"""Words for a scene: where an object is, what it is, what the scene holds."""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping
from typing import Any

from .scene import UNKNOWN, Scene, SceneObject
from .vocabulary import vocabulary

__all__ = ["describe", "distinct_count", "inventory", "position", "prompt_values", "what_it_is"]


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


def _what(obj: SceneObject) -> str:
    """What the object is called: its category ("mug"), else its shape ("square"), else "object"."""
    for name in ("category", "shape"):
        if obj.attribute(name) != UNKNOWN:
            return obj.attribute(name)
    return "object"


def _noun(word: str, n: int = 1) -> str:
    """``word``, or its plural for ``n`` != 1 (the vocabulary's, else English's regular one)."""
    if n == 1:
        return word
    words = vocabulary().values["category"].get(word, ())
    if len(words) > 1:
        return words[1]
    return f"{word}es" if word.endswith(("s", "x", "ch", "sh")) else f"{word}s"


def what_it_is(obj: SceneObject) -> str:
    """"red mug", "red square", "mug" (no colour known), "object"."""
    return f"{obj.color} {_what(obj)}" if obj.color != UNKNOWN else _what(obj)


def describe(obj: SceneObject, scene: Scene) -> str:
    """"the red square at top left", "the red mug at top left" for an object of a category."""
    return f"the {what_it_is(obj)} at {position(obj, scene)}"


def inventory(scene: Scene, ids: list[int] | None = None) -> str:
    """"2 red squares, 1 blue circle" (or "2 red mugs") for the objects ``ids`` (all by default)."""
    wanted = set(scene.ids if ids is None else ids)
    counts = Counter((o.color, _what(o)) for o in scene.objects if o.id in wanted)
    if not counts:
        return "nothing"
    return ", ".join(f"{n} {color + ' ' if color != UNKNOWN else ''}{_noun(word, n)}"
                     for (color, word), n in counts.most_common())


def distinct_count(scene: Scene) -> int:
    """How many objects are the only one of their colour and shape."""
    counts = Counter((o.color, o.shape) for o in scene.objects)
    return sum(1 for o in scene.objects if counts[(o.color, o.shape)] == 1)


def prompt_values(scene: Scene, candidates: list[int], slots: Mapping[str, str], numbers: Mapping[str, Any],
                  questions: int, locale: str) -> dict[str, str]:
    """The placeholders every prompt may use: the numbers, the slots (``{shape}``, ``{color}``),
    ``{asked}`` ("3 questions"), ``{candidates}``, ``{inventory}``, ``{distinct}``, ``{object}``."""
    from .phrases import count_of

    first = candidates[0] if candidates else None
    values = {k: str(v) for k, v in numbers.items()}
    values.update({
        "asked": count_of(questions, "question", locale),
        "shape": slots.get("shape", ""), "color": slots.get("color", ""),
        "candidates": inventory(scene, candidates), "inventory": inventory(scene),
        "distinct": str(distinct_count(scene)),
        "object": describe(scene.by_id(first), scene) if first is not None else "",
    })
    return values
