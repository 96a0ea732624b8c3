"""Location questions: "Is it on the left?", halving the region the candidates are in.

The kind in one module: its key (``split``, read into :class:`LocationOptions`), its slot of the
narrowing (:class:`LocationState`: the region halved to, the halvings asked) and their checks.
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from ..answers import hear
from ..descriptions import side_word, where, word
from ..flow.spec import KindOptions
from ..geometry import Region, halves, inside
from ..prompts import Prompt
from ..scene import Scene, SceneObject
from ..vocabulary import vocabulary
from .base import Context, InquiryKind, KindName, Meaning, Question, cases, yes_no_mistake
from .slots import count, fields, region

if TYPE_CHECKING:
    from ..flow.keys import StateKeys
    from ..flow.spec import StateSpec
    from .narrowing import Guards

__all__ = ["AXES", "LOCATION", "LocationKind", "LocationOptions", "LocationState", "side_question"]

#: The axes a location state may halve along: x (left/right), y (top/bottom).
AXES = ("x", "y")


@dataclass(frozen=True)
class LocationOptions(KindOptions):
    """``split``: the axes to alternate, in order."""

    split: tuple[str, ...] = AXES


@dataclass(slots=True)
class LocationState:
    """Where the halvings have narrowed to (``region``), and how many were asked (``split_step``)."""

    region: Region
    split_step: int = 0

    @classmethod
    def of(cls, scene: Scene) -> LocationState:
        return cls((0.0, 0.0, float(scene.width), float(scene.height)))

    def reset(self, scene: Scene) -> None:
        self.region, self.split_step = LocationState.of(scene).region, 0

    def to_dict(self) -> dict[str, Any]:
        return {"region": list(self.region), "split_step": self.split_step}


def side_question(side: str, asked: Region, other: Region, locale: str, **placeholders: str) -> Question:
    """A yes/no question about the region ``asked`` (on ``side``); ``other`` is the rest.
    ``{side}`` is the side's word in ``locale`` ("izquierda"), ``{where}`` the phrase ("a la
    izquierda", "on the left")."""
    opposite = vocabulary().opposite[side]
    known = (word("yes", locale), word("no", locale), side_word(side, locale), side_word(opposite, locale))
    return Question({"side": side_word(side, locale), "where": where(side, locale), **placeholders},
                    region=asked, other=other, known=", ".join(known), side=side)


@dataclass(frozen=True)
class LocationKind(InquiryKind):
    """A yes/no question whether the object is in one half of the current region; the
    state's ``split`` gives the axes to alternate (x: left/right, y: top/bottom)."""

    guards: frozenset[str] = frozenset(["always", "yes", "no", "found", "none_found", "unique", "ambiguous"])
    cases: tuple[tuple[str, frozenset[str]], ...] = cases(
        ("yes, one left", "yes found unique"), ("yes, several left", "yes found ambiguous"),
        ("yes, none there", "yes none_found"), ("no, one left", "no found unique"),
        ("no, several left", "no found ambiguous"), ("no, none there", "no none_found"))
    keys: frozenset[str] = frozenset({"split"})
    placeholders: frozenset[str] = frozenset({"side", "where"})

    def read_options(self, keys: StateKeys) -> LocationOptions | None:
        if "split" not in keys.data:
            return None
        raw = keys.data["split"]
        axes = [raw] if isinstance(raw, str) else raw
        if not isinstance(axes, list) or not axes or any(a not in AXES for a in axes):
            keys.fail(keys.at("split"),
                      "'split' must be x, y, or a list of them in the order to alternate (e.g. [x, y])")
            return None
        return LocationOptions(tuple(axes))

    def fresh_state(self, scene: Scene) -> LocationState:
        return LocationState.of(scene)

    def load_state(self, data: Any, scene: Scene) -> LocationState:
        slot = fields(data, "location", ("region", "split_step"))
        return LocationState(region(slot.get("region"), "region", scene), count(slot, "split_step"))

    def question(self, ctx: Context, state: StateSpec) -> Question:
        own: LocationState = self.own_state(ctx)
        split = state.own(LocationOptions).split
        axis = split[own.split_step % len(split)]
        asked, other = halves(own.region, axis)
        return side_question("left" if axis == "x" else "top", asked, other, ctx.locale)

    def read(self, ctx: Context, state: StateSpec, q: Question, text: str) -> Meaning | None:
        vocab = vocabulary(ctx.locale)
        return hear(text, vocab.side_lexicon(q.side), vocab=vocab).value

    def apply(self, ctx: Context, state: StateSpec, q: Question, value: Meaning) -> Guards:
        assert q.region is not None and q.other is not None
        n, own = ctx.narrowing, self.own_state(ctx)
        yes = value == "yes"
        half = q.region if yes else q.other
        own.split_step += 1
        matches = [i for i in n.candidates if inside(ctx.scene.by_id(i).center, half)]
        guards = n.filter_to(matches)
        if matches:
            own.region = half
        return {**guards, "yes": yes, "no": not yes}

    def truthful(self, prompt: Prompt, target: SceneObject, scene: Scene) -> str:
        assert prompt.region is not None
        x0, y0, x1, y1 = prompt.region
        return "yes" if inside(target.center, (float(x0), float(y0), float(x1), float(y1))) else "no"

    def mistaken(self, prompt: Prompt, truth: str, rng: random.Random) -> str:
        return yes_no_mistake(truth)


LOCATION = LocationKind(KindName("location"))
