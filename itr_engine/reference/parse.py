"""The rule-based reference parser: a whole description in one answer, read deterministically.

"could you bring me the red mug next to the plate, please" is read as target {color: red,
category: mug}, relation ``next_to``, landmark {category: plate}. The words come from the
lexicons of the question (every attribute the scene holds, with the flow's words) and from
the vocabulary's ``references`` section (relations, negations, sides, extremes, ordinals,
superlatives); nothing is downloaded and nothing is guessed beyond fuzzy spelling.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

from ..answers import nearest, words
from ..plugins import PARSERS
from ..vocabulary import Lexicon, Vocabulary, vocabulary

__all__ = ["GROUP", "Reference", "ReferenceParser", "RulesParser", "parse_reference"]

#: The entry-point group of reference parsers (a flow names one with ``parser:``).
GROUP = PARSERS
#: Attributes named by a noun ("the mug", "la taza roja"): in a locale that puts the adjective
#: after the noun, a negation before both denies the adjective ("ni la taza roja": a mug, not red).
NOUNS = frozenset({"category", "shape"})


@dataclass(frozen=True)
class Reference:
    """What a description says about the object meant (and about a landmark it is near).

    ``attributes``: values the object has; ``negated``: values it has not; ``side``: left,
    right, top, bottom or middle, or two of them ("top left"), among the objects that fit; ``extreme``: the leftmost
    (``left``), ...; ``ordinal``: (n, side), e.g. (2, "left") for "the second from the left",
    (2, "") for "the second one" (no side said: counted from the left, and the dialogue says
    so), (-1, "") for "the last one"; ``size``: ``large``/``small`` for "the biggest"/"the
    smallest"; ``other``: "the other one"; ``relation`` and ``landmark``: "next to the plate"
    (``second``: the other landmark of "between A and B").
    """

    attributes: dict[str, str] = field(default_factory=dict)
    negated: dict[str, tuple[str, ...]] = field(default_factory=dict)
    side: str = ""
    extreme: str = ""
    ordinal: tuple[int, str] | None = None
    size: str = ""
    other: bool = False
    relation: str = ""
    landmark: Reference | None = None
    second: Reference | None = None  # "between the blue mug and the black mug": the other landmark

    @property
    def empty(self) -> bool:
        return self == Reference()

    def parts(self) -> int:
        """How many things the description says (an attribute, a side, a landmark, ...)."""
        return (len(self.attributes) + len(self.negated) + bool(self.side) + bool(self.extreme)
                + (self.ordinal is not None) + bool(self.size) + self.other + bool(self.relation))

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {k: v for k, v in (
            ("attributes", dict(self.attributes)), ("negated", {k: list(v) for k, v in self.negated.items()}),
            ("side", self.side), ("extreme", self.extreme), ("size", self.size), ("relation", self.relation)) if v}
        if self.ordinal is not None:
            out["ordinal"] = list(self.ordinal)
        if self.other:
            out["other"] = True
        for name in ("landmark", "second"):
            if getattr(self, name) is not None:
                out[name] = getattr(self, name).to_dict()
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Reference:
        ordinal = data.get("ordinal")
        return cls({str(k): str(v) for k, v in data.get("attributes", {}).items()},
                   {str(k): tuple(map(str, v)) for k, v in data.get("negated", {}).items()},
                   str(data.get("side", "")), str(data.get("extreme", "")),
                   (int(ordinal[0]), str(ordinal[1])) if ordinal else None, str(data.get("size", "")),
                   bool(data.get("other", False)), str(data.get("relation", "")),
                   cls.from_dict(data["landmark"]) if data.get("landmark") else None,
                   cls.from_dict(data["second"]) if data.get("second") else None)




def _find(tokens: list[str], used: set[int], table: Mapping[str, Any]) -> list[tuple[int, int, str]]:
    """(start, end, meaning) of every phrase of ``table`` (meaning -> phrases) in ``tokens``,
    longest first, not overlapping ``used`` (which it extends)."""
    phrases = sorted(((p.split(), m) for m, ps in table.items() for p in ps), key=lambda x: -len(x[0]))
    out = []
    for parts, meaning in phrases:
        n = len(parts)
        for i in range(len(tokens) - n + 1):
            span = set(range(i, i + n))
            if tokens[i:i + n] == parts and not span & used:
                used |= span
                out.append((i, i + n, meaning))
    return sorted(out)


def _values(tokens: list[str], used: set[int], lexicons: Mapping[str, Lexicon],
            vocab: Vocabulary) -> list[tuple[int, str, str]]:
    """(position, attribute, value) of each value named in ``tokens``: phrases, then words,
    then near misspellings; a word two attributes share goes to the one no other word names (the
    first lexicon's, if both or neither are: the question's own comes first)."""
    found: list[tuple[int, str, str]] = []
    for attribute, lexicon in lexicons.items():
        for start, _, value in _find(tokens, set(used), {m: [p for p in ps if " " in p] for m, ps in lexicon.items()}):
            found.append((start, attribute, value))
    taken = {p for p, _, _ in found}
    by_word: dict[str, list[tuple[str, str]]] = {}
    for a, lex in lexicons.items():
        for m, ws in lex.items():
            for w in ws:
                if " " not in w:
                    by_word.setdefault(w, []).append((a, m))
    shared: list[tuple[int, list[tuple[str, str]]]] = []
    for i, token in enumerate(tokens):
        if i in used or i in taken or token in vocab.filler:
            continue
        word = token if token in by_word else nearest(token, by_word, vocab)
        if word is None:
            continue
        if len({a for a, _ in by_word[word]}) == 1:
            found.append((i, *by_word[word][0]))
        else:
            shared.append((i, by_word[word]))
    # after the words of one meaning ("a glass mug" is a mug made of glass), from the head noun
    # on: the last word in English ("the orange glass"), the first where the noun comes first
    for i, options in (shared if vocab.references.get("noun_first") else reversed(shared)):
        named = {a for _, a, _ in found}
        a, m = next(((a, m) for a, m in options if a not in named), options[0])
        found.append((i, a, m))
    return sorted(found)


def _part(tokens: list[str], lexicons: Mapping[str, Lexicon], vocab: Vocabulary) -> Reference:
    """What one stretch of words (the target's, or the landmark's) says."""
    data = vocab.references
    noun_first = bool(data.get("noun_first"))  # "la taza roja": the adjective after its noun
    used: set[int] = set()
    negations = [end for _, end, _ in _find(tokens, used, {"not": data["negations"]})]
    size = _find(tokens, used, data["superlatives"])
    extreme = _find(tokens, used, data["extremes"])
    ordinal_side = _find(tokens, used, data["ordinal_sides"])
    last = _find(tokens, used, {"last": data["last"]})
    other = _find(tokens, used, {"other": data["others"]})
    side = _find(tokens, used, data["sides"])
    ordinal: tuple[int, str] | None = None
    ordinals = {w: int(n) for n, ws in data["ordinals"].items() for w in ws}
    numbers = {w: int(n) for n, ws in vocab.numbers.items() for w in ws}  # "number two from the left"
    for i, token in enumerate(tokens):
        if i not in used and (token in ordinals or (ordinal_side and token in numbers)):
            ordinal = (ordinals.get(token) or numbers[token], ordinal_side[0][2] if ordinal_side else "")
            used.add(i)
    if last:
        ordinal = (-1, ordinal_side[0][2] if ordinal_side else "")
    attributes: dict[str, str] = {}
    negated: dict[str, tuple[str, ...]] = {}
    filler, either = vocab.filler, set(data["conjunctions"]["or"])
    was_denied: dict[str, bool] = {}  # whether each attribute's last value was negated
    found = _values(tokens, used, lexicons, vocab)
    passed = -1  # where a negation passed on from a noun to its adjective is
    for k, (pos, attribute, value) in enumerate(found):
        before = [i for i in range(pos) if tokens[i] not in filler or i + 1 in negations]
        prev = before[-1] if before else -1
        denied = prev + 1 in negations or pos == passed
        after = found[k + 1] if k + 1 < len(found) else None
        if denied and pos != passed and noun_first and attribute in NOUNS and after is not None \
                and after[0] == pos + 1 and after[1] not in NOUNS:
            passed, denied = after[0], False  # "ni la taza roja": a mug, not the red one
        # "not the red one or the blue one", "ni la roja ni la azul": the value after "or" is
        # denied as the one before it of the same attribute was
        if denied or (prev >= 0 and tokens[prev] in either and was_denied.get(attribute, False)):
            negated[attribute] = (*negated.get(attribute, ()), value)
            was_denied[attribute] = True
        else:
            was_denied[attribute] = False
            attributes.setdefault(attribute, value)
    if ordinal_side and ordinal is None:  # "celle de droite": a side, with no number to count
        side, ordinal_side = ordinal_side, []
    sides = " ".join(dict.fromkeys(m for _, _, m in side)) if not ordinal_side else ""
    return Reference(attributes, negated, sides,
                     extreme[0][2] if extreme else "", ordinal, size[0][2] if size else "", bool(other))


def parse_reference(text: str, lexicons: Mapping[str, Lexicon], locale: str = "en") -> Reference:
    """The reference ``text`` makes in ``locale``, over the values of ``lexicons`` (attribute
    -> its lexicon)."""
    vocab = vocabulary(locale)
    tokens = words(text)
    relation = _find(tokens, set(), vocab.references["relations"])
    if not relation:
        return _part(tokens, lexicons, vocab)
    start, end, kind = relation[0]
    target = _part(tokens[:start], lexicons, vocab)
    rest = tokens[end:]
    second = None
    both = [i for i, t in enumerate(rest) if t in vocab.references["conjunctions"]["and"]]
    if kind == "between" and both:
        rest, second = rest[:both[0]], _part(rest[both[0] + 1:], lexicons, vocab)
    landmark = _part(rest, lexicons, vocab)
    if not landmark.attributes and not landmark.other:
        # "the one next to it", "la tasse devant": no landmark named; the words are the target's
        return _part(tokens, lexicons, vocab)
    return Reference(target.attributes, target.negated, target.side, target.extreme, target.ordinal, target.size,
                     target.other, kind, landmark, second if second is not None and not second.empty else None)


@runtime_checkable
class ReferenceParser(Protocol):
    """A reference parser, registered in the ``itr_engine.parsers`` entry-point group.

    ``parse`` reads a whole description in ``locale`` into a :class:`Reference` over the
    values of ``lexicons`` (attribute -> value -> the words for it: the scene's values with
    the vocabulary's and the flow's words). A host may bring its own (an LLM, a cloud NLU)
    behind this interface; the engine resolves what it returns against the scene.
    """

    name: str

    def parse(self, text: str, lexicons: Mapping[str, Lexicon], locale: str) -> Reference: ...


class RulesParser:
    """The built-in parser: deterministic rules over the vocabulary (:func:`parse_reference`)."""

    name = "rules"

    def parse(self, text: str, lexicons: Mapping[str, Lexicon], locale: str) -> Reference:
        return parse_reference(text, lexicons, locale)
