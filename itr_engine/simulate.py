"""A simulated person who knows which object they mean and answers truthfully.

How a person answers each kind of question is the kind's (``truthful``/``mistaken`` of
:class:`~itr_engine.inquiry.InquiryKind`); this module plays whole dialogues.
"""

from __future__ import annotations

import random
from typing import TYPE_CHECKING

from .inquiry.attribute import AttributeKind
from .inquiry.registry import find
from .prompts import Prompt, Result
from .reference.describe import describe_target, words_for
from .scene import Scene, SceneObject

if TYPE_CHECKING:
    from .session import Session

__all__ = ["describing_answer", "noisy_answer", "play", "truthful_answer"]


def truthful_answer(prompt: Prompt, target: SceneObject, scene: Scene) -> str:
    """What a person wanting ``target`` would type at ``prompt``."""
    kind = find(prompt.kind)
    return kind.truthful(prompt, target, scene) if kind is not None else ""


def noisy_answer(prompt: Prompt, target: SceneObject, scene: Scene, rng: random.Random, p: float) -> str:
    """Like :func:`truthful_answer`, but wrong with probability ``p`` (another shape or colour,
    the opposite yes/no, another option of a choice)."""
    truth = truthful_answer(prompt, target, scene)
    if p <= 0 or rng.random() >= p:
        return truth
    kind = find(prompt.kind)
    return kind.mistaken(prompt, truth, rng) if kind is not None else truth


#: A simulated person gives up ("quit") after this many answers: a flow may loop for ever
#: (a menu's "try again" after a search that cannot succeed), a person does not.
MAX_ANSWERS = 200


def _about_objects(prompt: Prompt) -> bool:
    """Whether ``prompt`` asks about the objects' attributes (where a description fits)."""
    return isinstance(find(prompt.kind), AttributeKind)


def describing_answer(target: SceneObject, scene: Scene) -> str:
    """A whole description of ``target`` in one breath ("the red mug on the left"), as few
    words as tell it apart (:mod:`itr_engine.reference.describe`)."""
    return words_for(describe_target(target, scene))


def play(session: Session, target: SceneObject, *, rng: random.Random | None = None, noise: float = 0.0,
         max_answers: int = MAX_ANSWERS, describes: bool = False) -> Result:
    """Answer as a person who wants ``target`` until the dialogue ends (each answer wrong with
    probability ``noise``), or say "quit" after ``max_answers``; the session's result. A
    person who ``describes`` answers the first question about the objects with a whole
    description of the target, then truthfully."""
    chance = rng or random.Random(0)
    answers = 0
    while not session.finished:
        answers += 1
        prompt = session.prompt
        if describes and _about_objects(prompt):
            describes = False
            text = describing_answer(target, session.scene)
        else:
            text = "quit" if answers > max_answers else noisy_answer(prompt, target, session.scene, chance, noise)
        session.answer(text)
    assert session.result is not None
    return session.result
