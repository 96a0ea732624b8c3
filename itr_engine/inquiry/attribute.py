"""Attribute questions: "What shape is it?", "What colour is it?" (one kind per attribute)."""

from __future__ import annotations

import random
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..prompts import Prompt
from ..scene import Scene, SceneObject
from ..vocabulary import Lexicon, vocabulary
from .base import Context, InquiryKind, KindName, Question, cases

if TYPE_CHECKING:
    from ..flow.spec import StateSpec
    from .narrowing import Guards

__all__ = ["FILTER_CASES", "FILTER_GUARDS", "AttributeKind"]

FILTER_GUARDS = frozenset({"always", "found", "none_found", "unique", "ambiguous"})
FILTER_CASES = cases(("found, one left", "found unique"), ("found, several left", "found ambiguous"),
                     ("nothing matched", "none_found"))


@dataclass(frozen=True)
class AttributeKind(InquiryKind):
    """An open question about one attribute of the objects; the answer keeps those with
    that value. ``lexicon`` names the vocabulary's word list for the values."""

    lexicon: str = ""
    guards: frozenset[str] = FILTER_GUARDS
    cases: tuple[tuple[str, frozenset[str]], ...] = FILTER_CASES
    keys: frozenset[str] = frozenset({"scope"})

    @property
    def attribute(self) -> str:
        return str(self.name)

    def values(self) -> Lexicon:
        lexicon: Lexicon = getattr(vocabulary(), self.lexicon)
        return lexicon

    def question(self, ctx: Context, state: StateSpec) -> Question:
        return Question(known=", ".join(self.values()))

    def read(self, ctx: Context, state: StateSpec, q: Question, text: str) -> str | None:
        from ..answers import hear

        return hear(text, self.values()).value

    def keep(self, ctx: Context, pool: list[int], value: str) -> Guards:
        """Narrow to the objects of ``pool`` whose attribute is ``value``; remember the value."""
        ctx.narrowing.slots[self.attribute] = value
        return ctx.narrowing.filter_to([i for i in pool if getattr(ctx.scene.by_id(i), self.attribute) == value])

    def apply(self, ctx: Context, state: StateSpec, q: Question, value: str) -> Guards:
        pool = ctx.scene.ids if state.scope == "scene" else ctx.narrowing.candidates
        return self.keep(ctx, pool, value)

    def truthful(self, prompt: Prompt, target: SceneObject, scene: Scene) -> str:
        return str(getattr(target, self.attribute))

    def mistaken(self, prompt: Prompt, truth: str, rng: random.Random) -> str:
        return rng.choice([n for n in self.values() if n != truth])


SHAPE = AttributeKind(KindName("shape"), lexicon="shapes")
COLOR = AttributeKind(KindName("color"), lexicon="colors")
