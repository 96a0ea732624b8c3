"""Which objects a :class:`Reference` fits, among the candidates of a dialogue.

Attributes and negations filter; a landmark is found among all the scene's objects and
the relation keeps the objects that stand so to one of them (``next_to``: the nearest to a
landmark, within 1.25 times the nearest's distance; ``left_of``/``right_of``/``above``/
``below``: on that side of it; ``between``: between two landmarks, the segment joining
their centres); then, among what is left: ``side`` keeps those on that side of their
middle (with two sides, of the image's middle along a way they lie close together; one
object, of the middle of the scene's objects like it, or of the image's; a table's back is
the top of the image), ``extreme`` the one furthest that way, ``ordinal`` the n-th counted
from a side, ``size`` the largest or smallest, ``other`` the ones not shown last. A side no
object is on is let go, and said (:class:`Fit`'s ``unmet``: "There is no blue square on the
right; the blue square is at bottom left."); any other step that would leave nothing is a
contradiction: the result is then empty, and the dialogue says so.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from ..scene import Scene, SceneObject
from .parse import Reference

__all__ = ["Fit", "fit", "resolve"]

NEAR = 1.25
SPREAD = 6  # objects spread over less than 1/SPREAD of the image are all on one side of it
_AXIS = {"left": (0, 1), "right": (0, -1), "top": (1, 1), "bottom": (1, -1)}


def _fits(obj: SceneObject, ref: Reference) -> bool:
    return all(obj.may_be(a, v) for a, v in ref.attributes.items()) and \
        not any(obj.attribute(a) in vs for a, vs in ref.negated.items())


def _gap(a: SceneObject, b: SceneObject) -> float:
    """The distance between two boxes (0 when they touch or overlap)."""
    ax, ay, aw, ah = a.bbox
    bx, by, bw, bh = b.bbox
    dx = max(bx - (ax + aw), ax - (bx + bw), 0)
    dy = max(by - (ay + ah), ay - (by + bh), 0)
    return math.hypot(dx, dy)


def _between(o: SceneObject, m: SceneObject, n: SceneObject) -> bool:
    """Whether ``o``'s centre lies between ``m``'s and ``n``'s: past neither end of the segment
    joining them, and off it by at most a fifth of its length (or the landmarks' size)."""
    (ox, oy), (mx, my), (nx, ny) = o.center, m.center, n.center
    dx, dy = nx - mx, ny - my
    length = math.hypot(dx, dy)
    if length == 0:
        return False
    t = ((ox - mx) * dx + (oy - my) * dy) / length**2
    off = abs((ox - mx) * dy - (oy - my) * dx) / length
    return 0 < t < 1 and off <= max(0.2 * length, *(max(b.bbox[2:]) / 2 for b in (m, n)))


def _related(objs: list[SceneObject], marks: list[SceneObject], relation: str) -> list[SceneObject]:
    if relation == "next_to":
        gaps = {o.id: min(_gap(o, m) for m in marks) for o in objs}
        nearest = min(gaps.values())
        return [o for o in objs if gaps[o.id] <= nearest * NEAR + 1.0]
    if relation == "between":
        return [o for o in objs if any(_between(o, m, n) for i, m in enumerate(marks) for n in marks[i + 1:])]
    coord, sign = {"left_of": (0, 1), "right_of": (0, -1), "above": (1, 1), "below": (1, -1)}[relation]
    return [o for o in objs if any(sign * (m.center[coord] - o.center[coord]) > 0 for m in marks)]


def _ordered(objs: list[SceneObject], side: str) -> list[SceneObject]:
    coord, sign = _AXIS.get(side, (0, 1))
    return sorted(objs, key=lambda o: (sign * o.center[coord], o.id))


def _middle(objs: Sequence[SceneObject], side: str, size: tuple[float, float] | None) -> float:
    """Where ``side``'s half of ``objs`` begins: the middle of their spread, or the image's
    (``size``) when they spread over less than a sixth of it that way, or are one object."""
    coord = _AXIS[side][0]
    values = [o.center[coord] for o in objs]
    spread = max(values) - min(values)
    small = size is not None and (spread < size[coord] / SPREAD or len(objs) < 2)
    return size[coord] / 2 if small and size is not None else (min(values) + max(values)) / 2


def _on_side(objs: list[SceneObject], side: str, size: tuple[float, float] | None,
             frame: Sequence[SceneObject]) -> tuple[list[SceneObject], bool]:
    """The objects on ``side`` of the middle of their spread ("the left one" of two); with the
    image's ``size``, of the image's middle when they spread over less than a sixth of it that
    way ("at the back on the right" of two mugs both at the back). One object is on a side of
    the objects like it (``frame``: "the mug on the right" of two, one of them said no to), or
    of the image when it is the only one. Whether any object is there goes with them: when none
    is, all of them are kept (the nearest to what was said) and the side was not met."""
    if not objs:
        return objs, True
    if side == "middle":
        if len(objs) == 1:
            (x, y), (w, h) = objs[0].center, size or (0.0, 0.0)
            return objs, size is None or abs(x - w / 2) < w / SPREAD or abs(y - h / 2) < h / SPREAD
        cx = sum(o.center[0] for o in objs) / len(objs)
        cy = sum(o.center[1] for o in objs) / len(objs)
        best = min(math.hypot(o.center[0] - cx, o.center[1] - cy) for o in objs)
        return [o for o in objs if math.hypot(o.center[0] - cx, o.center[1] - cy) <= best + 1.0], True
    coord, sign = _AXIS[side]
    group = objs if len(objs) > 1 or not frame else frame
    mid = _middle(group, side, size)
    there = [o for o in objs if sign * (o.center[coord] - mid) < 0]
    return there or objs, bool(there)


def _where(objs: list[SceneObject], ref: Reference, shown: Sequence[int], scene: Scene,
           unmet: list[str]) -> list[SceneObject]:
    if ref.other and shown:  # "the other one" when nothing else is left: the words say nothing
        objs = [o for o in objs if o.id not in shown] or objs
    sides = ref.side.split()
    image = (float(scene.width), float(scene.height))
    frame: list[SceneObject] = []  # the scene's objects like the one left, when one is left
    for side in sides:  # two sides at once: each may be the table's, not the group's
        if len(objs) == 1 and not frame:
            frame = [o for o in scene.objects if _fits(o, Reference(ref.attributes, ref.negated))]
        objs, met = _on_side(objs, side, image if len(sides) > 1 or len(objs) == 1 else None, frame)
        if not met:
            unmet.append(side)
    if ref.extreme and objs:
        objs = _ordered(objs, ref.extreme)[:1]
    if ref.ordinal is not None and objs:
        n, side = ref.ordinal
        ordered = _ordered(objs, side or "left")  # no side said ("the second one"): from the left
        index = n - 1 if n > 0 else len(ordered) + n
        objs = [ordered[index]] if 0 <= index < len(ordered) else []
    if ref.size and objs:
        area = (max if ref.size == "large" else min)(o.area or 0.0 for o in objs)
        objs = [o for o in objs if (o.area or 0.0) == area]
    return objs


@dataclass(frozen=True)
class Fit:
    """What a reference fits: ``ids``, and the sides no object was on (``unmet``, as said:
    "right"), whose objects ``ids`` then are (the nearest to what was said)."""

    ids: list[int]
    unmet: tuple[str, ...] = ()


def fit(ref: Reference, scene: Scene, candidates: Sequence[int], *, shown: Sequence[int] = ()) -> Fit:
    """The :class:`Fit` of ``ref`` among ``candidates`` (``shown``: the objects last shown to the
    person, for "the other one")."""
    objs = [o for o in (scene.by_id(i) for i in candidates) if _fits(o, ref)]
    if ref.landmark is not None and ref.relation and objs:
        marks = [o for o in scene.objects
                 if _fits(o, ref.landmark) or (ref.second is not None and _fits(o, ref.second))]
        # the object meant is not its own landmark ("the mug next to the blue mug")
        objs = [o for o in objs if o not in marks] or objs
        objs = _related(objs, marks, ref.relation) if marks else []
    unmet: list[str] = []
    ids = [o.id for o in _where(objs, ref, shown, scene, unmet)]
    return Fit(ids, tuple(unmet))


def resolve(ref: Reference, scene: Scene, candidates: Sequence[int], *, shown: Sequence[int] = ()) -> list[int]:
    """The ids among ``candidates`` that ``ref`` fits, in the candidates' order (``shown``:
    the objects last shown to the person, for "the other one"); a side no object is on is
    let go (:func:`fit` says so)."""
    return fit(ref, scene, candidates, shown=shown).ids
