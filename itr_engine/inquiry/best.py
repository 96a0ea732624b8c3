"""``best`` states: the flow's policy chooses the question (an attribute or a location cut)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from ..vocabulary import vocabulary
from .attribute import FILTER_CASES, FILTER_GUARDS, AttributeKind
from .base import Context, InquiryKind, KindName, Question, cases
from .location import side_question

if TYPE_CHECKING:
    from ..flow.spec import StateSpec, Text
    from .narrowing import Guards

__all__ = ["BestKind"]


def _count_word(n: int) -> str:
    """"two" for 2 (the vocabulary's number words, 1-9), digits beyond."""
    names = vocabulary().numbers.get(str(n))
    return names[0] if names else str(n)


@dataclass(frozen=True)
class BestKind(InquiryKind):
    """Asks what the policy chooses among ``asks`` (the kinds a policy's inquiries name);
    moves on without asking when one candidate or none is left, when ``choose_when``
    holds, or when no question tells the candidates apart (``choose``)."""

    asks: dict[str, InquiryKind] = field(default_factory=dict)
    guards: frozenset[str] = FILTER_GUARDS | {"choose"}
    cases: tuple[tuple[str, frozenset[str]], ...] = (
        *FILTER_CASES, *cases(("a numbered choice is due, or nothing is left to ask", "choose")))
    keys: frozenset[str] = frozenset({"prompts", "choose_when", "order"})
    placeholders: frozenset[str] = frozenset({"side", "n"})

    def asked(self, ctx: Context, state: StateSpec) -> KindName:
        inquiry = ctx.pending_inquiry()
        return KindName(inquiry.kind) if inquiry is not None else KindName("say")

    def prompt_text(self, ctx: Context, state: StateSpec) -> Text | None:
        return state.prompts.get(self.asked(ctx, state))

    def question(self, ctx: Context, state: StateSpec) -> Question:
        inquiry = ctx.pending_inquiry()
        if inquiry is None:
            return Question()
        if inquiry.kind in self.asks and isinstance(self.asks[inquiry.kind], AttributeKind):
            return self.asks[inquiry.kind].question(ctx, state)
        w, h = float(ctx.scene.width), float(ctx.scene.height)
        t = inquiry.threshold
        asked, other = ((0.0, 0.0, t, h), (t, 0.0, w, h)) if inquiry.axis == "x" else \
            ((0.0, 0.0, w, t), (0.0, t, w, h))
        q = side_question(inquiry.side, asked, other, n=_count_word(len(inquiry.members)))
        return q

    def read(self, ctx: Context, state: StateSpec, q: Question, text: str) -> str | None:
        kind = self.asks.get(self.asked(ctx, state))
        return kind.read(ctx, state, q, text) if kind is not None else None

    def apply(self, ctx: Context, state: StateSpec, q: Question, value: str) -> Guards:
        inquiry = ctx.pending_inquiry()
        assert inquiry is not None
        n = ctx.narrowing
        n.asked.append(inquiry.key)
        kind = self.asks.get(inquiry.kind)
        if isinstance(kind, AttributeKind):
            return kind.keep(ctx, n.candidates, value)
        members = set(inquiry.members)
        yes = value == "yes"
        return n.filter_to([i for i in n.candidates if (i in members) == yes])

    def moves_on(self, ctx: Context, state: StateSpec) -> Guards | None:
        left = len(ctx.narrowing.candidates)
        if left == 1:
            return {"found": True, "unique": True}
        if left == 0:
            return {"none_found": True}
        if (state.choose_when is not None and state.choose_when.evaluate(ctx.numbers())) or \
                ctx.pending_inquiry() is None:
            return {"choose": True}
        return None
