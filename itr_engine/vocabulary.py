"""The word lists itr_engine understands, loaded from ``data/vocabulary.yaml``.

Loaded on first use (never at import time) and cached; nothing here is an if-chain
of words: add a synonym to the data file and every inquiry understands it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from typing import Any

from .yaml12 import load_yaml12

__all__ = ["Vocabulary", "vocabulary"]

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


@lru_cache(maxsize=1)
def vocabulary() -> Vocabulary:
    """The packaged vocabulary (parsed once)."""
    text = resources.files("itr_engine").joinpath("data/vocabulary.yaml").read_text("utf-8")
    raw: Any = load_yaml12(text)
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
