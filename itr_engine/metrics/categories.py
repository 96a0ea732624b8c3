"""The clutter categories: one object, read from a categories file (``data/categories.yaml``, the
thesis' numbers, by default; ``itr calibrate`` writes others), with every lookup that puts a value
in a level: Feature Congestion (Tables 8-9), workload (Table 10), questions (Table 11), scene and
averaged object clutter (Table 13). docs/calibration.md describes the format."""

from __future__ import annotations

import bisect
import itertools
import math
from dataclasses import dataclass, field, replace
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, cast

import yaml

from ..checked import Fields
from ..errors import CategoriesError
from ..files import read_text_capped
from ..vocabulary import check_locale_words
from ..yaml12 import Yaml12Loader, _FastLoader, load_yaml12

__all__ = ["FORMAT", "LEVELS", "Categories", "Category", "load_categories", "read_categories", "thesis_categories"]

FORMAT = "itr-categories 1"
LEVELS = (1, 2, 3, 4, 5)  # Table 6's five levels
_RANGES = ("feature_congestion", "workload", "questions")
_UPPERS = ("averaged_object_clutter_upper", "scene_clutter_upper")
_KEYS = ("format", "about", "levels", *_RANGES, "questions_by", *_UPPERS, "calibration")
_LEVEL_KEYS = ("words", "short", "color")


@dataclass(frozen=True)
class Category:
    """A clutter level 1-5 with what it means to a person."""

    level: int
    words: str  # Table 6
    short: str
    color: str  # hex, green (1) to red (5)
    questions: str  # the range of questions to expect ("3-4", "9 or more")
    questions_by: str = "the thesis' method"
    object: str = ""  # what it says of one object, read before ``single_out``: "very hard" (to single out)
    single_out: str = "to single out"

    @property
    def sentence(self) -> str:
        return f"{self.short}: {self.questions} questions with {self.questions_by}"

    @property
    def object_words(self) -> str:
        """What the category says of one object: "very hard to single out"."""
        return f"{self.object} {self.single_out}"

    def to_dict(self) -> dict[str, Any]:
        return {"level": self.level, "words": self.words, "object_words": self.object_words, "color": self.color,
                "sentence": self.sentence}

    @classmethod
    def from_dict(cls, data: Any, where: str = "a category") -> Category:
        """The inverse of :meth:`to_dict`, checked (a category that came as JSON, say in the
        protocol's ``workload``): ``to_dict()`` of what it gives is ``data`` again."""
        f = Fields(data, where, ("level", "words", "object_words", "color", "sentence"))
        short, colon, rest = f.text("sentence").partition(": ")
        questions, with_, by = rest.partition(" questions with ")
        if not colon or not with_:
            raise f.bad(f"sentence is not 'SHORT: N questions with METHOD': {f.data['sentence'][:80]!r}")
        said = f.text("object_words")
        single_out = next((s for s in _single_outs() if said.endswith(f" {s}")), None)
        if single_out is None:
            raise f.bad(f"object_words does not end with what a level says of an object ({_single_outs()[0]!r}, "
                        f"...): {said[:80]!r}")
        return cls(f.integer("level", min(LEVELS), max(LEVELS)), f.text("words"), short, f.text("color"), questions,
                   by, said.removesuffix(f" {single_out}"), single_out)

    def localized(self, locale: str | None) -> Category:
        """This level's words in ``locale`` (``data/category_words.yaml``; what the locale leaves
        out stays as it is): the colour, the questions and the short word stay the categories
        file's (``short`` and ``questions_by`` are a calibration's, in its language). English
        (``None``) gives the English object words; a locale the engine has no words for (no
        ``<locale>.yaml``) is a :class:`~itr_engine.errors.LocaleError`, and one with a locale
        file but no words here (a host's ``de``) keeps the English ones."""
        if locale is not None:
            check_locale_words(locale)
        words = _words()
        there = words.get("locales", {}).get(locale or "en", {})
        own = there.get("levels", {}).get(self.level, {})
        return replace(self, words=str(own.get("words", self.words)),
                       object=str(own.get("object", words["objects"][self.level])),
                       single_out=str(there.get("single_out", words["single_out"])))


@lru_cache(maxsize=1)
def _words() -> dict[str, Any]:
    """``data/category_words.yaml``: what a level says of one object, and the words in other languages."""
    text = resources.files("itr_engine").joinpath("data/category_words.yaml").read_text("utf-8")
    return cast(dict[str, Any], load_yaml12(text))


def _single_outs() -> tuple[str, ...]:
    """What follows a level's word for one object, in every locale ("to single out" first)."""
    words = _words()
    return (str(words["single_out"]), *(str(v["single_out"]) for v in words.get("locales", {}).values()
                                        if "single_out" in v))


def _half_up(x: float) -> int:
    return math.floor(x + 0.5)


@dataclass(frozen=True)
class Categories:
    """Every categorisation, from one file (``source``)."""

    source: str
    levels: dict[int, dict[str, str]]
    feature_congestion: dict[int, tuple[float, float]]
    workload: dict[int, tuple[float, float]]
    questions: dict[int, tuple[float, float]]
    questions_by: str
    averaged_object_clutter_upper: tuple[float, ...]
    scene_clutter_upper: tuple[float, ...]
    about: str = ""
    calibration: dict[str, Any] = field(default_factory=dict)

    def category(self, level: int, locale: str | None = None) -> Category:
        """Level ``level`` with its words: this file's (English), or ``locale``'s where
        ``data/category_words.yaml`` has them."""
        info = self.levels[level]
        lo, hi = self.questions[level]
        said = f"{lo:g} or more" if level == max(self.questions) else f"{lo:g}-{hi:g}" if lo != hi else f"{lo:g}"
        return Category(level, info["words"], info["short"], info["color"], said, self.questions_by).localized(locale)

    def fc_levels(self, value: float) -> list[int]:
        """The levels whose Feature Congestion range holds ``value`` (Table 8; they overlap)."""
        return [k for k, (lo, hi) in sorted(self.feature_congestion.items()) if lo <= value <= hi]

    def fc_category(self, value: float) -> int:
        """Table 9's rule: the mean of the levels whose range holds ``value``, rounded half up; below
        every range the lowest level, above every range the highest (a calibration from few images
        may give ranges out of order: a blank table is never 'very cluttered'); between ranges,
        the level of the nearest one."""
        holding = self.fc_levels(value)
        if holding:
            return _half_up(sum(holding) / len(holding))
        if value < min(lo for lo, _ in self.feature_congestion.values()):
            return min(self.feature_congestion)
        if value > max(hi for _, hi in self.feature_congestion.values()):
            return max(self.feature_congestion)
        return min(self.feature_congestion, key=lambda k: (min(abs(value - b) for b in self.feature_congestion[k]), k))

    def workload_category(self, w: float) -> int:
        """Table 10: the lowest level whose upper bound ``w`` does not exceed (the ranges may leave gaps).

        The thesis' bounds are workloads of Appendix B objects printed to 4 decimals, so ``w`` is rounded
        to 4 decimals first: W = 5.81244 of image 94's knife *is* the 5.8124 that closes category 3."""
        return _lowest_fitting(round(w, 4), [self.workload[k][1] for k in sorted(self.workload)])

    def noq_category(self, noq: float) -> int:
        """Table 11: 1-2 questions -> 1, 3-4 -> 2, ...; above the last but one range: the last."""
        uppers = [self.questions[k][1] for k in sorted(self.questions)]
        return _lowest_fitting(noq, [*uppers[:-1], math.inf])

    def upper_category(self, value: float, key: str) -> int:
        """Table 13: ``key`` is ``averaged_object_clutter_upper`` or ``scene_clutter_upper``."""
        if key not in _UPPERS:
            raise KeyError(key)
        uppers: tuple[float, ...] = getattr(self, key)
        return _lowest_fitting(value, list(uppers))

    def to_data(self) -> dict[str, Any]:
        """The file's content, as :func:`read_categories` reads it back."""
        def ranges(r: dict[int, tuple[float, float]]) -> dict[int, list[float]]:
            return {k: [lo, hi] for k, (lo, hi) in sorted(r.items())}
        out: dict[str, Any] = {"format": FORMAT, "about": self.about,
                               "levels": {k: dict(v) for k, v in sorted(self.levels.items())},
                               "feature_congestion": ranges(self.feature_congestion),
                               "workload": ranges(self.workload), "questions": ranges(self.questions),
                               "questions_by": self.questions_by,
                               "averaged_object_clutter_upper": list(self.averaged_object_clutter_upper),
                               "scene_clutter_upper": list(self.scene_clutter_upper)}
        if self.calibration:
            out["calibration"] = self.calibration
        return out

    def to_yaml(self) -> str:
        """The file's text: every range and list on one line, whole numbers without ".0"."""
        def tidy(x: Any) -> Any:
            if isinstance(x, dict):
                return {k: tidy(v) for k, v in x.items()}
            if isinstance(x, (list, tuple)):
                return [tidy(v) for v in x]
            return int(x) if isinstance(x, float) and x.is_integer() else x
        data = tidy(self.to_data())
        return yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=110, default_flow_style=None)


def _lowest_fitting(value: float, uppers: list[float]) -> int:
    """1-based index of the first upper bound not exceeded; above all of them: the last."""
    return min(bisect.bisect_left(uppers, value) + 1, len(uppers))


# -- reading a file, with the line of each problem ------------------------------------------------------
class _Reader:
    def __init__(self, file: str) -> None:
        self.file = file
        self._loader = Yaml12Loader("")

    def fail(self, node: yaml.Node | None, message: str) -> CategoriesError:
        return CategoriesError(message, file=self.file, line=node.start_mark.line + 1 if node is not None else 0)

    def plain(self, node: yaml.Node) -> Any:
        try:
            return self._loader.construct_object(node, deep=True)
        except yaml.YAMLError as exc:  # a tag a safe loader refuses (!!python/...), bad !!binary, ...
            raise self.fail(node, f"not a plain value: {getattr(exc, 'problem', None) or exc}") from None

    def mapping(self, node: yaml.Node, what: str) -> dict[Any, tuple[yaml.Node, yaml.Node]]:
        if not isinstance(node, yaml.MappingNode):
            raise self.fail(node, f"{what} must be a mapping")
        out: dict[Any, tuple[yaml.Node, yaml.Node]] = {}
        for k, v in node.value:
            key = self.plain(k)
            if key in out:
                raise self.fail(k, f"{what}: {key!r} is given twice")
            out[key] = (k, v)
        return out

    def levels_of(self, node: yaml.Node, what: str) -> dict[int, tuple[yaml.Node, yaml.Node]]:
        items = self.mapping(node, what)
        for key, (k, _) in items.items():
            if key not in LEVELS:
                raise self.fail(k, f"{what}: {key!r} is not a level (the levels are 1 to 5)")
        missing = [str(k) for k in LEVELS if k not in items]
        if missing:
            raise self.fail(node, f"{what}: level {', '.join(missing)} missing (every level 1-5 is given)")
        return {int(k): v for k, v in items.items()}

    def number(self, node: yaml.Node, what: str) -> float:
        value = self.plain(node)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or math.isnan(value):
            raise self.fail(node, f"{what} must be a number, not {value!r}")
        return float(value)

    def ranges(self, node: yaml.Node, what: str, *, ordered: bool) -> dict[int, tuple[float, float]]:
        out: dict[int, tuple[float, float]] = {}
        for level, (_, v) in sorted(self.levels_of(node, what).items()):
            if not isinstance(v, yaml.SequenceNode) or len(v.value) != 2:
                raise self.fail(v, f"{what} {level}: a range is [low, high]")
            lo, hi = (self.number(x, f"{what} {level}") for x in v.value)
            if lo > hi:
                raise self.fail(v, f"{what} {level}: the range [{lo:g}, {hi:g}] runs backwards")
            if ordered and out and hi < out[level - 1][1]:
                raise self.fail(v, f"{what} {level}: its upper bound {hi:g} is below level {level - 1}'s "
                                f"({out[level - 1][1]:g}); the levels of {what} rise with the level")
            out[level] = (lo, hi)
        return out

    def uppers(self, node: yaml.Node, what: str) -> tuple[float, ...]:
        if not isinstance(node, yaml.SequenceNode) or len(node.value) != len(LEVELS):
            raise self.fail(node, f"{what} lists the {len(LEVELS)} levels' upper bounds, lowest first")
        values = tuple(self.number(x, what) for x in node.value)
        if any(b <= a for a, b in itertools.pairwise(values)):
            raise self.fail(node, f"{what}: the upper bounds must rise")
        return values

    def text(self, node: yaml.Node, what: str) -> str:
        value = self.plain(node)
        if not isinstance(value, str) or not value.strip():
            raise self.fail(node, f"{what} must be text")
        return value

    def level_words(self, node: yaml.Node) -> dict[int, dict[str, str]]:
        out = {}
        for level, (_, v) in self.levels_of(node, "levels").items():
            items = self.mapping(v, f"levels {level}")
            for key, (k, _) in items.items():
                if key not in _LEVEL_KEYS:
                    raise self.fail(k, f"levels {level}: unknown key {key!r} (known: {', '.join(_LEVEL_KEYS)})")
            missing = [key for key in _LEVEL_KEYS if key not in items]
            if missing:
                raise self.fail(v, f"levels {level}: missing {', '.join(missing)}")
            out[level] = {key: self.text(items[key][1], f"levels {level} {key}") for key in _LEVEL_KEYS}
        return out


def read_categories(text: str, file: str = "<categories>", *, base: Categories | None = None) -> Categories:
    """A categories file's text, checked; a section it leaves out is ``base``'s (the thesis')."""
    r = _Reader(file)
    try:
        root = yaml.compose(text, Loader=_FastLoader)  # libyaml's parser: nodes with their lines, 10x faster
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise CategoriesError(f"not YAML: {getattr(exc, 'problem', exc)}", file=file,
                              line=mark.line + 1 if mark is not None else 0) from exc
    if root is None:
        raise CategoriesError("empty: a categories file starts with 'format: itr-categories 1'", file=file)
    top = r.mapping(root, "a categories file")
    for key, (k, _) in top.items():
        if key not in _KEYS:
            raise r.fail(k, f"unknown key {key!r} (known: {', '.join(_KEYS)})")
    if "format" not in top or r.plain(top["format"][1]) != FORMAT:
        raise r.fail(top["format"][1] if "format" in top else root, f"'format' must be {FORMAT!r}")
    given: dict[str, Any] = {}
    if "levels" in top:
        given["levels"] = r.level_words(top["levels"][1])
    for key in _RANGES:
        if key in top:
            given[key] = r.ranges(top[key][1], key, ordered=key != "feature_congestion")
    for key in _UPPERS:
        if key in top:
            given[key] = r.uppers(top[key][1], key)
    for key in ("about", "questions_by"):
        if key in top:
            given[key] = r.text(top[key][1], key)
    if "calibration" in top:
        given["calibration"] = r.plain(top["calibration"][1])
    if base is None:
        missing = [k for k in ("levels", *_RANGES, *_UPPERS, "questions_by") if k not in given]
        if missing:
            raise r.fail(root, f"missing {', '.join(missing)}")
        return Categories(source=file, **given)
    fields = {k: getattr(base, k) for k in ("levels", *_RANGES, *_UPPERS, "questions_by", "about")}
    return Categories(source=file, **{**fields, **given})


@lru_cache(maxsize=1)
def thesis_categories() -> Categories:
    """The built-in categories: the thesis' numbers (``data/categories.yaml``)."""
    text = resources.files("itr_engine").joinpath("data/categories.yaml").read_text("utf-8")
    return read_categories(text, "the thesis (itr_engine/data/categories.yaml)")


def load_categories(path: str | Path | None) -> Categories:
    """A categories file (sections it leaves out are the thesis'); ``None``: the thesis' own."""
    if path is None:
        return thesis_categories()
    p = Path(path)
    text = read_text_capped(p, lambda why: CategoriesError(why, file=str(p)))
    return read_categories(text, str(p), base=thesis_categories())
