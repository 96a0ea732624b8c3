"""The word lists itr_engine understands, loaded from ``data/vocabulary.yaml``.

Loaded on first use (never at import time) and cached; nothing here is an if-chain
of words: add a synonym to the data file and every inquiry understands it. Another
locale's words (``data/locales/<locale>.yaml``, its ``understand`` section, laid out as
``vocabulary.yaml``) come first and the English ones stay understood after them (people
mix: "la taza red"). A locale without a file is refused (:class:`~itr_engine.errors.LocaleError`
naming the locales there are), never understood in English.

The locales are the files there, ``data/locales/*.yaml`` (:func:`locales`), and those of
the folders named in ``ITR_LOCALES`` (``os.pathsep``-separated, before the packaged ones: a
host adds or mends a language without touching the package), listed once, when the locales
are first needed. A file is read and checked (``locale_file.py``) when its locale is first
used, so a broken ``de.yaml`` stops only what speaks German.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cache, cached_property, lru_cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .errors import LocaleError
from .locale_file import read_locale
from .yaml12 import load_yaml12

if TYPE_CHECKING:
    from importlib.resources.abc import Traversable

__all__ = ["LOCALE_PATH", "Vocabulary", "check_locale_words", "locale_data", "locales", "vocabulary"]

#: The locale whose words are ``vocabulary.yaml``'s own.
BASE = "en"
#: The environment variable naming more folders of ``<locale>.yaml`` files.
LOCALE_PATH = "ITR_LOCALES"

Lexicon = dict[str, tuple[str, ...]]


def _lexicon(raw: dict[str, Any]) -> Lexicon:
    return {str(k): tuple(str(w).lower() for w in v) for k, v in raw.items()}


@dataclass(frozen=True)
class Vocabulary:
    shapes: Lexicon
    colors: Lexicon
    yes: tuple[str, ...]
    no: tuple[str, ...]
    sides: Lexicon
    opposite: dict[str, str]
    commands: Lexicon
    numbers: Lexicon
    menu_keys: dict[str, str]
    filler: frozenset[str]
    rows: tuple[str, ...]
    columns: tuple[str, ...]
    centre: str
    fuzzy_cutoff: float
    fuzzy_min_length: int
    attributes: tuple[str, ...] = ()
    values: dict[str, Lexicon] = field(default_factory=dict)
    references: dict[str, Any] = field(default_factory=dict)  # how people refer in one breath (reference/parse.py)

    @cached_property
    def known(self) -> frozenset[str]:
        """Every single word of the vocabulary's word lists: a word listed for one meaning is
        never taken for a misspelling of another ("verte" is green, not "verre")."""
        lists = [self.shapes, self.colors, self.sides, self.commands, self.numbers, *self.values.values(),
                 {"": self.yes}, {"": self.no}]
        return frozenset(w for lexicon in lists for ws in lexicon.values() for p in ws for w in p.split())

    @property
    def yes_no(self) -> Lexicon:
        return {"yes": self.yes, "no": self.no}

    def side_lexicon(self, side: str) -> Lexicon:
        """Yes/no words for "is it on the <side>?", side words included."""
        other = self.opposite[side]
        return {"yes": self.yes + self.sides[side], "no": self.no + self.sides[other]}

    def closed(self, attribute: str) -> Lexicon | None:
        """The word list of a closed attribute (shape, colour), ``None`` for an open one."""
        return {"shape": self.shapes, "color": self.colors}.get(attribute)

    def rank(self, attribute: str) -> tuple[int, str]:
        """Where ``attribute`` comes in the order a policy tries attributes in."""
        order = self.attributes
        return (order.index(attribute) if attribute in order else len(order), attribute)


def _read(name: str) -> Any:
    return load_yaml12(resources.files("itr_engine").joinpath(f"data/{name}").read_text("utf-8"))


@lru_cache(maxsize=1)
def _files() -> Mapping[str, Traversable]:
    folders: list[Traversable] = [Path(p) for p in os.environ.get(LOCALE_PATH, "").split(os.pathsep) if p]
    folders.append(resources.files("itr_engine").joinpath("data/locales"))
    out: dict[str, Traversable] = {}
    for folder in reversed(folders):  # the first folder naming a locale wins
        if folder.is_dir():
            out.update({f.name.removesuffix(".yaml"): f for f in folder.iterdir() if f.name.endswith(".yaml")})
    return out


@lru_cache(maxsize=1)
def locales() -> tuple[str, ...]:
    """The locales with words: one ``<locale>.yaml`` each (packaged, or in ``ITR_LOCALES``), sorted."""
    return tuple(sorted(_files()))


def check_locale_words(locale: str) -> str:
    """``locale`` if the engine has words for it (its file read and checked), else a
    :class:`~itr_engine.errors.LocaleError` naming the locales it has words for."""
    if not isinstance(locale, str) or locale not in locales():
        raise LocaleError(f"no words for locale {locale!r} (locales with words: {', '.join(locales())}; a host "
                          f"adds one with a <locale>.yaml in a folder named in {LOCALE_PATH})")
    _locale_file(locale)
    return locale


def locale_data(locale: str) -> dict[str, Any]:
    """``<locale>.yaml``, checked (a :class:`~itr_engine.errors.LocaleError` for a locale without
    one, or a file that cannot be used)."""
    return _locale_file(check_locale_words(locale))


@cache  # one entry per locale file
def _locale_file(locale: str) -> dict[str, Any]:
    file = _files()[locale]
    return read_locale(file.read_text("utf-8"), str(file))


def _merge(first: Any, then: Any) -> Any:
    """``first``'s words before ``then``'s, section by section (a list is both, once each)."""
    if isinstance(first, dict) and isinstance(then, dict):
        return {**then, **{k: _merge(v, then[k]) if k in then else v for k, v in first.items()}}
    if isinstance(first, list) and isinstance(then, list):
        return list(dict.fromkeys([*first, *then]))
    return first


def _said(say: dict[str, Any]) -> dict[str, Any]:
    """The words a locale names values with (``say``'s nouns and adjectives, every form), as
    ``understand`` lays them out: a person may answer with them."""
    nouns, adjectives = say.get("nouns", {}), say.get("adjectives", {})
    forms = {a: {v: list(dict.fromkeys(f[:2])) for v, f in vs.items()} for a, vs in nouns.items()}
    forms.update({a: {v: list(dict.fromkeys(f)) for v, f in vs.items()} for a, vs in adjectives.items()})
    closed = {"shape": "shapes", "color": "colors"}
    out: dict[str, Any] = {"values": {}}
    for attribute, words in forms.items():
        if attribute in closed:
            out[closed[attribute]] = words
        else:
            out["values"][attribute] = words
    return out


def vocabulary(locale: str = BASE) -> Vocabulary:
    """The vocabulary answers in ``locale`` are understood with (parsed once per locale; a
    :class:`~itr_engine.errors.LocaleError` for a locale without words)."""
    return _vocabulary(check_locale_words(locale))


@cache  # one entry per locale file
def _vocabulary(locale: str) -> Vocabulary:
    raw: Any = _read("vocabulary.yaml")
    if locale != BASE:
        data = _locale_file(locale)
        raw = _merge(_merge(data.get("understand", {}), _said(data.get("say", {}))), raw)
    return Vocabulary(
        shapes=_lexicon(raw["shapes"]),
        colors=_lexicon(raw["colors"]),
        yes=tuple(str(w) for w in raw["yes"]),
        no=tuple(str(w) for w in raw["no"]),
        sides=_lexicon(raw["sides"]),
        opposite={str(k): str(v) for k, v in raw["opposite"].items()},
        commands=_lexicon(raw["commands"]),
        numbers=_lexicon(raw["numbers"]),
        menu_keys={str(k): str(v) for k, v in raw["menu_keys"].items()},
        filler=frozenset(str(w) for w in raw["filler"]),
        rows=tuple(raw["positions"]["rows"]),
        columns=tuple(raw["positions"]["columns"]),
        centre=str(raw["positions"]["centre"]),
        fuzzy_cutoff=float(raw["fuzzy"]["cutoff"]),
        fuzzy_min_length=int(raw["fuzzy"]["min_length"]),
        attributes=tuple(str(a) for a in raw["attributes"]),
        values={str(a): _lexicon(words) for a, words in raw["values"].items()},
        references=dict(raw["references"]),
    )
