"""A flow's own words: ``vocabulary:``, inline or in a file beside the flow, for all locales
or per locale.

```yaml
vocabulary:                       # for every locale
  category: {mug: [cup, cups], glass: [tumbler]}
  es:                             # a locale code: words for that locale only
    category: {mug: [taza, tazas]}
vocabulary: kitchen_words.yaml    # or a file (beside the flow or below it) of the same form
```

A key is a locale when its value maps attributes to values (a level deeper than an
attribute's); a deployment keeps its words in a file its flows name.
"""

from __future__ import annotations

import re
from pathlib import Path as FsPath
from typing import Any

from ..attributes import check_name
from ..errors import FlowError, ItrError, Problem
from ..files import read_capped
from .reader import Reader
from .source import MAX_BYTES, Path, load_source

__all__ = ["ALL_LOCALES", "FlowWords", "read_vocabulary", "synonyms"]

#: locale ("" for every locale) -> attribute -> value -> words
FlowWords = dict[str, dict[str, dict[str, tuple[str, ...]]]]
ALL_LOCALES = ""
_LOCALE = re.compile(r"^[a-z]{2,3}(-[A-Za-z]{2,4})?$")


def _words(v: str) -> str:
    return " ".join(v.lower().split())


def _attributes(r: Reader, raw: dict[Any, Any], path: Path) -> dict[str, dict[str, tuple[str, ...]]]:
    out: dict[str, dict[str, tuple[str, ...]]] = {}
    for attribute, values in raw.items():
        where = (*path, str(attribute))
        try:
            name = check_name(attribute, "vocabulary")
        except ItrError as exc:
            r.fail(where, str(exc), key=True)
            continue
        if not isinstance(values, dict) or not all(
                isinstance(v, str) and isinstance(ws, list) and all(isinstance(w, str) and w.strip() for w in ws)
                for v, ws in values.items()):
            r.fail(where, f"the words for {name} map each value to a list of words (e.g. mug: [cup, beaker])")
            continue
        out[name] = {_words(v): tuple(_words(w) for w in ws) for v, ws in values.items()}
    return out


def _is_locale(key: Any, value: Any) -> bool:
    return isinstance(key, str) and bool(_LOCALE.match(key)) and isinstance(value, dict) and bool(value) and all(
        isinstance(v, dict) and all(isinstance(ws, list) for ws in v.values()) for v in value.values())


def _from_file(r: Reader, ref: str, base: FsPath) -> tuple[Reader, Any] | None:
    path: Path = ("vocabulary",)
    file = base / ref
    try:
        inside = not FsPath(ref).is_absolute() and file.resolve().is_relative_to(base.resolve())
    except (OSError, ValueError):
        inside = False
    if not inside:
        r.fail(path, f"vocabulary file {ref!r} is outside this flow's folder (it is a file beside the flow or "
               "below it)")
        return None
    try:
        text = read_capped(file, MAX_BYTES, lambda why: FlowError([Problem(str(file), 1, 1, why)]))
        source = load_source(text, str(file))
    except FlowError as exc:
        r.fail(path, f"vocabulary file {ref!r} cannot be read: {exc.problems[0].message}")
        return None
    return Reader(source, r.problems), source.data


def read_vocabulary(r: Reader, raw: Any, base: FsPath) -> FlowWords:
    """The flow's words, by locale; every problem reported with its position."""
    path: Path = ()
    if isinstance(raw, str):
        got = _from_file(r, raw, base)
        if got is None:
            return {}
        r, raw = got
    else:
        path = ("vocabulary",)
    if not isinstance(raw, dict):
        r.fail(path, "'vocabulary' maps attributes to their values' words, e.g. {category: {mug: [cup]}}, or "
               "names a file of them")
        return {}
    every = {k: v for k, v in raw.items() if not _is_locale(k, v)}
    out: FlowWords = {ALL_LOCALES: _attributes(r, every, path)}
    for locale, section in raw.items():
        if _is_locale(locale, section):
            out[locale] = _attributes(r, section, (*path, locale))
    return out


def synonyms(words: FlowWords, locale: str, attribute: str) -> dict[str, tuple[str, ...]]:
    """The flow's words for ``attribute``'s values in ``locale`` (its words for every locale too)."""
    every, here = words.get(ALL_LOCALES, {}).get(attribute, {}), words.get(locale, {}).get(attribute, {})
    return {v: (*every.get(v, ()), *here.get(v, ())) for v in {**every, **here}}
