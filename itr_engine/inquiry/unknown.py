"""Words of an answer the engine knows nothing of, and what it says about them: "I know no
'teapot' here; I see mugs, plates and forks." (said with the reprompt of an answer not
understood, so the person learns what the robot can see, not only that it did not
understand)."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING, Any

from ..answers import nearest, words
from ..vocabulary import Lexicon, vocabulary

if TYPE_CHECKING:
    from .base import Context

__all__ = ["not_known", "unknown_words"]


def _strings(data: Any) -> Iterable[str]:
    if isinstance(data, str):
        yield data
    elif isinstance(data, dict):
        for key, value in data.items():
            yield str(key)
            yield from _strings(value)
    elif isinstance(data, (list, tuple, set, frozenset)):
        for item in data:
            yield from _strings(item)


def unknown_words(ctx: Context, text: str, lexicons: Mapping[str, Lexicon]) -> list[str]:
    """The words of ``text`` neither ``lexicons`` (the scene's attributes) nor the vocabulary
    hold, nor spell nearly a value of ``lexicons`` ("tetera" is not "tercera"), in order."""
    vocab = vocabulary(ctx.locale)
    values = {w for phrase in _strings(list(lexicons.values())) for w in words(phrase)}
    known = values | {w for phrase in _strings([vocab.yes, vocab.no, vocab.sides, vocab.commands, vocab.numbers,
                                                vocab.filler, vocab.references]) for w in words(phrase)} | vocab.known
    return [t for t in dict.fromkeys(words(text))
            if t not in known and not t.isdigit() and nearest(t, values, vocab) is None]


def not_known(ctx: Context, text: str, lexicons: Mapping[str, Lexicon]) -> str | None:
    """The sentence for an answer with a word the engine does not know, else ``None``."""
    from ..descriptions import kinds_of, name_of
    from ..phrases import phrase
    from .description import absent_kind

    unknown = unknown_words(ctx, text, lexicons)
    if not unknown:
        ref = ctx.understand(text)
        kind = absent_kind(ctx, ref) if ref is not None else None
        unknown = [name_of("category", kind, ctx.locale)] if kind is not None else []
    if not unknown or not ctx.scene.objects:
        return None
    kinds = kinds_of(ctx.scene, ctx.locale)
    return phrase(ctx.locale, "not_known").replace("{word}", unknown[-1]).replace("{kinds}", kinds)
