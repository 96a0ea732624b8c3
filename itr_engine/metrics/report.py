"""The workload report: what :func:`~itr_engine.metrics.flow_workload` gives, as typed values.

A :class:`WorkloadReport` holds one :class:`ObjectWorkload` per object (thesis Equations 1, 2,
4 and 5 over the attributes a flow asks about) and the scene's two clutter figures
(:class:`Clutter`: Equation 3 and the averaged object clutter, Section 3.5.2). Every value is
frozen; ``to_dict()`` gives the JSON of ``itr workload --json`` and the protocol's ``workload``,
and ``from_dict()`` reads it back, checked (the remote app decodes the server's report).
:func:`format_w` writes a workload for a person (W = e^C grows past millions).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

from ..checked import Fields
from .categories import Category

__all__ = ["THESIS_ATTRIBUTES", "Clutter", "ObjectWorkload", "WorkloadReport", "format_w"]

#: The attributes the thesis asks about, and so the workload's default.
THESIS_ATTRIBUTES = ("shape", "color")

_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def format_w(w: float) -> str:
    """W for a person, at most 9 characters: three significant digits below 1000 ("1.22",
    "46.5", "475"), above that a power of ten ("1.0×10⁵", "3.2×10⁷")."""
    if round(w) < 1000:
        return f"{w:.2f}" if w < 9.995 else f"{w:.1f}" if w < 99.95 else f"{w:.0f}"
    mantissa, exponent = f"{w:.1e}".split("e")
    return f"{mantissa}×10{str(int(exponent)).translate(_SUPERSCRIPT)}"


@dataclass(frozen=True)
class ObjectWorkload:
    """One object's figures. ``shared``: for each attribute the flow asks about, how many objects
    share this one's value (itself included); V = 1 / their product (the thesis' 1 / (s h) for
    shape and colour), E = V / 2^alpha, C = 1 / (M E), W = e^C; ``category``: Table 10's for W."""

    id: int
    shape: str
    color: str
    alpha: int
    shared: Mapping[str, int]
    V: float
    E: float
    C: float
    W: float
    category: Category

    @property
    def s(self) -> int:
        """Objects of this one's shape (the thesis' s; 1 when shape is not asked about)."""
        return self.shared.get("shape", 1)

    @property
    def h(self) -> int:
        """Objects of this one's colour (the thesis' h; 1 when colour is not asked about)."""
        return self.shared.get("color", 1)

    def to_dict(self, *, thesis: bool = False) -> dict[str, Any]:
        out = {"id": self.id, "shape": self.shape, "color": self.color, "alpha": self.alpha, "s": self.s,
               "h": self.h, "V": self.V, "E": self.E, "C": self.C, "W": self.W, "category": self.category.to_dict()}
        if not thesis:
            out["shared"] = dict(self.shared)
        return out

    @classmethod
    def from_dict(cls, data: Any, attributes: tuple[str, ...] = THESIS_ATTRIBUTES,
                  where: str = "an object's workload") -> ObjectWorkload:
        """The inverse of :meth:`to_dict` for figures over ``attributes``, checked: ``shared`` as
        given (the thesis' shape and colour: from ``s`` and ``h``), and agreeing with ``s`` and ``h``."""
        thesis = attributes == THESIS_ATTRIBUTES
        f = Fields(data, where, ("id", "shape", "color", "alpha", "s", "h", "V", "E", "C", "W", "category",
                                 *(() if thesis else ("shared",))))
        s, h = f.integer("s", 1), f.integer("h", 1)
        if thesis:
            shared = {"shape": s, "color": h}
        else:
            given = Fields(data["shared"], f"{where}.shared", attributes)
            if set(given.data) != set(attributes):
                raise given.bad(f"names {sorted(given.data)}, not the report's attributes {list(attributes)}")
            shared = {a: given.integer(a, 1) for a in attributes}
            if (shared.get("shape", 1), shared.get("color", 1)) != (s, h):
                raise f.bad(f"s and h ({s}, {h}) disagree with shared {shared}")
        return cls(f.integer("id"), f.text("shape"), f.text("color"), f.integer("alpha", 0),
                   MappingProxyType(shared), f.number("V"), f.number("E"), f.number("C"), f.number("W"),
                   Category.from_dict(data["category"], f"{where}.category"))


@dataclass(frozen=True)
class Clutter:
    """A scene-wide clutter figure and its Table 13 category."""

    value: float
    category: Category

    def to_dict(self) -> dict[str, Any]:
        return {"value": self.value, "category": self.category.to_dict()}

    @classmethod
    def from_dict(cls, data: Any, where: str = "a clutter figure") -> Clutter:
        """The inverse of :meth:`to_dict`, checked."""
        f = Fields(data, where, ("value", "category"))
        return cls(f.number("value"), Category.from_dict(data["category"], f"{where}.category"))


@dataclass(frozen=True)
class WorkloadReport:
    """The workload of every object over ``attributes``, and the scene's clutter (both ``None``
    for a scene with no objects)."""

    attributes: tuple[str, ...]
    objects: tuple[ObjectWorkload, ...]
    scene_clutter: Clutter | None
    averaged_object_clutter: Clutter | None

    def by_id(self, object_id: int) -> ObjectWorkload:
        """The figures of object ``object_id``; a KeyError names an id the report has not."""
        found = next((o for o in self.objects if o.id == object_id), None)
        if found is None:
            more = ", ..." if len(self.objects) > 20 else ""
            raise KeyError(f"no object {object_id!r} in the workload report (its objects: "
                           f"{', '.join(str(o.id) for o in self.objects[:20])}{more})")
        return found

    def to_dict(self) -> dict[str, Any]:
        """JSON: ``objects`` (with ``shared`` unless the attributes are the thesis' shape and
        colour), ``attributes``, and ``scene_clutter``, ``averaged_object_clutter`` when there are objects."""
        thesis = self.attributes == THESIS_ATTRIBUTES
        out: dict[str, Any] = {"objects": [o.to_dict(thesis=thesis) for o in self.objects],
                               "attributes": list(self.attributes)}
        if self.scene_clutter is not None and self.averaged_object_clutter is not None:
            out["scene_clutter"] = self.scene_clutter.to_dict()
            out["averaged_object_clutter"] = self.averaged_object_clutter.to_dict()
        return out

    @classmethod
    def from_dict(cls, data: Any, where: str = "a workload report") -> WorkloadReport:
        """The inverse of :meth:`to_dict`, checked (a report that came as JSON: the protocol's
        ``workload``, ``itr workload --json``); ``to_dict()`` of what it gives is ``data`` again,
        keys it does not know left out (at any depth: ``itr workload --json``'s ``predicted_questions``,
        what a newer server adds). A value of the wrong type or out of range, a number that is not
        finite (NaN, Infinity): an :class:`~itr_engine.ItrError` says what is wrong, and where."""
        f = Fields(data, where, ("objects", "attributes"))
        attributes = f.texts("attributes")
        objects = tuple(ObjectWorkload.from_dict(o, attributes, f"{where}: objects[{i}]")
                        for i, o in enumerate(f.items("objects")))
        if len({o.id for o in objects}) != len(objects):
            raise f.bad("an object id is given twice")
        if not objects:
            return cls(attributes, (), None, None)
        clutter = Fields(data, where, ("scene_clutter", "averaged_object_clutter"))
        return cls(attributes, objects, Clutter.from_dict(clutter.data["scene_clutter"], f"{where}: scene_clutter"),
                   Clutter.from_dict(clutter.data["averaged_object_clutter"], f"{where}: averaged_object_clutter"))
