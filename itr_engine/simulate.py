"""A simulated person who knows which object they mean and answers truthfully."""

from __future__ import annotations

from .inquiries import inside
from .prompts import Prompt
from .scene import Scene, SceneObject

__all__ = ["truthful_answer"]


def truthful_answer(prompt: Prompt, target: SceneObject, scene: Scene) -> str:
    """What a person wanting ``target`` would type at ``prompt``."""
    kind = prompt.kind
    if kind == "shape":
        return target.shape
    if kind == "color":
        return target.color
    if kind == "location":
        assert prompt.region is not None
        return "yes" if inside(target.center, tuple(float(v) for v in prompt.region)) else "no"  # type: ignore[arg-type]
    if kind == "confirm":
        return "yes" if prompt.highlight == target.id else "no"
    if kind == "choose":
        for option in prompt.options:
            if option.object_id == target.id:
                return option.key
        return "none"
    if kind == "menu":
        return prompt.options[0].key if prompt.options else "0"
    return ""
