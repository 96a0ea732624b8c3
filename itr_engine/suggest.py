"""One "did you mean ...?" for every message that names something unknown."""

from __future__ import annotations

from collections.abc import Iterable

__all__ = ["closest", "suggest"]


def closest(word: str, known: Iterable[str], *, cutoff: float = 70) -> str | None:
    """The known word nearest to ``word``: rapidfuzz's WRatio >= ``cutoff``, else a typo of it
    (Damerau-Levenshtein: one edit in short words, a third of the letters in long ones, so
    "aks" is "ask"), or None."""
    from rapidfuzz import process
    from rapidfuzz.distance import DamerauLevenshtein

    choices = list(known)
    if not choices or not word:
        return None
    best = process.extractOne(word, choices, score_cutoff=cutoff)
    if best:
        return str(best[0])
    typo = process.extractOne(word, choices, scorer=DamerauLevenshtein.distance,
                              score_cutoff=max(1, len(word) // 3))
    return str(typo[0]) if typo else None


def suggest(word: str, known: Iterable[str], *, cutoff: float = 70) -> str:
    """``"; did you mean 'count'?"`` for a near miss, else ``""`` (to append to a message)."""
    best = closest(word, known, cutoff=cutoff)
    return f"; did you mean {best!r}?" if best else ""
