"""Words of an answer the engine knows nothing of, and what it says about them: "I know no
'teapot' here; I see mugs, plates and forks." (said with the reprompt of an answer not
understood, so the person learns what the robot can see, not only that it did not
understand)."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING, Any

from ..answers import nearest, words
from ..attributes import ordered_values
from ..descriptions import kinds_of, name_of
from ..descriptions import word as say_word
from ..phrases import phrase, phrase_for
from ..vocabulary import Lexicon, vocabulary
from .description import absent_kind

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


#: The attributes whose question is answered with a kind of thing: their hint lists the kinds.
KINDS = frozenset({"", "category", "shape"})


def not_known(ctx: Context, text: str, lexicons: Mapping[str, Lexicon], asked: str = "") -> str | None:
    """The sentence for an answer with a word the engine does not know, else ``None``: about
    what the question asked (``asked``: the attribute; "" for none): the kinds of thing the
    scene holds ("I see plates, mugs and forks"), or the values of the attribute asked that
    the candidates have ("the colours I see are red, white and blue"); a thing named that is
    not here ("a teapot", "the black cup": a word after an article) is answered with the kinds."""
    unknown = unknown_words(ctx, text, lexicons)
    absent = None
    if not unknown:
        ref = ctx.understand(text, asked)
        absent = absent_kind(ctx, ref) if ref is not None else None
        unknown = [name_of("category", absent, ctx.locale)] if absent is not None else []
    if not unknown or not ctx.scene.objects:
        return None
    said = words(text)
    at = said.index(unknown[-1]) if unknown[-1] in said else 0
    thing = at > 0 and said[at - 1] in vocabulary(ctx.locale).references.get("articles", ())  # "a teapot"
    if asked in KINDS or absent is not None or thing:
        kinds = kinds_of(ctx.scene, ctx.locale)
        return phrase(ctx.locale, "not_known").replace("{word}", unknown[-1]).replace("{kinds}", kinds)
    return _values_hint(ctx, unknown[-1], asked)


def _values_hint(ctx: Context, word: str, asked: str) -> str | None:
    """"I know no 'asdfgh' here; the colours I see are red, white and blue."""
    values = ordered_values(asked, (ctx.scene.by_id(i).attribute(asked) for i in ctx.narrowing.candidates))
    if not values:
        return None
    names = [name_of(asked, v, ctx.locale) for v in values]
    listed = names[0] if len(names) == 1 else f"{', '.join(names[:-1])} {say_word('and', ctx.locale)} {names[-1]}"
    return phrase_for(ctx.locale, "not_known_values", asked).format(word=word, values=listed,
                                                                    attribute=asked.replace("_", " "))
