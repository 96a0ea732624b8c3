"""``itr calibrate``: the thesis' calibration of the clutter categories from people's ratings
(Section 3.3, Tables 7-9), step by step, and the same for the workload from the questions asked
(Tables 10-11). docs/calibration.md writes the method out.

1. per image, the mean and the (sample) standard deviation of its ratings (Table 7);
2. an image's level is its mean rounded half up (Table 7 prints 2.5 as 3 and 4.5 as 5);
3. per level, the images of that level with the least deviation (the ones people agree on most);
4. their Feature Congestion values give the level's range, lowest to highest (Table 8);
5. the ranges overlap: each image's final level is the mean of the levels whose range holds its
   value, rounded half up (Table 9); in no range, the nearest range's level.
"""

from __future__ import annotations

import csv
import math
import statistics
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from ..errors import CategoriesError
from ..files import read_text_capped
from .categories import LEVELS, Categories, thesis_categories

__all__ = [
    "RATING_FIELDS",
    "Agreement",
    "Calibration",
    "Survey",
    "WorkloadCalibration",
    "agreement",
    "calibrate",
    "half_up",
    "least_deviation",
    "read_fc",
    "read_survey",
]

#: The columns of a survey file (``itr survey`` appends rows; a row is a rating, or with
#: ``object`` and ``questions`` the questions one object took).
RATING_FIELDS = ("image", "rater", "rating", "time", "object", "questions")


def half_up(x: float) -> int:
    return math.floor(x + 0.5)


@dataclass(frozen=True)
class Agreement:
    """What the raters said of one item (an image, or an object's questions)."""

    values: tuple[float, ...]

    @property
    def mean(self) -> float:
        return statistics.fmean(self.values)

    @property
    def sd(self) -> float:
        """The sample standard deviation (Table 7's δ); 0 for one value."""
        return statistics.stdev(self.values) if len(self.values) > 1 else 0.0

    @property
    def level(self) -> int:
        return half_up(self.mean)


def agreement(values: Mapping[str, Iterable[float]]) -> dict[str, Agreement]:
    return {k: Agreement(tuple(float(x) for x in v)) for k, v in values.items()}


def least_deviation(items: Mapping[str, Agreement], level_of: Mapping[str, int]) -> dict[int, list[str]]:
    """Per level, the items of that level whose deviation is the least (step 3); a level no item has
    is left out. Deviations equal to 3 decimals (as Table 7 prints them) count as equal."""
    out: dict[int, list[str]] = {}
    for level in LEVELS:
        mine = [k for k in items if level_of[k] == level]
        if mine:
            least = min(round(items[k].sd, 3) for k in mine)
            out[level] = sorted(k for k in mine if round(items[k].sd, 3) == least)
    return out


def _ranges(chosen: Mapping[int, list[str]], value: Mapping[str, float]) -> dict[int, tuple[float, float]]:
    """Each level's range: its items' lowest and highest value, to 4 decimals as the thesis prints
    them, rounded outwards so that the items stay inside."""
    def down(x: float) -> float:
        return math.floor(x * 1e4 + 1e-6) / 1e4

    def up(x: float) -> float:
        return math.ceil(x * 1e4 - 1e-6) / 1e4
    return {level: (down(min(value[k] for k in keys)), up(max(value[k] for k in keys)))
            for level, keys in chosen.items()}


def _fill(ranges: dict[int, tuple[float, float]]) -> tuple[dict[int, tuple[float, float]], list[int]]:
    """Every level with a range: one no item was given spans the gap between its neighbours'
    ranges; below the lowest level given, it is the lowest value of all; above the highest, the
    highest of all."""
    if not ranges:
        raise CategoriesError("no item could be put in any level (no ratings with values)", file="<calibration>")
    out, filled = dict(ranges), []
    bottom, top = min(lo for lo, _ in ranges.values()), max(hi for _, hi in ranges.values())
    for level in LEVELS:
        if level in out:
            continue
        below = [ranges[k][1] for k in LEVELS if k < level and k in ranges]
        above = [ranges[k][0] for k in LEVELS if k > level and k in ranges]
        lo = below[-1] if below else bottom
        hi = above[0] if above else top
        if not below:
            hi = bottom
        if not above:
            lo = top
        out[level] = (min(lo, hi), max(lo, hi))
        filled.append(level)
    return dict(sorted(out.items())), filled


@dataclass
class Survey:
    """A survey file read: each rater's last rating per image, each rater's last count of questions
    per (image, object)."""

    file: str
    ratings: dict[str, dict[str, int]] = field(default_factory=dict)  # image -> rater -> 1-5
    questions: dict[tuple[str, int], dict[str, int]] = field(default_factory=dict)  # (image, object) -> rater -> NOQ

    def images(self) -> dict[str, Agreement]:
        return agreement({k: v.values() for k, v in self.ratings.items()})

    def objects(self) -> dict[tuple[str, int], Agreement]:
        return {k: Agreement(tuple(float(x) for x in v.values())) for k, v in self.questions.items()}


def _int(text: str | None, what: str, file: str, line: int, lo: int, hi: int) -> int:
    try:
        value = int(str(text).strip())
    except ValueError:
        raise CategoriesError(f"{what} must be a whole number {lo}-{hi}, not {text!r}", file=file, line=line) from None
    if not lo <= value <= hi:
        raise CategoriesError(f"{what} must be {lo}-{hi}, not {value}", file=file, line=line)
    return value


def read_survey(path: str | Path) -> Survey:
    """A survey CSV (``itr survey`` writes it: image, rater, rating, time[, object, questions]);
    each problem names its line. Images are keyed by file name."""
    file = str(path)
    text = read_text_capped(path, lambda why: CategoriesError(why, file=file))
    rows = csv.DictReader(text.splitlines())
    missing = [c for c in ("image", "rater") if c not in (rows.fieldnames or [])]
    if missing or not {"rating", "questions"} & set(rows.fieldnames or []):
        raise CategoriesError(f"not a survey file: the first line names the columns {', '.join(RATING_FIELDS[:4])} "
                              f"(got {', '.join(rows.fieldnames or []) or 'nothing'})", file=file, line=1)
    survey = Survey(file)
    for row in rows:
        line = rows.line_num
        image, rater = Path((row.get("image") or "").strip()).name, (row.get("rater") or "").strip()
        if not image or not rater:
            raise CategoriesError("a row names its image and its rater", file=file, line=line)
        if (row.get("questions") or "").strip():
            obj = _int(row.get("object"), "object", file, line, 0, 10**6)
            survey.questions.setdefault((image, obj), {})[rater] = _int(row["questions"], "questions", file, line,
                                                                         0, 1000)
        else:
            survey.ratings.setdefault(image, {})[rater] = _int(row.get("rating"), "rating", file, line, 1, 5)
    if not survey.ratings:
        raise CategoriesError("no ratings in it", file=file)
    return survey


def read_fc(path: str | Path) -> dict[str, float]:
    """Feature Congestion per image file name, from ``itr clutter DIR --csv`` (unreadable rows skipped)."""
    file = str(path)
    text = read_text_capped(path, lambda why: CategoriesError(why, file=file))
    rows = csv.DictReader(text.splitlines())
    if not {"image", "feature_congestion"} <= set(rows.fieldnames or []):
        raise CategoriesError("not a Feature Congestion file: it has the columns image, feature_congestion "
                              "(as itr clutter DIR --csv writes)", file=file, line=1)
    out = {}
    for row in rows:
        if (row.get("error") or "").strip():
            continue
        try:
            out[Path(row["image"]).name] = float(row["feature_congestion"])
        except ValueError:
            raise CategoriesError(f"feature_congestion {row['feature_congestion']!r} is not a number", file=file,
                                  line=rows.line_num) from None
    return out


@dataclass(frozen=True)
class WorkloadCalibration:
    """What :func:`calibrate` found for the workload levels (Tables 10-11), from the objects'
    questions: ``levels`` each object's NOQ level (by ``IMAGE#OBJECT``), ``chosen`` the objects
    of a level that agree most, ``ranges`` their W, ``medians`` and ``final`` the rising bounds
    between levels (``empty``: a level left with none), ``percent_match`` Table 12's figure."""

    objects: int
    chosen: dict[int, list[str]]
    ranges: dict[int, tuple[float, float]]
    medians: dict[int, float]
    filled: list[int]
    final: dict[int, tuple[float, float]]
    empty: list[int]
    levels: dict[str, int]
    percent_match: dict[int, float]

    def to_dict(self) -> dict[str, Any]:
        """JSON (``itr calibrate --json``'s ``workload``)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass
class Calibration:
    """What :func:`calibrate` found, every step kept for the report (Tables 7-9, and 10-11)."""

    images: dict[str, Agreement]  # Table 7
    fc: dict[str, float]
    chosen: dict[int, list[str]]  # step 3
    ranges: dict[int, tuple[float, float]]  # Table 8
    filled: list[int]  # levels no image had, spanning their neighbours' gap
    final: dict[str, int]  # Table 9
    unmatched: list[str]  # rated images with no Feature Congestion value
    categories: Categories
    workload: WorkloadCalibration | None = None


def calibrate(images: Mapping[str, Agreement], fc: Mapping[str, float], *, base: Categories | None = None,
              objects: Mapping[tuple[str, int], Agreement] | None = None,
              workloads: Mapping[tuple[str, int], float] | None = None, source: str = "<calibration>") -> Calibration:
    """The thesis' method over ``images`` (each image's ratings) and ``fc`` (its Feature Congestion),
    by file name; with ``objects`` (each object's questions) and ``workloads`` (its W), the workload
    levels the same way. Sections not calibrated are ``base``'s (the thesis')."""
    base = base or thesis_categories()
    rated = {k: a for k, a in images.items() if k in fc}
    if not rated:
        raise CategoriesError(f"none of the {len(images)} rated images has a Feature Congestion value (images are "
                              "matched by file name)", file=source)
    levels = {k: a.level for k, a in rated.items()}
    chosen = least_deviation(rated, levels)
    ranges, filled = _fill(_ranges(chosen, fc))
    cats = replace(base, source=source, feature_congestion=ranges, about="calibrated by itr calibrate from "
                   f"{len(rated)} images' ratings")
    final = {k: cats.fc_category(fc[k]) for k in sorted(rated, key=lambda k: fc[k])}
    out = Calibration(dict(images), dict(fc), chosen, ranges, filled, final,
                      sorted(k for k in images if k not in fc), cats)
    if objects and workloads:
        _calibrate_workload(out, objects, workloads)
    out.categories = replace(out.categories, calibration={"images": len(rated), "raters": max(
        len(a.values) for a in rated.values()), "chosen": {k: v for k, v in chosen.items()},
        "filled_levels": filled, **({"objects": out.workload.objects} if out.workload else {})})
    return out


def _calibrate_workload(out: Calibration, objects: Mapping[tuple[str, int], Agreement],
                        workloads: Mapping[tuple[str, int], float]) -> None:
    """Tables 10-11 the same way: an object's level is its mean questions' NOQ level (Table 11), the
    objects of a level that agree most give its workload range. Those ranges overlap far more than
    Feature Congestion's (W = e^C spans 1 to 10^7, and objects of one NOQ level span most of it), so the
    file's levels are not resolved by averaging: the bound between two levels lies halfway, on W's
    exponential scale, between the median workloads of their chosen objects, and the bounds rise (a
    level whose median is not above the one below is then empty)."""
    known = {k: a for k, a in objects.items() if k in workloads}
    if not known:
        return
    cats = out.categories
    names = {k: f"{k[0]}#{k[1]}" for k in known}
    items = {names[k]: a for k, a in known.items()}
    level_of = {names[k]: cats.noq_category(half_up(a.mean)) for k, a in known.items()}
    w = {names[k]: workloads[k] for k in known}
    chosen = least_deviation(items, level_of)
    raw, filled = _fill(_ranges(chosen, w))
    medians = {level: statistics.median(w[k] for k in keys) for level, keys in chosen.items()}
    for level in filled:  # no object of this level: its range's middle
        medians[level] = math.sqrt(raw[level][0] * raw[level][1]) if raw[level][0] > 0 else raw[level][1]
    rising: dict[int, tuple[float, float]] = {}
    top = 0.0
    for level in LEVELS:
        lo = top
        if level < LEVELS[-1]:
            top = max(top, round(math.sqrt(medians[level] * medians[level + 1]), 4))
        rising[level] = (lo, math.inf if level == LEVELS[-1] else top)
    empty = [k for k in LEVELS[1:-1] if rising[k][1] <= rising[k - 1][1]]
    calibrated = replace(cats, workload=rising, questions_by="the survey's dialogues")
    # Table 12's figure for the survey: per NOQ level, the objects whose W is of the same level
    match = {level: [calibrated.workload_category(w[k]) == level for k in level_of if level_of[k] == level]
             for level in LEVELS}
    percent = {level: round(100 * sum(m) / len(m), 2) for level, m in match.items() if m}
    out.workload = WorkloadCalibration(len(known), chosen, raw, medians, filled, rising, empty, level_of, percent)
    out.categories = calibrated
