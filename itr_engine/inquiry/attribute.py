"""Attribute questions: "What kind of thing is it?", "What colour is it?" (one kind per attribute).

Any attribute the scene's objects carry can be asked about. ``shape`` and ``color`` are
closed (their words are the vocabulary's); every other attribute is open: its answers are
the values the scene holds, each with the words the packaged vocabulary and the flow's own
``vocabulary:`` give for it, and its plural.
"""

from __future__ import annotations

import random
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..answers import hear
from ..attributes import check_name, ordered_values
from ..descriptions import NOUN_ATTRIBUTES, gender_of, kind_words, name_of
from ..errors import SceneError
from ..flow.spec import KindOptions
from ..phrases import ask
from ..plugins import Registry, current
from ..policies.base import ANY_ATTRIBUTE, asked_attributes
from ..prompts import Prompt
from ..scene import Scene, SceneObject
from ..vocabulary import Lexicon, vocabulary
from .base import Context, Description, InquiryKind, KindName, Meaning, Question, cases
from .description import apply_description, read_description
from .unknown import not_known, unknown_words

if TYPE_CHECKING:
    from ..flow.keys import StateKeys
    from ..flow.spec import StateSpec
    from .narrowing import Guards

__all__ = ["FILTER_CASES", "FILTER_GUARDS", "SCOPES", "AttributeKind", "AttributeOptions", "attribute_kind", "lexicon",
           "one_meaning", "plurals", "scene_lexicons"]

FILTER_GUARDS = frozenset({"always", "found", "none_found", "unique", "ambiguous"})
FILTER_CASES = cases(("found, one left", "found unique"), ("found, several left", "found ambiguous"),
                     ("nothing matched", "none_found"))


def plurals(word: str) -> tuple[str, ...]:
    """English plurals of ``word`` a person may use for it ("mugs", "glasses"; the last word)."""
    return (f"{word}s", f"{word}es")


def lexicon(attribute: str, present: Sequence[str], extra: Mapping[str, Sequence[str]], locale: str = "en") -> Lexicon:
    """The words for ``attribute``'s values: closed attributes' from the vocabulary, open ones'
    for every value ``present`` in the scene, the packaged vocabulary's and the flow's
    (``extra``). A word means one value: a value present in the scene by its own name, then
    what the flow says, then the packaged vocabulary (``locale``'s words before English's)."""
    vocab = vocabulary(locale)
    closed = vocab.closed(attribute)
    if closed is not None:
        return {v: (*ws, *(w.lower() for w in extra.get(v, ()))) for v, ws in closed.items()}
    known = vocab.values.get(attribute, {})
    owner: dict[str, str] = {}
    for source in ({v: known.get(v, (v, *plurals(v))) for v in known.keys() | set(present)},
                   {v: (v, *(w.lower() for w in ws)) for v, ws in extra.items()},
                   {v: (v,) for v in present}):
        for value, words in source.items():
            for word in words:
                owner[word] = value  # later sources win
    out: dict[str, tuple[str, ...]] = {}
    for word, value in owner.items():
        out[value] = (*out.get(value, ()), word)
    return out


#: What an attribute question offers: the values of the candidates, or of the whole scene.
SCOPES = ("candidates", "scene")


@dataclass(frozen=True)
class AttributeOptions(KindOptions):
    """``scope``: whose values the question offers (:data:`SCOPES`)."""

    scope: str = "candidates"


@dataclass(frozen=True)
class AttributeKind(InquiryKind):
    """An open question about one attribute of the objects; the answer keeps those with
    that value. Its name is the attribute's (``Prompt.kind`` is ``category``, ``color``, ...)."""

    guards: frozenset[str] = FILTER_GUARDS
    cases: tuple[tuple[str, frozenset[str]], ...] = FILTER_CASES
    takes_descriptions: bool = True
    keys: frozenset[str] = frozenset({"scope"})
    placeholders: frozenset[str] = frozenset({"question"})

    @property
    def attribute(self) -> str:
        return str(self.name)

    def present(self, scene: Scene, pool: Sequence[int]) -> list[str]:
        """The values of the objects ``pool`` (unknown left out): the vocabulary's order for a
        closed attribute, alphabetical for an open one."""
        return ordered_values(self.attribute, (scene.by_id(i).attribute(self.attribute) for i in pool))

    def values(self, ctx: Context) -> Lexicon:
        """Every value an answer may name, with its words."""
        return lexicon(self.attribute, ordered_values(self.attribute, ctx.scene.values_of(self.attribute)),
                       ctx.synonyms(self.attribute), ctx.locale)

    def read_options(self, keys: StateKeys) -> AttributeOptions | None:
        scope = keys.string("scope", choices=SCOPES) if "scope" in keys.data else None
        return AttributeOptions(scope) if scope is not None else None

    def _pool(self, ctx: Context, state: StateSpec) -> list[int]:
        return ctx.scene.ids if state.own(AttributeOptions).scope == "scene" else ctx.narrowing.candidates

    def question(self, ctx: Context, state: StateSpec) -> Question:
        pool = self._pool(ctx, state)
        values = self.present(ctx.scene, pool) or list(vocabulary().closed(self.attribute) or ())
        words = tuple(name_of(self.attribute, v, ctx.locale) for v in values)
        if not words and self.attribute == NOUN_ATTRIBUTES[0]:  # objects without a category are called by their shape
            words = kind_words(ctx.scene, pool, ctx.locale)
        gender = gender_of([ctx.scene.by_id(i) for i in ctx.narrowing.candidates], ctx.locale)
        return Question(placeholders={"question": ask(ctx.locale, self.attribute, gender)},
                        known=", ".join(words), words=words)

    def moves_on(self, ctx: Context, state: StateSpec) -> Guards | None:
        """Skip the question when a description has already said this attribute."""
        if self.attribute not in ctx.narrowing.asked:
            return None
        left = len(ctx.narrowing.candidates)
        return {"found": True, "unique": left == 1, "ambiguous": left > 1}

    def read(self, ctx: Context, state: StateSpec, q: Question, text: str) -> Meaning | None:
        plain = hear(text, self.values(ctx), vocab=vocabulary(ctx.locale)).value
        value = read_description(ctx, text, self.attribute, plain)
        if self.attribute == "category" and plain is None and isinstance(value, Description) \
                and unknown_words(ctx, text, scene_lexicons(ctx)):
            return plain  # "the red teapot": not some red thing; a thing not known here
        return value

    def not_understood(self, ctx: Context, text: str) -> str | None:
        return not_known(ctx, text, scene_lexicons(ctx, self.attribute), self.attribute)

    def keep(self, ctx: Context, pool: list[int], value: str) -> Guards:
        """Narrow to the objects of ``pool`` whose attribute is ``value``, or may be (perception's
        alternatives: an object seen as brown that may be white stays a candidate for "white"),
        the likeliest first; remember the value."""
        ctx.narrowing.slots[self.attribute] = value
        objects = [ctx.scene.by_id(i) for i in pool]
        kept = sorted((o for o in objects if o.may_be(self.attribute, value)),
                      key=lambda o: -o.chance(self.attribute, value))  # stable: the scene's order otherwise
        return ctx.narrowing.filter_to([o.id for o in kept])

    def apply(self, ctx: Context, state: StateSpec, q: Question, value: Meaning) -> Guards:
        if isinstance(value, Description):
            return apply_description(ctx, self._pool(ctx, state), value)
        return self.keep(ctx, self._pool(ctx, state), value)

    def truthful(self, prompt: Prompt, target: SceneObject, scene: Scene) -> str:
        if self.attribute == "category" and "category" not in target.attributes:
            return target.attribute("shape")  # a scene without categories: the kind question takes shapes
        return target.attribute(self.attribute)

    def mistaken(self, prompt: Prompt, truth: str, rng: random.Random) -> str:
        closed = vocabulary().closed(self.attribute)
        others = [w for w in (closed or prompt.known) if w != truth]
        return rng.choice(others) if others else truth


SHAPE = AttributeKind(KindName("shape"))
COLOR = AttributeKind(KindName("color"))
#: Names of flow parts that are never an attribute question (a final state's kind, the
#: ``inquiry: attribute`` marker, a best state's ``order`` words).
RESERVED = frozenset({"final", "attribute", "attributes", "location", "say", "best"})
MAX_MADE = 1024  # attribute kinds a registry keeps (names come from flows and scenes; a new one is cheap)


def scene_lexicons(ctx: Context, asked: str = "") -> dict[str, Lexicon]:
    """The lexicon of every attribute ``ctx``'s scene holds (what a description may name), the
    attribute ``asked`` first (a word two of them share and the scene holds both meanings of is
    the question's: the parser gives such a word to the first lexicon naming nothing else); a
    word whose other meaning the scene does not hold is left to the one it does
    (:func:`one_meaning`)."""
    names = list(ctx.scene.derived(("asked_attributes", ANY_ATTRIBUTE),
                                   lambda: tuple(asked_attributes(ctx.scene.objects, (ANY_ATTRIBUTE,)))))
    names = [asked, *(a for a in names if a != asked)] if asked in names else names
    held = {a: set(ctx.scene.values_of(a)) for a in names}
    return one_meaning({a: attribute_kind(a).values(ctx) for a in names}, held)


def one_meaning(lexicons: Mapping[str, Lexicon], held: Mapping[str, set[str]]) -> dict[str, Lexicon]:
    """``lexicons`` with each word two attributes share ("orange": a colour and a fruit; "glass":
    a thing and a material; "bois": brown and wood) kept only for the meanings the scene holds
    (``held``: attribute -> its values there), when it holds some. Meanings that tie stay (the
    parser gives the word to the attribute the description names no other way: "a glass mug",
    "the orange glass"; else to the first lexicon's)."""
    meanings: dict[str, list[tuple[str, str]]] = {}
    for attribute, lexicon in lexicons.items():
        for value, words in lexicon.items():
            for word in words:
                meanings.setdefault(word, []).append((attribute, value))
    dropped = {(a, v, word) for word, pairs in meanings.items() if len({a for a, _ in pairs}) > 1
               and any(v in held.get(a, ()) for a, v in pairs) for a, v in pairs if v not in held.get(a, ())}
    if not dropped:
        return dict(lexicons)
    return {a: {v: tuple(w for w in ws if (a, v, w) not in dropped) for v, ws in lexicon.items()}
            for a, lexicon in lexicons.items()}


def attribute_kind(name: str, *, registry: Registry | None = None) -> AttributeKind:
    """The question about attribute ``name`` (one object per attribute and registry, made on
    first use; ``registry``: the current one by default)."""
    made = (registry or current()).table("attribute kinds", _shape_and_color)
    kind = made.get(name) if isinstance(name, str) else None  # a name kept is one checked before
    if kind is not None:
        return kind
    key = check_name(name, "an attribute question")
    if key in RESERVED:
        raise SceneError(f"{key!r} names a part of a flow, not an attribute that can be asked about",
                         source="an attribute question")
    kind = made.get(key)
    if kind is None:
        kind = AttributeKind(KindName(key))
        if len(made) < MAX_MADE:
            made[key] = kind
    return kind


def _shape_and_color() -> dict[str, AttributeKind]:
    return {k.attribute: k for k in (SHAPE, COLOR)}
