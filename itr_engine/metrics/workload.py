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
from collections.abc import Iterator
from types import MappingProxyType
from typing import Any

from ..limits import check
from ..scene import UNKNOWN, Scene, SceneObject
from .categories import Categories, thesis_categories
from .report import THESIS_ATTRIBUTES, Clutter, ObjectWorkload, WorkloadReport
from .tables import tables

__all__ = ["THESIS_ATTRIBUTES", "WorkloadMetric", "clutter_of", "ease", "scene_workload", "variability", "workload",
           "workload_report"]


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
#: Objects between two looks at a server request's time limit.
CHECK_EVERY = 512


def workload(c: float) -> float:
    return math.exp(c) if c < math.log(MAX_W) else MAX_W


def _shared(scene: Scene, attributes: tuple[str, ...]) -> dict[int, dict[str, int]]:
    """For each object, how many objects share its value of each attribute. A value that is
    ``unknown`` cannot be asked about, so every object of the scene counts as sharing it."""
    counts = {a: Counter(o.attribute(a) for o in _checked(scene.objects)) for a in attributes}
    n = len(scene.objects)
    return {o.id: {a: n if o.attribute(a) == UNKNOWN else counts[a][o.attribute(a)] for a in attributes}
            for o in _checked(scene.objects)}


def _checked(objects: list[SceneObject]) -> Iterator[SceneObject]:
    """``objects``, looking at the request's time limit every :data:`CHECK_EVERY` of them
    (:func:`~itr_engine.limits.check`: a server's request past it stops here)."""
    for i, obj in enumerate(objects):
        if i % CHECK_EVERY == 0:
            check("the workload")
        yield obj


def _object(obj: SceneObject, shared: dict[str, int], cats: Categories) -> ObjectWorkload:
    v = 1.0 / math.prod(shared.values())
    e = ease(v, obj.alpha)
    c = clutter_of(e)
    w = workload(c)
    return ObjectWorkload(obj.id, obj.shape, obj.color, obj.alpha, MappingProxyType(dict(shared)), v, e, c, w,
                          cats.category(cats.workload_category(w)))


def workload_report(scene: Scene, attributes: tuple[str, ...] = THESIS_ATTRIBUTES, *,
                    categories: Categories | None = None) -> WorkloadReport:
    """Every object's V, E, C, W and category over ``attributes``; the scene's clutter and
    averaged object clutter (:func:`~itr_engine.metrics.flow_workload` chooses the attributes
    a flow asks about). The levels are ``categories``' (a calibrated file's,
    :func:`~itr_engine.metrics.load_categories`; default the thesis')."""
    if not isinstance(attributes, tuple | list) or not all(isinstance(a, str) for a in attributes):
        raise TypeError(f"the workload is computed over attribute names, not {type(attributes).__name__}; "
                        "for a flow's (an Engine's) figures, call itr_engine.metrics.flow_workload(scene, engine)")
    cats = categories or thesis_categories()
    attributes = tuple(attributes)
    shared = _shared(scene, attributes)
    objects = tuple(_object(o, shared[o.id], cats) for o in _checked(scene.objects))
    if not objects:
        return WorkloadReport(attributes, (), None, None)
    c_scene = clutter_of(sum(o.E for o in objects))
    averaged = sum(o.C for o in objects) / len(objects)
    return WorkloadReport(attributes, objects,
                          Clutter(c_scene, cats.category(cats.upper_category(c_scene, "scene_clutter_upper"))),
                          Clutter(averaged, cats.category(cats.upper_category(averaged,
                                                                              "averaged_object_clutter_upper"))))


def scene_workload(scene: Scene, attributes: tuple[str, ...] = THESIS_ATTRIBUTES, *,
                   categories: Categories | None = None) -> dict[str, Any]:
    """:func:`workload_report` as JSON (the thesis' shape and colour by default): per object V, E,
    C, W and category, the scene's clutter and averaged object clutter."""
    return workload_report(scene, attributes, categories=categories).to_dict()


class WorkloadMetric:
    """The ``workload`` metric plug-in: ``measure(scene, image=None) -> dict``."""

    name = "workload"
    needs_image = False

    def measure(self, scene: Scene, image: Any = None) -> dict[str, Any]:
        return scene_workload(scene)
