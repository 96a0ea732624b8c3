"""What the engine says in its own words, per locale: a locale file's ``phrases`` section
(``<locale>.yaml``, packaged or in a folder of ``ITR_LOCALES``), else ``data/phrases.yaml``.

Loaded on first use and cached. A phrase is taken whole from the first of: the locale file's
``phrases``, the packaged ``data/phrases.yaml`` entry of the locale, English's (the flow's own
prompts decide which locales a dialogue offers; this only fills in around them). A locale
without a locale file is refused (:class:`~itr_engine.errors.LocaleError`).
"""

from __future__ import annotations

from typing import Any

from .locale_file import packaged_phrases
from .vocabulary import locale_data

__all__ = ["agreeing", "ask", "count_of", "help_text", "phrase", "phrase_for", "phrases"]

FALLBACK = "en"


def _entry(locale: str, key: str) -> Any:
    own = locale_data(locale).get("phrases", {})
    if key in own:
        return own[key]
    table = packaged_phrases()
    return table.get(locale, {}).get(key, table[FALLBACK][key])


def phrase(locale: str, key: str) -> str:
    """The sentence ``key`` in ``locale`` (English if the locale lacks it)."""
    return str(_entry(locale, key))


def phrases(locale: str, key: str) -> list[str]:
    """The list ``key`` in ``locale`` (English if the locale lacks it): [singular, plural], levels 1-5."""
    return [str(x) for x in _entry(locale, key)]


def agreeing(locale: str, key: str, gender: str, *, elided: bool = False) -> str:
    """The sentence ``key`` in ``locale`` agreeing with a noun of ``gender`` (``m``/``f``; an entry
    may be one sentence for every noun, or one per gender, and ``elided`` for a noun that
    begins with a vowel where the locale elides: "Il n'y a pas d'assiette ...")."""
    entry = _entry(locale, key)
    if isinstance(entry, dict):
        return str(entry.get("elided") if elided and "elided" in entry else entry.get(gender, entry["m"]))
    return str(entry)


def phrase_for(locale: str, key: str, attribute: str) -> str:
    """The sentence of table ``key`` for ``attribute`` in ``locale`` (its ``other`` for an
    attribute it does not list)."""
    table = _entry(locale, key)
    return str(table.get(attribute) or table["other"])


def ask(locale: str, attribute: str, gender: str = "m") -> str:
    """The question for ``attribute`` in ``locale`` ("What kind of thing is it?" for category),
    about candidates of ``gender`` (an entry may have one per gender: "De quelle couleur est-elle ?")."""
    table = _entry(locale, "ask")
    entry = table.get(attribute) or table["other"].replace("{attribute}", attribute.replace("_", " "))
    return str(entry.get(gender, entry["m"]) if isinstance(entry, dict) else entry)


def help_text(locale: str, known: str, *, descriptions: bool) -> str:
    """What can be said now: the answers the question takes, a whole description if the flow
    takes one, and the commands that work at any question."""
    parts = [phrase(locale, "help").replace("{known}", known)] if known else []
    if descriptions:
        parts.append(phrase(locale, "help_describe"))
    return " ".join([*parts, phrase(locale, "help_commands")])


def count_of(n: int, noun: str, locale: str = FALLBACK) -> str:
    """"1 question", "3 questions" ("1 pregunta" in es): the number with its noun agreeing."""
    singular, plural = _entry(locale, noun)
    return f"{n} {singular if n == 1 else plural}"
