"""The thesis' tables as data (``data/thesis_tables.yaml``, ``data/categories.yaml``) and lookups."""

from __future__ import annotations

import bisect
import csv
import io
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from typing import Any, cast

from ..yaml12 import load_yaml12

__all__ = ["Category", "appendix_b", "category", "noq_category", "tables", "upper_category",
           "workload_category"]


def _text(name: str) -> str:
    return resources.files("itr_engine").joinpath(f"data/{name}").read_text("utf-8")


@lru_cache(maxsize=1)
def tables() -> dict[str, Any]:
    """Tables 7 and 9-13, the worked examples and M (``data/thesis_tables.yaml``)."""
    return cast(dict[str, Any], load_yaml12(_text("thesis_tables.yaml")))


@lru_cache(maxsize=1)
def _meanings() -> dict[str, Any]:
    return cast(dict[str, Any], load_yaml12(_text("categories.yaml")))


@dataclass(frozen=True)
class Category:
    """A clutter category 1-5 with what it means to a person, in one language."""

    level: int
    words: str  # Table 6: what it says of a scene ("Extremely Cluttered")
    short: str
    color: str  # hex, green (1) to red (5)
    questions: str  # Table 11's range of questions to expect
    object: str = ""  # what it says of one object, read before ``single_out``: "very hard" (to single out)
    single_out: str = "to single out"

    @property
    def sentence(self) -> str:
        return str(_meanings()["sentence"]).format(short=self.short, questions=self.questions)

    @property
    def object_words(self) -> str:
        """What the category says of one object: "very hard to single out"."""
        return f"{self.object} {self.single_out}"

    def to_dict(self) -> dict[str, Any]:
        return {"level": self.level, "words": self.words, "object_words": self.object_words, "color": self.color,
                "sentence": self.sentence}


def category(level: int, locale: str | None = None) -> Category:
    """Category ``level`` (1-5), its words in ``locale`` (``data/categories.yaml``; English by
    default, and for whatever a locale leaves out)."""
    meanings = _meanings()
    info = meanings["categories"][level]
    there = meanings.get("locales", {}).get(locale or "en", {})
    own = {**info, **there.get("categories", {}).get(level, {})}
    return Category(level, str(own["words"]), str(info["short"]), str(info["color"]), str(info["questions"]),
                    str(own["object"]), str(there.get("single_out", meanings["single_out"])))


def _lowest_fitting(value: float, uppers: list[float]) -> int:
    """1-based index of the first upper bound not exceeded; above all of them: the last."""
    return min(bisect.bisect_left(uppers, value) + 1, len(uppers))


def workload_category(w: float) -> int:
    """Table 10: the lowest category whose upper bound ``w`` does not exceed (the table has gaps).

    The bounds are workloads of Appendix B objects printed to 4 decimals, so ``w`` is rounded to
    4 decimals first: W = 5.81244 of image 94's knife *is* the 5.8124 that closes category 3.
    """
    ranges = tables()["workload_categories"]
    return _lowest_fitting(round(w, 4), [float(ranges[k][1]) for k in sorted(ranges)])


def noq_category(noq: int) -> int:
    """Table 11: 1-2 questions -> 1, 3-4 -> 2, 5-6 -> 3, 7-8 -> 4, 9 or more (50: not found) -> 5."""
    ranges = tables()["noq_categories"]
    return _lowest_fitting(noq, [float(ranges[k][1]) for k in sorted(ranges) if k != max(ranges)] + [float("inf")])


def upper_category(value: float, key: str) -> int:
    """Table 13: ``key`` is ``averaged_object_clutter_upper`` or ``scene_clutter_upper``."""
    return _lowest_fitting(value, [float(v) for v in tables()[key]])


@lru_cache(maxsize=1)
def appendix_b() -> list[dict[str, Any]]:
    """The 507 objects of Appendix B: image, object, noq, alpha, V, E, C, W."""
    rows = []
    for r in csv.DictReader(io.StringIO(_text("appendix_b.csv"))):
        rows.append({"image": int(r["image"]), "object": r["object"], "noq": int(r["noq"]), "alpha": int(r["alpha"]),
                     **{k: float(r[k]) for k in ("V", "E", "C", "W")}})
    return rows
