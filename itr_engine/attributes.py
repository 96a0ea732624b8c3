"""What a scene object may carry besides its box: attributes, name -> value, for any names.

``shape`` and ``color`` take the vocabulary's words (or ``unknown``), as the thesis' blocks
do; every other attribute (``category``, ``material``, ``pattern``, ...) takes any word a
perception or a detector gives: the vocabulary is open. Names and values are normalised
(lower case, single spaces) and bounded, so a caller's data is never dropped and never
grows without limit.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping

from .errors import SceneError
from .suggest import suggest
from .vocabulary import vocabulary

__all__ = ["CLOSED", "MAX_ATTRIBUTES", "UNKNOWN", "check_attributes", "check_name", "check_value", "ordered_values"]

UNKNOWN = "unknown"
#: Attributes whose values come from the vocabulary (the others are open).
CLOSED = ("shape", "color")
MAX_ATTRIBUTES = 32
MAX_VALUE = 64
_NAME = re.compile(r"^[a-z][a-z0-9_]{0,31}$")
_SPACES = re.compile(r"\s+")


def _known(name: str) -> tuple[str, ...]:
    return (*(vocabulary().closed(name) or {}), UNKNOWN)


#: Names and values checked already, normalised (a scene of 10,000 objects says the same few
#: words again and again; only good ones are kept, and at most this many).
_CHECKED: dict[tuple[str, str], str] = {}
_MAX_CHECKED = 4096


def _remember(key: tuple[str, str], word: str) -> str:
    if len(_CHECKED) < _MAX_CHECKED:
        _CHECKED[key] = word
    return word


def check_value(name: str, value: object, where: str) -> str:
    """``value`` of attribute ``name``, normalised; a SceneError says what is wrong."""
    if type(value) is str and (name, value) in _CHECKED:
        return _CHECKED[(name, value)]
    if not isinstance(value, str) or not value.strip():
        shown = repr(value)[:60] if not isinstance(value, int) or abs(value) < 10**20 else "a huge number"
        raise SceneError(f"{name} must be a non-empty string, got {shown}", source=where)
    word = _SPACES.sub(" ", value.strip().lower())
    if len(word) > MAX_VALUE or not word.isprintable():
        raise SceneError(f"{name} must be printable text of at most {MAX_VALUE} characters", source=where)
    if name in CLOSED:
        known = _known(name)
        if word not in known:
            raise SceneError(f"unknown {name} {word!r} (known: {', '.join(known)}){suggest(word, known, cutoff=60)}",
                             source=where)
    return _remember((name, value), word) if type(value) is str else word


def check_name(name: object, where: str) -> str:
    """An attribute name, normalised (``colour`` is ``color``); a SceneError says what is wrong."""
    if type(name) is str and ("", name) in _CHECKED:
        return _CHECKED[("", name)]
    key = name.strip().lower() if isinstance(name, str) else ""
    key = "color" if key == "colour" else key
    if not _NAME.match(key):
        raise SceneError(f"an attribute name is a word of letters, digits and '_' (at most 32), got "
                         f"{str(name)[:40]!r}", source=where)
    return _remember(("", name), key) if type(name) is str else key


def check_attributes(raw: object, where: str) -> dict[str, str]:
    """A mapping of attribute name to value, each checked and normalised."""
    if not isinstance(raw, Mapping):
        raise SceneError(f"attributes must be a mapping of name to value, got {type(raw).__name__}", source=where)
    if len(raw) > MAX_ATTRIBUTES:
        raise SceneError(f"an object has at most {MAX_ATTRIBUTES} attributes, got {len(raw)}", source=where)
    out: dict[str, str] = {}
    for name, value in raw.items():
        key = check_name(name, where)
        out[key] = check_value(key, value, where)
    return out


#: At most this many alternative values per attribute (perception's top names).
MAX_ALTERNATIVES = 8


def check_alternatives(raw: object, where: str) -> dict[str, dict[str, float]]:
    """Perception's alternatives: attribute -> value -> probability (0-1, summing to at most 1),
    each name and value checked as an attribute's ("orange 0.55 / brown 0.40")."""
    if not isinstance(raw, Mapping):
        raise SceneError(f"alternatives must be a mapping of attribute to {{value: probability}}, got "
                         f"{type(raw).__name__}", source=where)
    if len(raw) > MAX_ATTRIBUTES:
        raise SceneError(f"alternatives for at most {MAX_ATTRIBUTES} attributes, got {len(raw)}", source=where)
    out: dict[str, dict[str, float]] = {}
    for name, values in raw.items():
        key = check_name(name, where)
        if not isinstance(values, Mapping) or not values or len(values) > MAX_ALTERNATIVES:
            raise SceneError(f"alternatives.{key} must map 1 to {MAX_ALTERNATIVES} values to probabilities",
                             source=where)
        probs: dict[str, float] = {}
        for value, p in values.items():
            if isinstance(p, bool) or not isinstance(p, (int, float)) or not math.isfinite(p) or not 0 <= p <= 1:
                raise SceneError(f"alternatives.{key}.{str(value)[:40]} must be a probability from 0 to 1, "
                                 f"got {str(p)[:40]}", source=where)
            name = check_value(key, value, where)
            if name in probs:
                raise SceneError(f"alternatives.{key} names {name!r} twice", source=where)
            probs[name] = float(p)
        if sum(probs.values()) > 1.0 + 1e-6:
            raise SceneError(f"alternatives.{key}: probabilities sum to {sum(probs.values()):.3f}, more than 1",
                             source=where)
        out[key] = probs
    return out


def ordered_values(attribute: str, values: Iterable[str]) -> list[str]:
    """The known ``values`` of ``attribute`` once each (``unknown`` left out): in the
    vocabulary's order for a closed attribute, alphabetical for an open one."""
    held = set(values) - {UNKNOWN}
    closed = vocabulary().closed(attribute)
    return [v for v in closed if v in held] if closed is not None else sorted(held)
