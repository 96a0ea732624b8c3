"""Location questions: "Is it on the left?", halving the region the candidates are in."""

from __future__ import annotations

import random
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..geometry import Region, halves, inside
from ..prompts import Prompt
from ..scene import Scene, SceneObject
from ..vocabulary import vocabulary
from .base import Context, InquiryKind, KindName, Question, cases, yes_no_mistake

if TYPE_CHECKING:
    from ..flow.spec import StateSpec
    from .narrowing import Guards

__all__ = ["LOCATION", "LocationKind", "side_question"]


def side_question(side: str, asked: Region, other: Region, locale: str, **placeholders: str) -> Question:
    """A yes/no question about the region ``asked`` (on ``side``); ``other`` is the rest.
    ``{side}`` is the side's word in ``locale`` ("izquierda"), ``{where}`` the phrase ("a la
    izquierda", "on the left")."""
    from ..descriptions import side_word, where, word

    opposite = vocabulary().opposite[side]
    known = (word("yes", locale), word("no", locale), side_word(side, locale), side_word(opposite, locale))
    return Question({"side": side_word(side, locale), "where": where(side, locale), **placeholders},
                    region=asked, other=other, known=", ".join(known), side=side)


@dataclass(frozen=True)
class LocationKind(InquiryKind):
    """A yes/no question whether the object is in one half of the current region; the
    state's ``split`` gives the axes to alternate (x: left/right, y: top/bottom)."""

    guards: frozenset[str] = frozenset(["always", "yes", "no", "found", "none_found", "unique", "ambiguous"])
    cases: tuple[tuple[str, frozenset[str]], ...] = cases(
        ("yes, one left", "yes found unique"), ("yes, several left", "yes found ambiguous"),
        ("yes, none there", "yes none_found"), ("no, one left", "no found unique"),
        ("no, several left", "no found ambiguous"), ("no, none there", "no none_found"))
    keys: frozenset[str] = frozenset({"split"})
    placeholders: frozenset[str] = frozenset({"side", "where"})

    def question(self, ctx: Context, state: StateSpec) -> Question:
        n = ctx.narrowing
        axis = state.split[n.split_step % len(state.split)]
        asked, other = halves(n.region, axis)
        return side_question("left" if axis == "x" else "top", asked, other, ctx.locale)

    def read(self, ctx: Context, state: StateSpec, q: Question, text: str) -> str | None:
        from ..answers import hear

        vocab = vocabulary(ctx.locale)
        return hear(text, vocab.side_lexicon(q.side), vocab=vocab).value

    def apply(self, ctx: Context, state: StateSpec, q: Question, value: str) -> Guards:
        assert q.region is not None and q.other is not None
        n = ctx.narrowing
        yes = value == "yes"
        half = q.region if yes else q.other
        n.split_step += 1
        matches = [i for i in n.candidates if inside(ctx.scene.by_id(i).center, half)]
        guards = n.filter_to(matches)
        if matches:
            n.region = half
        return {**guards, "yes": yes, "no": not yes}

    def truthful(self, prompt: Prompt, target: SceneObject, scene: Scene) -> str:
        assert prompt.region is not None
        x0, y0, x1, y1 = prompt.region
        return "yes" if inside(target.center, (float(x0), float(y0), float(x1), float(y1))) else "no"

    def mistaken(self, prompt: Prompt, truth: str, rng: random.Random) -> str:
        return yes_no_mistake(truth)


LOCATION = LocationKind(KindName("location"))
