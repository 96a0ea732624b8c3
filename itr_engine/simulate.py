"""A simulated person who knows which object they mean and answers truthfully."""

from __future__ import annotations

import random
from typing import TYPE_CHECKING

from .inquiries import inside
from .prompts import Prompt, Result
from .scene import Scene, SceneObject
from .vocabulary import vocabulary

if TYPE_CHECKING:
    from .session import Session

__all__ = ["noisy_answer", "play", "truthful_answer"]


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


def noisy_answer(prompt: Prompt, target: SceneObject, scene: Scene, rng: random.Random, p: float) -> str:
    """Like :func:`truthful_answer`, but wrong with probability ``p`` (another shape or colour,
    the opposite yes/no, another option of a choice)."""
    truth = truthful_answer(prompt, target, scene)
    if p <= 0 or rng.random() >= p:
        return truth
    vocab = vocabulary()
    if prompt.kind in ("shape", "color"):
        names = [n for n in (vocab.shapes if prompt.kind == "shape" else vocab.colors) if n != truth]
        return rng.choice(names)
    if prompt.kind in ("location", "confirm"):
        return "no" if truth == "yes" else "yes"
    if prompt.kind == "choose":
        keys = [o.key for o in prompt.options if o.key != truth] + (["none"] if truth != "none" else [])
        return rng.choice(keys) if keys else truth
    return truth


#: A simulated person gives up ("quit") after this many answers: a flow may loop for ever
#: (a menu's "try again" after a search that cannot succeed), a person does not.
MAX_ANSWERS = 200


def play(session: Session, target: SceneObject, *, rng: random.Random | None = None, noise: float = 0.0,
         max_answers: int = MAX_ANSWERS) -> Result:
    """Answer as a person who wants ``target`` until the dialogue ends (each answer wrong with
    probability ``noise``), or say "quit" after ``max_answers``; the session's result."""
    chance = rng or random.Random(0)
    answers = 0
    while not session.finished:
        answers += 1
        text = "quit" if answers > max_answers else noisy_answer(session.prompt, target, session.scene, chance, noise)
        session.answer(text)
    assert session.result is not None
    return session.result
