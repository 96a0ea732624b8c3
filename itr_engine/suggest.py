"""One "did you mean ...?" for every message that names something unknown."""

from __future__ import annotations

from collections.abc import Iterable

__all__ = ["closest", "suggest"]


def closest(word: str, known: Iterable[str], *, cutoff: float = 70) -> str | None:
    """The known word nearest to ``word`` (rapidfuzz's WRatio >= ``cutoff``), or None."""
    from rapidfuzz import process

    choices = list(known)
    best = process.extractOne(word, choices, score_cutoff=cutoff) if choices and word else None
    return str(best[0]) if best else None


def suggest(word: str, known: Iterable[str], *, cutoff: float = 70) -> str:
    """``"; did you mean 'count'?"`` for a near miss, else ``""`` (to append to a message)."""
    best = closest(word, known, cutoff=cutoff)
    return f"; did you mean {best!r}?" if best else ""
