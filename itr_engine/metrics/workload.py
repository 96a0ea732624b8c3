"""The thesis' workload model (Equations 1-5) over a Scene, for any attributes.

For an object and the attributes a flow asks about (the thesis: shape and colour), n_a =
objects sharing its value of attribute a (itself included); V = 1 / Π_a n_a, which for shape
and colour is the thesis' V = 1 / (s h) (Eq. 1); E = V / 2^α (Eq. 2); C(object) = 1 / (M E)
(Eq. 4); W = e^C (Eq. 5).
For the scene: C(scene) = 1 / (M Σ E) (Eq. 3), and the averaged object clutter (Section 3.5.2).
M = 100 (the thesis' maximum number of items). An ``unknown`` shape or colour cannot be asked
about, so every object of the scene counts as sharing it.
"""

from __future__ import annotations

import math
import sys
from collections import Counter
from typing import Any

from ..scene import UNKNOWN, Scene, SceneObject
from .categories import Categories, thesis_categories
from .tables import tables

__all__ = ["THESIS_ATTRIBUTES", "WorkloadMetric", "clutter_of", "ease", "object_workload", "scene_workload",
           "variability", "workload"]


def variability(s: int, h: int) -> float:
    return 1.0 / (s * h)


def ease(v: float, alpha: int) -> float:
    return float(v / 2**alpha)


def clutter_of(e_sum: float, m: float | None = None) -> float:
    """Equations 3 and 4: 1 / (M Σ E)."""
    return 1.0 / ((m if m is not None else float(tables()["M"])) * e_sum)


#: W saturates at the largest float: e^C overflows above C of about 709 (a thousand objects of
#: one unknown shape and colour); every such W is far into the top category anyway.
MAX_W = sys.float_info.max


def workload(c: float) -> float:
    return math.exp(c) if c < math.log(MAX_W) else MAX_W


#: The attributes the thesis asks about, and so the workload's default.
THESIS_ATTRIBUTES = ("shape", "color")


def _shared(scene: Scene, attributes: tuple[str, ...]) -> dict[int, dict[str, int]]:
    """For each object, how many objects share its value of each attribute. A value that is
    ``unknown`` cannot be asked about, so every object of the scene counts as sharing it."""
    counts = {a: Counter(o.attribute(a) for o in scene.objects) for a in attributes}
    n = len(scene.objects)
    return {o.id: {a: n if o.attribute(a) == UNKNOWN else counts[a][o.attribute(a)] for a in attributes}
            for o in scene.objects}


def object_workload(obj: SceneObject, s: int, h: int, shared: dict[str, int] | None = None,
                    categories: Categories | None = None) -> dict[str, Any]:
    """One object's V, E, C, W: the thesis' s and h, or ``shared`` (attribute -> objects sharing it);
    its W's level by ``categories`` (default: the thesis' Table 10)."""
    cats = categories or thesis_categories()
    v = 1.0 / math.prod(shared.values()) if shared else variability(s, h)
    e = ease(v, obj.alpha)
    c = clutter_of(e)
    w = workload(c)
    cat = cats.category(cats.workload_category(w))
    out = {"id": obj.id, "shape": obj.shape, "color": obj.color, "alpha": obj.alpha, "s": s, "h": h,
           "V": v, "E": e, "C": c, "W": w, "category": cat.to_dict()}
    if shared is not None:
        out["shared"] = dict(shared)
    return out


def scene_workload(scene: Scene, attributes: tuple[str, ...] = THESIS_ATTRIBUTES, *,
                   categories: Categories | None = None) -> dict[str, Any]:
    """Per object V, E, C, W and category over ``attributes`` (the thesis' shape and colour by
    default); the scene's clutter and averaged object clutter. The levels are ``categories``'
    (a calibrated file's, :func:`~itr_engine.metrics.load_categories`; default the thesis')."""
    cats = categories or thesis_categories()
    shared = _shared(scene, attributes)
    objects = [object_workload(o, shared[o.id].get("shape", 1), shared[o.id].get("color", 1),
                               shared[o.id] if attributes != THESIS_ATTRIBUTES else None, cats)
               for o in scene.objects]
    out: dict[str, Any] = {"objects": objects}
    if objects:
        c_scene = clutter_of(sum(o["E"] for o in objects))
        averaged = sum(o["C"] for o in objects) / len(objects)
        scene_level = cats.upper_category(c_scene, "scene_clutter_upper")
        out["scene_clutter"] = {"value": c_scene, "category": cats.category(scene_level).to_dict()}
        out["averaged_object_clutter"] = {
            "value": averaged,
            "category": cats.category(cats.upper_category(averaged, "averaged_object_clutter_upper")).to_dict()}
    return out


class WorkloadMetric:
    """The ``workload`` metric plug-in: ``measure(scene, image=None) -> dict``."""

    name = "workload"
    needs_image = False

    def measure(self, scene: Scene, image: Any = None) -> dict[str, Any]:
        return scene_workload(scene)
