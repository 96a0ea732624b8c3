"""``best`` states: the flow's policy chooses the question (an attribute or a location cut).

Its keys (``prompts``, ``choose_when``, ``order``) are read here into :class:`BestOptions`."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from ..flow.expr import Expr, ExprError, parse
from ..flow.names import NUMBERS
from ..flow.reader import typename
from ..flow.spec import KindOptions, Text
from ..policies.base import ANY_ATTRIBUTE, DEFAULT_ORDER, LOCATION
from ..vocabulary import vocabulary
from .attribute import FILTER_CASES, FILTER_GUARDS, AttributeKind, attribute_kind, scene_lexicons
from .base import Context, Description, InquiryKind, KindName, Meaning, Question, cases
from .description import apply_description, read_description, with_side
from .location import side_question
from .unknown import not_known

if TYPE_CHECKING:
    from ..flow.keys import StateKeys
    from ..flow.spec import StateSpec
    from .narrowing import Guards

__all__ = ["BestKind", "BestOptions"]

#: ``inquiry: attribute``'s word, a prompt for any attribute the policy asks about.
_ANY = "attribute"


#: The prompt of an attribute question when the flow gives none: the engine's own question.
_JUST_THE_QUESTION = Text({"": "{question}"}, ())


def _count_word(n: int, locale: str) -> str:
    """"two" for 2 (the vocabulary's number words, 1-9, "dos" in es), digits beyond."""
    names = vocabulary(locale).numbers.get(str(n))
    return names[0] if names else str(n)


@dataclass(frozen=True)
class BestOptions(KindOptions):
    """``prompts``: a prompt per kind of question; ``choose_when``: when to offer a numbered
    choice instead of a question; ``order``: what its policy may ask, in order."""

    prompts: dict[str, Text] = field(default_factory=dict)
    choose_when: Expr | None = None
    order: tuple[str, ...] = DEFAULT_ORDER

    def texts(self) -> tuple[Text, ...]:
        return tuple(self.prompts.values())


def _prompts(keys: StateKeys) -> dict[str, Text]:
    """A ``best`` state's prompts: ``location`` (a cut), one per attribute it names, and
    ``attribute`` for any other attribute (without one, the engine's own question is asked)."""
    raw, path = keys.data.get("prompts"), keys.at("prompts")
    if raw is None:
        keys.fail(keys.path, "a best state needs 'prompts' (at least 'location'; 'attribute' for any attribute, or "
                  "one per attribute: category, color, ...)", key=True)
        return {}
    if not isinstance(raw, dict):
        keys.fail(path, f"'prompts' must be a mapping of what is asked to its prompt, got {typename(raw)}")
        return {}
    if LOCATION not in raw:
        keys.fail(path, f"'prompts' has no {LOCATION!r} (the policy may cut the candidates in two)", key=True)
    out = {}
    for ask, value in raw.items():
        if ask not in (LOCATION, _ANY) and not keys.is_attribute(ask):
            keys.fail((*path, str(ask)), f"{str(ask)!r} is not an attribute (a prompt here is for 'location', "
                      "'attribute', or an attribute such as category or color)", key=True)
            continue
        # side, n: a location cut's; question: an attribute question's
        allowed = keys.allowed
        own = allowed - {"question"} if ask == LOCATION else (allowed - {"side", "where", "n"}) | {"question"}
        text = keys.text(value, (*path, ask), own)
        if text is not None:
            out[ask] = text
    return out


def _choose_when(keys: StateKeys) -> Expr | None:
    try:
        return parse(str(keys.data["choose_when"]), guards=set(), numbers=set(NUMBERS))
    except ExprError as exc:
        keys.fail(keys.at("choose_when"), f"{exc} (choose_when reads numbers such as count)", offset=exc.offset)
        return None


def _order(keys: StateKeys) -> tuple[str, ...]:
    raw: Any = keys.data["order"]
    fine = isinstance(raw, list) and raw and len(set(map(str, raw))) == len(raw) and all(
        a in (ANY_ATTRIBUTE, LOCATION) or keys.is_attribute(a) for a in raw)
    if not fine:
        keys.fail(keys.at("order"), f"'order' must list attributes (category, color, ...), {ANY_ATTRIBUTE!r} for "
                  f"every one the scene carries, and {LOCATION!r}, each once (default: {', '.join(DEFAULT_ORDER)})")
        return DEFAULT_ORDER
    return tuple(raw)


@dataclass(frozen=True)
class BestKind(InquiryKind):
    """Asks what the policy chooses: an attribute question (any attribute) or one of ``asks``
    (a location cut); moves on without asking when one candidate or none is left, when
    ``choose_when`` holds, or when no question tells the candidates apart (``choose``)."""

    asks: dict[str, InquiryKind] = field(default_factory=dict)
    guards: frozenset[str] = FILTER_GUARDS | {"choose"}
    cases: tuple[tuple[str, frozenset[str]], ...] = (
        *FILTER_CASES, *cases(("a numbered choice is due, or nothing is left to ask", "choose")))
    keys: frozenset[str] = frozenset({"prompts", "choose_when", "order"})
    takes_descriptions: bool = True
    placeholders: frozenset[str] = frozenset({"side", "where", "n", "question"})

    def read_options(self, keys: StateKeys) -> BestOptions:
        data = keys.data
        return BestOptions(prompts={} if "prompt" in data else _prompts(keys),
                           choose_when=_choose_when(keys) if "choose_when" in data else None,
                           order=_order(keys) if "order" in data else DEFAULT_ORDER)

    def _ask(self, name: str) -> InquiryKind:
        return self.asks.get(name) or attribute_kind(name)

    def asked(self, ctx: Context, state: StateSpec) -> KindName:
        inquiry = ctx.pending_inquiry()
        return KindName(inquiry.kind) if inquiry is not None else KindName("say")

    def prompt_text(self, ctx: Context, state: StateSpec) -> Text | None:
        asked = self.asked(ctx, state)
        prompts = state.own(BestOptions).prompts
        if asked == LOCATION or asked == "say":
            return prompts.get(asked)
        return prompts.get(asked) or prompts.get(_ANY) or _JUST_THE_QUESTION

    def question(self, ctx: Context, state: StateSpec) -> Question:
        inquiry = ctx.pending_inquiry()
        if inquiry is None:
            return Question()
        kind = self._ask(inquiry.kind)
        if isinstance(kind, AttributeKind):
            return kind.question(ctx, state)
        w, h = float(ctx.scene.width), float(ctx.scene.height)
        t = inquiry.threshold
        asked, other = ((0.0, 0.0, t, h), (t, 0.0, w, h)) if inquiry.axis == "x" else \
            ((0.0, 0.0, w, t), (0.0, t, w, h))
        q = side_question(inquiry.side, asked, other, ctx.locale, n=_count_word(len(inquiry.members), ctx.locale))
        return q

    def read(self, ctx: Context, state: StateSpec, q: Question, text: str) -> Meaning | None:
        asked = self.asked(ctx, state)
        if asked == "say":
            return None
        kind = self._ask(asked)
        if isinstance(kind, AttributeKind):
            return kind.read(ctx, state, q, text)
        axis = (q.side, vocabulary().opposite[q.side]) if q.side else ()  # "left" answers "on the left?" itself
        said = kind.read(ctx, state, q, text)  # the location question's own reading: yes, no or None
        plain = said if isinstance(said, str) else None
        value = read_description(ctx, text, LOCATION, plain, axis=axis)
        if isinstance(value, Description) and plain in ("yes", "no") and axis:
            return with_side(value, axis[plain == "no"])  # "no, the one at the front": front, not left
        return value

    def not_understood(self, ctx: Context, text: str) -> str | None:
        """What the engine says about an answer not understood, about what was asked: the
        attribute's values, or nothing more than the reprompt at a location cut (yes or no)."""
        inquiry = ctx.pending_inquiry()
        if inquiry is None or inquiry.kind == LOCATION:
            return None
        return not_known(ctx, text, scene_lexicons(ctx, inquiry.kind), inquiry.kind)

    def apply(self, ctx: Context, state: StateSpec, q: Question, value: Meaning) -> Guards:
        inquiry = ctx.pending_inquiry()
        assert inquiry is not None
        n = ctx.narrowing
        if isinstance(value, Description):
            return apply_description(ctx, n.candidates, value)
        n.asked.append(inquiry.key)
        kind = self._ask(inquiry.kind)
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
        choose_when = state.own(BestOptions).choose_when
        if (choose_when is not None and choose_when.evaluate(ctx.numbers())) or \
                ctx.pending_inquiry() is None:
            return {"choose": True}
        return None
