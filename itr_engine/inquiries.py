"""What each inquiry kind asks, how it reads an answer, and what the answer changes.

``question`` is a pure function of the session's data (so a restored session
shows the same prompt); ``read`` turns free text into a canonical meaning or
``None``; ``apply`` changes the candidates and returns the guards that hold.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from rapidfuzz import fuzz, process

from .answers import hear, words
from .descriptions import describe
from .prompts import Option
from .vocabulary import vocabulary

if TYPE_CHECKING:
    from .flow.spec import StateSpec
    from .session import Session

__all__ = ["Question", "apply", "asked_kind", "question", "read"]

Region = tuple[float, float, float, float]
NONE = "none"


@dataclass(frozen=True)
class Question:
    """The parts of a prompt that depend on the session, not on the flow's text."""

    placeholders: dict[str, str] = field(default_factory=dict)
    options: list[Option] = field(default_factory=list)
    region: Region | None = None
    other: Region | None = None
    highlight: int | None = None
    known: str = ""


def halves(region: Region, axis: str) -> tuple[Region, Region]:
    """(first, second) halves of ``region``: left/right for x, top/bottom for y."""
    x0, y0, x1, y1 = region
    if axis == "x":
        mid = (x0 + x1) / 2
        return (x0, y0, mid, y1), (mid, y0, x1, y1)
    mid = (y0 + y1) / 2
    return (x0, y0, x1, mid), (x0, mid, x1, y1)


def inside(point: tuple[float, float], region: Region) -> bool:
    x, y = point
    return region[0] <= x < region[2] and region[1] <= y < region[3]


def _axis(s: Session, state: StateSpec) -> str:
    return state.split[s.split_step % len(state.split)]


def _cut_region(s: Session, axis: str, threshold: float) -> tuple[Region, Region]:
    """The part of the image on the asked side of a cut (left/top), and the other part."""
    w, h = float(s.scene.width), float(s.scene.height)
    if axis == "x":
        return (0.0, 0.0, threshold, h), (threshold, 0.0, w, h)
    return (0.0, 0.0, w, threshold), (0.0, threshold, w, h)


def _count_word(n: int) -> str:
    """"two" for 2 (the vocabulary's number words, 1-9), digits beyond."""
    names = vocabulary().numbers.get(str(n))
    return names[0] if names else str(n)


def asked_kind(s: Session, state: StateSpec) -> str:
    """What a state asks now: its kind, or for a ``best`` state the kind its policy chose."""
    if state.kind == "best":
        q = s.pending_inquiry()
        return q.kind if q is not None else "say"
    return state.kind


def question(s: Session, state: StateSpec) -> Question:
    vocab = vocabulary()
    kind = asked_kind(s, state)
    if state.kind == "best" and kind == "location":
        q = s.pending_inquiry()
        assert q is not None
        asked, other = _cut_region(s, q.axis, q.threshold)
        return Question({"side": q.side, "n": _count_word(len(q.members))}, region=asked, other=other,
                        known=f"yes, no, {q.side}, {vocab.opposite[q.side]}")
    if kind == "shape":
        return Question(known=", ".join(vocab.shapes))
    if kind == "color":
        return Question(known=", ".join(vocab.colors))
    if kind == "location":
        asked, other = halves(s.region, _axis(s, state))
        side = "left" if _axis(s, state) == "x" else "top"
        return Question({"side": side}, region=asked, other=other,
                        known=f"yes, no, {side}, {vocab.opposite[side]}")
    if kind == "confirm":
        return Question(highlight=s.candidates[0] if s.candidates else None, known="yes, no")
    if kind == "choose":
        options = [Option(str(i + 1), describe(s.scene.by_id(c), s.scene), c) for i, c in enumerate(s.candidates)]
        listing = "; ".join(f"{o.key}: {o.label}" for o in options)
        return Question({"options": listing}, options=options,
                        known=", ".join(o.key for o in options) + f", {NONE}")
    if kind == "menu":
        options = [Option(o.key, s.text(o.label), None) for o in state.options]
        listing = "; ".join(f"{o.key}: {o.label}" for o in options)
        extra = ["0 repeats"] + (["* goes back"] if state.back else [])
        return Question({"options": listing}, options=options,
                        known=", ".join(o.key for o in options) + " (" + ", ".join(extra) + ")")
    return Question()


def read(s: Session, state: StateSpec, q: Question, text: str) -> str | None:
    """The canonical meaning of ``text`` for this question, or ``None``."""
    vocab = vocabulary()
    kind = asked_kind(s, state)
    if kind in ("shape", "color"):
        return hear(text, vocab.shapes if kind == "shape" else vocab.colors).value
    if kind == "location":
        return hear(text, vocab.side_lexicon(q.placeholders["side"])).value
    if kind == "confirm":
        return hear(text, vocab.yes_no).value
    if kind == "menu":
        return _read_key(text, q.options, fuzzy_labels=True)
    if kind == "choose":
        key = _read_key(text, q.options, fuzzy_labels=False)
        if key is not None:
            return key
        if hear(text, {NONE: (NONE, "neither", "nothing", *vocab.no)}).value == NONE:
            return NONE
        return _read_description(s, text, q.options)
    return None


def _read_key(text: str, options: list[Option], *, fuzzy_labels: bool) -> str | None:
    keys = {o.key for o in options}
    stripped = text.strip().rstrip(".#")
    if stripped in keys:
        return stripped
    number = hear(text, vocabulary().numbers, fuzzy=False).value
    if number in keys:
        return number
    if fuzzy_labels and text.strip():
        best = process.extractOne(text.lower(), {o.key: o.label.lower() for o in options},
                                  scorer=fuzz.token_set_ratio, score_cutoff=70)
        if best is not None:
            return str(best[2])
    return None


def _read_description(s: Session, text: str, options: list[Option]) -> str | None:
    """A choice named by what it is or where ("the red one", "top left")."""
    vocab = vocabulary()
    color = hear(text, vocab.colors).value
    shape = hear(text, vocab.shapes).value
    tokens = set(words(text))
    place = tokens & set(vocab.rows + vocab.columns + (vocab.centre,))
    if not (color or shape or place):
        return None
    keep = []
    for o in options:
        assert o.object_id is not None
        obj = s.scene.by_id(o.object_id)
        if (color and obj.color != color) or (shape and obj.shape != shape):
            continue
        if place and not place <= set(words(o.label)):
            continue
        keep.append(o.key)
    return keep[0] if len(keep) == 1 else None


def _apply_best(s: Session, value: str) -> dict[str, bool]:
    inquiry = s.pending_inquiry()
    assert inquiry is not None
    s.remember(inquiry.key)
    if inquiry.kind in ("shape", "color"):
        s.slots[inquiry.kind] = value
        return s.filter_to([i for i in s.candidates if getattr(s.scene.by_id(i), inquiry.kind) == value])
    members = set(inquiry.members)
    yes = value == "yes"
    return s.filter_to([i for i in s.candidates if (i in members) == yes])


def apply(s: Session, state: StateSpec, q: Question, value: str) -> dict[str, bool]:
    """Change the session for the understood answer ``value``; return the guards that hold."""
    kind = state.kind
    if kind == "best":
        return _apply_best(s, value)
    if kind in ("shape", "color"):
        pool = s.scene.ids if state.scope == "scene" else s.candidates
        attr = "shape" if kind == "shape" else "color"
        matches = [i for i in pool if getattr(s.scene.by_id(i), attr) == value]
        s.slots[kind] = value
        return s.filter_to(matches)
    if kind == "location":
        assert q.region is not None and q.other is not None
        yes = value == "yes"
        half = q.region if yes else q.other
        s.split_step += 1
        matches = [i for i in s.candidates if inside(s.scene.by_id(i).center, half)]
        env = s.filter_to(matches)
        if matches:
            s.region = half
        return {**env, "yes": yes, "no": not yes}
    if kind == "confirm":
        if value != "yes" and q.highlight is not None:
            s.rejected.append(q.highlight)
        return {"yes": value == "yes", "no": value != "yes"}
    if kind == "choose":
        if value == NONE:
            s.rejected.extend(o.object_id for o in q.options if o.object_id is not None)
            return {"chosen": False, "no": True}
        chosen = next(o.object_id for o in q.options if o.key == value)
        assert chosen is not None
        s.candidates = [chosen]
        return {"chosen": True, "no": False}
    if kind == "menu":
        s.menu_choice = value
    return {}
