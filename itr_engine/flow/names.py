"""Names every flow state may use, whatever it asks: numbers for guards, placeholders,
resets and outcomes. What each inquiry kind adds is on the kind (:mod:`itr_engine.inquiry`).
"""

from __future__ import annotations

__all__ = ["COMMON_PLACEHOLDERS", "NUMBERS", "OUTCOMES", "REPROMPT_PLACEHOLDERS", "RESETS"]

#: Numbers every guard expression may read.
NUMBERS = frozenset({"count", "matched", "questions", "max_questions", "objects", "retries"})

#: Placeholders every prompt may use.
COMMON_PLACEHOLDERS = frozenset({
    "count", "questions", "max_questions", "objects", "shape", "color", "candidates", "inventory",
    "distinct", "object", "asked", "this", "it", "one", "which", "none",
})

#: Placeholders reprompts may use on top of their state's.
REPROMPT_PLACEHOLDERS = frozenset({"known", "prompt", "heard"})

#: How a ``say`` state may reset the inquiry: ``all`` (every object not yet rejected at a
#: "no"), ``last`` (the candidates as they were before the last answer), or ``everything``
#: (every object, the rejections forgotten: the person may have said "no" by mistake).
RESETS = ("all", "last", "everything")

#: Outcomes of a final state, as in ``Result.outcome``.
OUTCOMES = ("identified", "not_identified", "abandoned")
