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
    hold (nor spell nearly), in order."""
    vocab = vocabulary(ctx.locale)
    known = {w for phrase in _strings([vocab.shapes, vocab.colors, vocab.yes, vocab.no, vocab.sides, vocab.commands,
                                       vocab.numbers, vocab.filler, vocab.references, vocab.values, lexicons])
             for w in words(phrase)}
    return [t for t in dict.fromkeys(words(text))
            if t not in known and not t.isdigit() and nearest(t, known, vocab) is None]


def not_known(ctx: Context, text: str, lexicons: Mapping[str, Lexicon]) -> str | None:
    """The sentence for an answer with a word the engine does not know, else ``None``."""
    from ..descriptions import kinds_of
    from ..phrases import phrase

    unknown = unknown_words(ctx, text, lexicons)
    if not unknown or not ctx.scene.objects:
        return None
    kinds = kinds_of(ctx.scene, ctx.locale)
    return phrase(ctx.locale, "not_known").replace("{word}", unknown[-1]).replace("{kinds}", kinds)
