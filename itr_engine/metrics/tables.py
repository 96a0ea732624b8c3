"""The thesis' tables as data (``data/thesis_tables.yaml``), and the category lookups by the categories
in use (:mod:`.categories`: the thesis' ``data/categories.yaml`` unless a calibrated file is given)."""

from __future__ import annotations

import csv
import io
from functools import lru_cache
from importlib import resources
from typing import Any, cast

from ..yaml12 import load_yaml12
from .categories import Categories, Category, thesis_categories

__all__ = ["Category", "appendix_b", "category", "fc_category", "noq_category", "tables", "upper_category",
           "workload_category"]


def _text(name: str) -> str:
    return resources.files("itr_engine").joinpath(f"data/{name}").read_text("utf-8")


@lru_cache(maxsize=1)
def tables() -> dict[str, Any]:
    """Tables 7, 9, 12, the worked examples and M (``data/thesis_tables.yaml``)."""
    return cast(dict[str, Any], load_yaml12(_text("thesis_tables.yaml")))


def category(level: int, locale: str | None = None, categories: Categories | None = None) -> Category:
    """What level 1-5 means (Table 6's words, what it says of one object, colour, questions to
    expect), by ``categories`` (default: the thesis'), in ``locale`` (default English)."""
    return (categories or thesis_categories()).category(level, locale)


def workload_category(w: float, categories: Categories | None = None) -> int:
    """Table 10 (or a calibrated file's workload ranges): see :meth:`Categories.workload_category`."""
    return (categories or thesis_categories()).workload_category(w)


def noq_category(noq: int, categories: Categories | None = None) -> int:
    """Table 11: 1-2 questions -> 1, 3-4 -> 2, 5-6 -> 3, 7-8 -> 4, 9 or more (50: not found) -> 5."""
    return (categories or thesis_categories()).noq_category(noq)


def upper_category(value: float, key: str, categories: Categories | None = None) -> int:
    """Table 13: ``key`` is ``averaged_object_clutter_upper`` or ``scene_clutter_upper``."""
    return (categories or thesis_categories()).upper_category(value, key)


def fc_category(value: float, categories: Categories | None = None) -> int:
    """Tables 8-9: the level of a Feature Congestion value (see :meth:`Categories.fc_category`)."""
    return (categories or thesis_categories()).fc_category(value)


@lru_cache(maxsize=1)
def appendix_b() -> list[dict[str, Any]]:
    """The 507 objects of Appendix B: image, object, noq, alpha, V, E, C, W."""
    rows = []
    for r in csv.DictReader(io.StringIO(_text("appendix_b.csv"))):
        rows.append({"image": int(r["image"]), "object": r["object"], "noq": int(r["noq"]), "alpha": int(r["alpha"]),
                     **{k: float(r[k]) for k in ("V", "E", "C", "W")}})
    return rows
