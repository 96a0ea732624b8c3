"""The corpus of referring expressions ``itr bench references`` runs: hand-written ones
(``data/corpus/hand.yaml``, over the tables of ``data/corpus/scenes.json``) and generated
ones (``data/corpus/templates.yaml`` over generated kitchen tables), each with its truth.

A template is filled in only where a plain definition of its construction, written out
here and not taken from the resolver, makes the target the one object meant: a category
and colour no other object has; one of two of a kind well apart ("on the left"); the n-th
of three or more of a kind well spaced; the biggest or smallest of a kind by 1.4x its
area; the one of a kind at most half as far from a landmark as any other; the one of a
kind whose colour the others do not have. Corrections: a wrong description first, then
"no, I meant the blue one".
"""

from __future__ import annotations

import itertools
import json
import math
import random
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from typing import Any

from ..descriptions import color_word, noun_phrase
from ..scene import UNKNOWN, Scene, SceneObject
from ..testing import kitchen_scene
from ..yaml12 import load_yaml12

__all__ = ["CONSTRUCTIONS", "Case", "generated_cases", "hand_cases"]

CONSTRUCTIONS = ("attributes", "location", "ordinal", "size", "relation", "negation", "correction")
APART = 80.0  # px: two of a kind this far apart are "the left one" and "the right one"
SPACED = 30.0  # px between neighbours, for "the second from the left"
BIGGER = 1.4  # area ratio for "the biggest"
NEARER = 0.5  # the target's gap to the landmark at most this share of any other's


@dataclass(frozen=True)
class Case:
    """One referring expression: what is said first (``text``), then (``then``), and meant."""

    locale: str
    source: str  # "hand" or "template"
    construction: str
    scene_name: str
    scene: Scene
    text: str
    target: int
    then: tuple[str, ...] = ()


def _text(name: str) -> str:
    return resources.files("itr_engine").joinpath(f"data/corpus/{name}").read_text("utf-8")


def _data(name: str) -> Any:
    data: Any = load_yaml12(_text(name))
    return data


@lru_cache(maxsize=1)
def _tables() -> dict[str, Scene]:
    return {name: Scene.from_dict(d) for name, d in json.loads(_text("scenes.json")).items()}


def hand_cases() -> list[Case]:
    """The hand-written expressions, in every locale."""
    tables, out = _tables(), []
    for locale, groups in _data("hand.yaml").items():
        for group, items in groups.items():
            for item in items:
                name = item.get("scene", group)
                out.append(Case(locale, "hand", item["construction"], name, tables[name], item["text"],
                                int(item["target"]), tuple(item.get("then", ()))))
    return out


def _kind(o: SceneObject) -> str:
    return o.category if o.category != UNKNOWN else o.shape


def _gap(a: SceneObject, b: SceneObject) -> float:
    ax, ay, aw, ah = a.bbox
    bx, by, bw, bh = b.bbox
    return math.hypot(max(bx - (ax + aw), ax - (bx + bw), 0), max(by - (ay + ah), ay - (by + bh), 0))


class _Filler:
    """Templates of one locale, filled in for one target."""

    def __init__(self, locale: str, templates: dict[str, Any], rng: random.Random) -> None:
        self.locale, self.t, self.rng, self.words = locale, templates, rng, templates["words"]

    def say(self, construction: str, target: SceneObject, pick: Callable[[str], bool] | None = None,
            **extra: str) -> str:
        parts = noun_phrase(target, self.locale)
        g = parts["gender"]
        values = {"the": parts["the"], "noun": parts["noun"], "adj": parts["adj"], "art": parts["article"],
                  "bare": parts["bare"],
                  "big": self.words.get("big", {}).get(g, ""), "small": self.words.get("small", {}).get(g, ""),
                  **extra}
        template = self.t[construction]
        choices = [t for t in template if pick is None or pick(t)] if isinstance(template, list) else [template]
        text = self.rng.choice(choices)
        return " ".join(text.format(**values).split()).replace("' ", "'")

    def nth(self, n: int, gender: str) -> str:
        return str(self.words["nth"][gender][n - 1])

    def where(self, side: str) -> str:
        return str(self.rng.choice(self.words["where"][side]))

    def landmark(self, mark: SceneObject) -> dict[str, str]:
        parts = noun_phrase(mark, self.locale)
        of = self.words["of"]
        lof = of["elided"] if "elided" in of and not parts["the"] else of[parts["gender"]]
        return {"lof": lof, "lnoun": parts["bare"], "ladj": parts["adj"]}


def _cases_for(scene: Scene, target: SceneObject, fill: _Filler) -> Iterator[tuple[str, str, tuple[str, ...]]]:
    """(construction, text, then) of every template whose plain definition singles ``target`` out."""
    objs = scene.objects
    kin = [o for o in objs if _kind(o) == _kind(target)]
    others = [o for o in kin if o.id != target.id]
    g = noun_phrase(target, fill.locale)["gender"]
    if len(kin) == 1:
        yield "attributes", fill.say("category", target), ()
    elif not any(o.color == target.color for o in others):
        yield "attributes", fill.say("attributes", target), ()
        decoys = [o for o in others if sum(1 for k in kin if k.color == o.color) == 1]
        if decoys:
            decoy = fill.rng.choice(decoys)
            yield "correction", fill.say("attributes", decoy), (fill.say("correction", target),)
        colours = {o.color for o in others}
        if len(colours) == 1:
            other = color_word(colours.pop(), fill.locale, g)
            yield "negation", fill.say("negation", target, other=other), ()
    if len(kin) == 2:
        (o,) = others
        dx, dy = target.center[0] - o.center[0], target.center[1] - o.center[1]
        if abs(dx) >= APART:
            yield "location", fill.say("location", target, where=fill.where("left" if dx < 0 else "right")), ()
        elif abs(dy) >= APART:
            yield "location", fill.say("location", target, where=fill.where("top" if dy < 0 else "bottom")), ()
    if len(kin) >= 3:
        xs = sorted(kin, key=lambda o: o.center[0])
        if all(b.center[0] - a.center[0] >= SPACED for a, b in itertools.pairwise(xs)):
            i = xs.index(target)
            n, side = (i + 1, "left") if i < len(xs) / 2 else (len(xs) - i, "right")
            if n <= len(fill.words["nth"][g]):
                counted = {"nth": fill.nth(n, g), "from": fill.words["from"][side]}
                yield "ordinal", fill.say("ordinal", target, None, **counted), ()
    if others:
        area = target.area or 0.0
        if all(area >= BIGGER * (o.area or 0.0) for o in others):
            yield "size", fill.say("size", target, pick=lambda t: "{small}" not in t), ()
        elif all(BIGGER * area <= (o.area or 0.0) for o in others):
            yield "size", fill.say("size", target, pick=lambda t: "{small}" in t), ()
    for mark in objs:
        if mark in kin or sum(1 for o in objs if _kind(o) == _kind(mark) and o.color == mark.color) != 1:
            continue
        if others and all(_gap(target, mark) <= NEARER * _gap(o, mark) for o in others):
            yield "relation", fill.say("relation", target, None, **fill.landmark(mark)), ()
            break


def generated_cases(locale: str, scenes: int, seed: int) -> list[Case]:
    """Template expressions over ``scenes`` generated kitchen tables (seeds from ``seed``)."""
    templates = _data("templates.yaml")[locale]
    out = []
    for k in range(scenes):
        rng = random.Random(seed + k)
        scene = kitchen_scene(seed + k, rng.randint(6, 12))
        fill = _Filler(locale, templates, rng)
        for target in scene.objects:
            for construction, text, then in _cases_for(scene, target, fill):
                out.append(Case(locale, "template", construction, f"seed {seed + k}", scene, text, target.id, then))
    return out
