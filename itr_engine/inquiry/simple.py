"""Kinds that ask nothing of the scene: ``confirm`` ("is this it?"), ``say`` and ``subflow``."""

from __future__ import annotations

import random
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..answers import hear, words
from ..descriptions import word
from ..flow.names import RESETS
from ..flow.spec import KindOptions
from ..prompts import Prompt
from ..scene import Scene, SceneObject
from ..vocabulary import vocabulary
from .base import Context, Description, InquiryKind, KindName, Meaning, Question, cases, yes_no_mistake
from .description import correct, corrects_to, read_description

if TYPE_CHECKING:
    from ..flow.keys import StateKeys
    from ..flow.spec import StateSpec
    from .narrowing import Guards

__all__ = ["CONFIRM", "SAY", "SUBFLOW", "ConfirmKind", "SayKind", "SayOptions"]


@dataclass(frozen=True)
class ConfirmKind(InquiryKind):
    """Highlights the first candidate and asks "is this it?"; a "no" rejects it. In a flow that
    takes descriptions, a correction ("no, I meant the blue one", "the other mug") is a "no"
    too, and says where to look next (:func:`~.description.correct`)."""

    guards: frozenset[str] = frozenset({"always", "yes", "no"})
    cases: tuple[tuple[str, frozenset[str]], ...] = cases(("yes", "yes"), ("no", "no"))
    counted: bool = False
    takes_descriptions: bool = True  # a correction: "no, I meant the blue one"

    def question(self, ctx: Context, state: StateSpec) -> Question:
        candidates = ctx.narrowing.candidates

        return Question(highlight=candidates[0] if candidates else None,
                        known=f"{word('yes', ctx.locale)}, {word('no', ctx.locale)}")

    def read(self, ctx: Context, state: StateSpec, q: Question, text: str) -> Meaning | None:
        yes_no = vocabulary(ctx.locale).yes_no
        plain = hear(text, yes_no, vocab=vocabulary(ctx.locale)).value
        if plain == "yes":
            return plain
        said = words(text)  # "no, la azul": the "no" answers the question, the rest corrects
        rest = said[1:] if said and said[0] in yes_no["no"] else said
        value = read_description(ctx, " ".join(rest), "", plain)
        shown = [q.highlight] if q.highlight is not None else None
        if plain is None and isinstance(value, Description) and corrects_to(ctx, value, exactly=True) == shown:
            return "yes"  # "the black one" about the black fork shown: that one
        return value

    def apply(self, ctx: Context, state: StateSpec, q: Question, value: Meaning) -> Guards:
        if value != "yes" and q.highlight is not None:
            ctx.narrowing.rejected.append(q.highlight)
        if isinstance(value, Description):
            correct(ctx, value)
        return {"yes": value == "yes", "no": value != "yes"}

    def truthful(self, prompt: Prompt, target: SceneObject, scene: Scene) -> str:
        return "yes" if prompt.highlight == target.id else "no"

    def mistaken(self, prompt: Prompt, truth: str, rng: random.Random) -> str:
        return yes_no_mistake(truth)


@dataclass(frozen=True)
class SayOptions(KindOptions):
    """``reset``: start the inquiry again as the state is reached (:data:`~itr_engine.flow.names.RESETS`:
    ``all``, ``last`` answer undone, ``everything``, the rejections too)."""

    reset: str | None = None


@dataclass(frozen=True)
class SayKind(InquiryKind):
    """Says its prompt and moves on; ``reset`` may start the inquiry again."""

    keys: frozenset[str] = frozenset({"reset"})
    cases: tuple[tuple[str, frozenset[str]], ...] = cases(("always", ""))
    counted: bool = False
    needs_answer: bool = False
    needs_objects: bool = False

    def read_options(self, keys: StateKeys) -> SayOptions | None:
        reset = keys.string("reset", choices=RESETS) if "reset" in keys.data else None
        return SayOptions(reset) if reset is not None else None

    def arrive(self, ctx: Context, state: StateSpec) -> None:
        reset, n = state.own(SayOptions).reset, ctx.narrowing
        if reset == "everything":
            n.rejected = []
        if reset in ("all", "everything"):
            n.reset(ctx.scene)
        elif reset == "last":
            n.undo(ctx.scene)


CONFIRM = ConfirmKind(KindName("confirm"))
SAY = SayKind(KindName("say"))
#: Runs another flow; its outcome is the guard.
SUBFLOW = InquiryKind(KindName("subflow"), guards=frozenset({"always", "identified", "not_identified", "abandoned"}),
                      counted=False, needs_answer=False, needs_objects=False)
