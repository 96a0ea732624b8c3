"""A locale file (``<locale>.yaml``), read and checked when its locale is first used.

The file is parsed (a file with a problem again with source positions, by ``flow/source.py``'s
safe loader), then its sections are checked against what the engine reads of them, so a broken file is one
:class:`~itr_engine.errors.LocaleError` naming the file, the line and the key, never a
``KeyError`` in the middle of a dialogue. What is required and what is optional is the table
below (docs/locales.md says it in words):

- ``say`` (required): how the engine names things. Every section of :data:`SAY` is required;
  those with keys need every key listed (the nouns' genders need an article each).
- ``understand`` (optional): the words answers are read with, laid out as ``vocabulary.yaml``;
  without it a locale is understood with English's words and its own ``say`` nouns and adjectives.
- ``phrases`` (optional): the engine's own sentences, laid out as one locale of
  ``data/phrases.yaml``; a phrase left out is the packaged one for the locale, else English's.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from typing import Any

import yaml

from .errors import FlowSyntaxError, LocaleError
from .flow.source import Path, Source, load_source
from .yaml12 import load_yaml12

__all__ = ["SAY", "SECTIONS", "packaged_phrases", "read_locale"]

#: The top-level sections a locale file may have (``say`` is the one required).
SECTIONS = ("understand", "say", "phrases")

_CELLS = ("top left", "top", "top right", "middle left", "centre", "middle right", "bottom left", "bottom",
          "bottom right")
_SIDES = ("left", "right", "top", "bottom")

#: What each section of ``say`` must be: ``"template"`` (one sentence with placeholders),
#: ``"noun"`` ([singular, plural, gender]), ``"plural"`` ([ending, replacement] pairs),
#: ``"table N"`` (attribute -> value -> N forms), or the keys a mapping of text (or, for
#: ``agree``, of [masculine, feminine]) must have.
SAY: dict[str, str | tuple[str, ...]] = {
    "article": ("m", "f"),
    "describe": "template", "what": "template", "counted": "template",
    "object": "noun", "plural": "plural", "nouns": "table 3", "adjectives": "table 4",
    "positions": _CELLS, "sides": _SIDES, "where": (*_SIDES, "middle"), "apart": (*_SIDES, "between"),
    "words": ("yes", "no", "none", "and", "or", "nothing", "menu_repeat", "menu_back"),
    "agree": ("this", "it", "one", "which", "none"),
}


@lru_cache(maxsize=1)
def packaged_phrases() -> dict[str, dict[str, Any]]:
    """``data/phrases.yaml``: the engine's sentences per locale (``en`` has every one)."""
    data = load_yaml12(resources.files("itr_engine").joinpath("data/phrases.yaml").read_text("utf-8"))
    assert isinstance(data, dict)
    return data


class _Check:
    def __init__(self, source: Source) -> None:
        self.source = source

    def fail(self, path: Path, message: str) -> LocaleError:
        line, _ = self.source.at(path)
        return LocaleError(message, file=self.source.file, line=line, key=".".join(str(p) for p in path))

    def get(self, data: Any, path: Path, what: str) -> Any:
        """``data`` must be a mapping; its value at ``path[-1]``, which must be there."""
        if path[-1] not in data:
            raise self.fail(path[:-1], f"missing {path[-1]!r} ({what})")
        return data[path[-1]]

    def mapping(self, value: Any, path: Path, what: str) -> dict[str, Any]:
        if not isinstance(value, dict):
            raise self.fail(path, f"must be a mapping ({what}), got {type(value).__name__}")
        return value

    def texts(self, value: Any, path: Path, n: int, what: str) -> None:
        if not (isinstance(value, list) and len(value) == n and all(isinstance(v, str) for v in value)):
            raise self.fail(path, f"must be a list of {n} words ({what}), got {value!r:.60}")

    def text(self, value: Any, path: Path, what: str) -> None:
        if not isinstance(value, str):
            raise self.fail(path, f"must be text ({what}), got {value!r:.60}")

    def say(self, say: dict[str, Any]) -> None:
        for name, shape in SAY.items():
            path: Path = ("say", name)
            value = self.get(say, path, "every locale's say section has it: docs/locales.md")
            if shape == "template":
                self.text(value, path, "a sentence with placeholders")
            elif shape == "noun":
                self.texts(value, path, 3, "singular, plural, gender")
            elif shape == "plural":
                if not isinstance(value, list) or not value:
                    raise self.fail(path, 'must be a list of [ending, replacement] pairs, the catch-all ["", ...] last')
                for i, pair in enumerate(value):
                    self.texts(pair, (*path, i), 2, "ending, replacement")
            elif isinstance(shape, str):  # "table N"
                n = int(shape.split()[1])
                forms = "singular, plural, gender" if n == 3 else "m, f, m plural, f plural"
                for attribute, entries in self.mapping(value, path, "attribute -> value -> forms").items():
                    for key, entry in self.mapping(entries, (*path, attribute), "value -> forms").items():
                        self.texts(entry, (*path, attribute, key), n, forms)
            else:
                table = self.mapping(value, path, f"with keys {', '.join(shape)}")
                for key in shape:
                    entry = self.get(table, (*path, key), f"{name} has {', '.join(shape)}")
                    if name == "agree":
                        self.texts(entry, (*path, key), 2, "masculine, feminine")
                    else:
                        self.text(entry, (*path, key), f"the word for {key!r}")
        genders = {str(e[2]) for t in say["nouns"].values() for e in t.values()} | {str(say["object"][2])}
        missing = sorted(genders - set(say["article"]))
        if missing:
            raise self.fail(("say", "article"), f"missing {missing[0]!r} (a noun here has that gender)")

    def phrases(self, phrases: dict[str, Any]) -> None:
        english = packaged_phrases()["en"]
        for key, value in phrases.items():
            path: Path = ("phrases", key)
            if key not in english:
                raise self.fail(path, f"no such phrase (the phrases: {', '.join(english)})")
            model = english[key]
            if isinstance(model, list):
                self.texts(value, path, len(model), f"as English's {key}")
            elif isinstance(model, dict):
                table = self.mapping(value, path, f"as English's {key}: {', '.join(model)}")
                self.get(table, (*path, "other"), "used for what the table does not list")
            elif not isinstance(value, str):
                self.mapping(value, path, "a sentence, or one per gender: m, f")


def read_locale(text: str, file: str) -> dict[str, Any]:
    """The data of a locale file's ``text`` (``file`` names it in errors), checked. A good file
    is parsed once, by the fast loader; a bad one again with positions, for the line."""
    try:
        data = load_yaml12(text)
    except yaml.YAMLError:
        pass
    else:
        try:
            return _checked(Source(file, data))
        except LocaleError:
            pass
    try:
        source = load_source(text, file)
    except FlowSyntaxError as exc:
        problem = exc.problems[0]
        raise LocaleError(problem.message, file=file, line=problem.line) from exc
    return _checked(source)


def _checked(source: Source) -> dict[str, Any]:
    check = _Check(source)
    data = check.mapping(source.data, (), "a locale file has the sections " + ", ".join(SECTIONS))
    for key in data:
        if key not in SECTIONS:
            raise check.fail((key,), f"no such section (a locale file has: {', '.join(SECTIONS)})")
    check.say(check.mapping(check.get(data, ("say",), "how the engine names things"), ("say",), "its sections"))
    check.mapping(data.get("understand", {}), ("understand",), "laid out as vocabulary.yaml")
    check.phrases(check.mapping(data.get("phrases", {}), ("phrases",), "phrase -> sentence"))
    return dict(data)
