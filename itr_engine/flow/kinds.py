"""What each inquiry kind of a flow state means: its guards, placeholders, counting.

A table, not an if-chain: the loader validates flows against it, the session
uses it to know which guards an answer sets and whether a question counts.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["BEST_ASKS", "COMMON_PLACEHOLDERS", "KINDS", "NUMBERS", "OUTCOMES", "RESETS", "Kind"]

#: Numbers every guard expression may read.
NUMBERS = frozenset({"count", "matched", "questions", "max_questions", "objects", "retries"})

#: Placeholders every prompt may use.
COMMON_PLACEHOLDERS = frozenset({
    "count", "questions", "max_questions", "objects", "shape", "color", "candidates", "inventory",
    "distinct", "object", "asked",
})

#: Placeholders reprompts may use on top of their state's.
REPROMPT_PLACEHOLDERS = frozenset({"known", "prompt", "heard"})

#: What the policy of a ``best`` state may ask, each with its own prompt.
BEST_ASKS = ("shape", "color", "location")

#: How a ``say`` state may reset the inquiry: ``all`` (every object not yet rejected at a
#: "no"), ``last`` (the candidates as they were before the last answer), or ``everything``
#: (every object, the rejections forgotten: the person may have said "no" by mistake).
RESETS = ("all", "last", "everything")

#: Outcomes of a final state, as in ``Result.outcome``.
OUTCOMES = ("identified", "not_identified", "abandoned")


@dataclass(frozen=True)
class Kind:
    name: str
    guards: frozenset[str]
    counted: bool
    placeholders: frozenset[str] = frozenset()
    needs_answer: bool = True
    # asks about the scene's objects: in a scene with none, the state takes the flow's
    # ``empty`` exit instead of asking
    needs_objects: bool = True
    # outcome classes an answer can lead to, each with the guards true in it;
    # used to check that a state's transitions cover every case. ``unique`` and
    # ``ambiguous`` describe what the answer matched (one / several), so both are
    # false when ``none_found`` (the candidates are then left as they were).
    cases: tuple[tuple[str, frozenset[str]], ...] = ()


def _k(name: str, guards: str, counted: bool, placeholders: str = "", *, needs_answer: bool = True,
       needs_objects: bool = True, cases: tuple[tuple[str, str], ...] = ()) -> Kind:
    return Kind(name, frozenset(guards.split()) | {"always"}, counted, frozenset(placeholders.split()),
                needs_answer, needs_objects, tuple((c, frozenset(g.split()) | {"always"}) for c, g in cases))


_FILTER_CASES = (
    ("found, one left", "found unique"),
    ("found, several left", "found ambiguous"),
    ("nothing matched", "none_found"),
)

KINDS: dict[str, Kind] = {k.name: k for k in (
    _k("shape", "found none_found unique ambiguous", True, "", cases=_FILTER_CASES),
    _k("color", "found none_found unique ambiguous", True, "", cases=_FILTER_CASES),
    _k("location", "yes no found none_found unique ambiguous", True, "side", cases=(
        ("yes, one left", "yes found unique"), ("yes, several left", "yes found ambiguous"),
        ("yes, none there", "yes none_found"), ("no, one left", "no found unique"),
        ("no, several left", "no found ambiguous"), ("no, none there", "no none_found"),
    )),
    _k("best", "found none_found unique ambiguous choose", True, "side n", cases=(
        *_FILTER_CASES, ("a numbered choice is due, or nothing is left to ask", "choose"))),
    _k("choose", "chosen no", True, "options", cases=(("a choice", "chosen"), ("none of these", "no"))),
    _k("confirm", "yes no", False, "", cases=(("yes", "yes"), ("no", "no"))),
    _k("menu", "", False, "options", needs_objects=False),
    _k("say", "", False, "", needs_answer=False, needs_objects=False, cases=(("always", ""),)),
    _k("subflow", "identified not_identified abandoned", False, "", needs_answer=False, needs_objects=False),
)}
