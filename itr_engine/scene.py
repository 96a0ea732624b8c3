"""The scene model: the objects a robot sees, as perception reports them.

``bbox`` is ``(x, y, w, h)`` in image pixels (OpenCV's ``boundingRect``
convention); ``centroid`` is ``(cx, cy)`` and defaults to the centre of the box;
``area`` defaults to ``w * h``; ``alpha`` is the thesis' occlusion level
(0 free, 1 one neighbour or the border, 4 more than one or inseparable).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Hashable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar, TypeVar

from .attributes import CLOSED, UNKNOWN, check_alternatives, check_attributes, check_value
from .errors import SceneError
from .files import read_capped
from .limits import check
from .sizes import size_words
from .suggest import suggest

__all__ = ["UNKNOWN", "Scene", "SceneObject"]

_ALPHAS = (0, 1, 4)
_NO_BOX = (0, 0, 0, 0)
#: Keys an object may have in JSON; ``shape``, ``color``/``colour`` and ``category`` are
#: shorthand for the same attributes.
OBJECT_KEYS = ("id", "bbox", "centroid", "area", "alpha", "contour", "score", "visible", "attributes", "alternatives",
               "detection_id", "shape", "color", "colour", "category")
#: Characters of a detection's own id at most (vision_msgs' ``id`` string, a COCO annotation id).
MAX_DETECTION_ID = 64
#: Coordinates and sizes are pixels: finite, and at most this far from the origin.
MAX_COORD = 1_000_000
#: Bytes of a scene JSON file at most (10 000 objects with contours fit).
MAX_SCENE_FILE = 64 * 2**20
#: Objects in one scene at most (a detector's few hundred fit many times over).
MAX_OBJECTS = 10_000
#: An alternative at least this likely keeps an object a candidate for an answer naming it.
MAY_BE = 0.1
_MAX_ID = 2**53  # ids stay exact in every JSON reader (JavaScript's numbers included)
T = TypeVar("T")


def _show(value: object) -> str:
    """A value for a message: short, and safe for a 5000-digit integer (Python refuses to print one)."""
    if isinstance(value, int) and not isinstance(value, bool) and value.bit_length() > 64:
        return f"an integer of {value.bit_length()} bits"
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def _number(value: object, what: str, where: str, *, low: float = -MAX_COORD, high: float = MAX_COORD) -> float:
    """A finite number within [low, high]: never NaN, infinity, a 4000-digit integer or a bool."""
    if (type(value) is int or type(value) is float) and low <= value <= high:  # (NaN fails the comparison)
        return float(value)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise SceneError(f"{what} must be a number, got {_show(value)}", source=where)
    if isinstance(value, int) and not low <= value <= high:
        raise SceneError(f"{what} must be from {low:g} to {high:g}, got {_show(value)}", source=where)
    number = float(value)
    if not math.isfinite(number) or not low <= number <= high:
        raise SceneError(f"{what} must be a finite number from {low:g} to {high:g}, got {number!r}", source=where)
    return number


@dataclass(frozen=True)
class SceneObject:
    """One object of a scene: its box, and its attributes (name -> value, any names).

    ``shape`` and ``color`` are attributes too (``attributes["shape"]``), kept as fields for
    the thesis' blocks; a detector's objects carry ``category`` and whatever else it knows.
    Missing ones are ``unknown``.
    """

    id: int
    shape: str = UNKNOWN
    color: str = UNKNOWN
    bbox: tuple[int, int, int, int] = _NO_BOX
    centroid: tuple[float, float] | None = None
    area: float | None = None
    alpha: int = 0
    contour: tuple[tuple[int, int], ...] | None = field(default=None, compare=False, repr=False)
    attributes: Mapping[str, str] = field(default_factory=dict, hash=False)
    score: float | None = None  # a detector's confidence, 0-1
    visible: float | None = field(default=None, compare=False)  # ground truth: the fraction not occluded
    #: where perception is unsure: attribute -> value -> probability ({"color": {"orange": 0.55, "brown": 0.4}})
    alternatives: Mapping[str, Mapping[str, float]] = field(default_factory=dict, compare=False, hash=False)
    #: the detector's own id of the detection this object was made from (a vision_msgs ``id``
    #: string, a COCO annotation id), so a robot can tell which of its detections was meant
    detection_id: str | int | None = None

    def __post_init__(self) -> None:
        where = f"object {self.id!r}"
        if not isinstance(self.id, int) or isinstance(self.id, bool) or not -_MAX_ID <= self.id <= _MAX_ID:
            raise SceneError(f"id must be an integer of at most 2^53, got {_show(self.id)}", source="an object")
        ref = self.detection_id
        if ref is not None and not (isinstance(ref, str) and 0 < len(ref) <= MAX_DETECTION_ID) and not (
                isinstance(ref, int) and not isinstance(ref, bool) and -_MAX_ID <= ref <= _MAX_ID):
            raise SceneError(f"detection_id must be a string of 1-{MAX_DETECTION_ID} characters or an integer of at "
                             f"most 2^53, got {_show(ref)}", source=where)
        attrs = check_attributes(self.attributes, where)
        for name in CLOSED:  # the field and the attribute are one value
            given = check_value(name, getattr(self, name), where)
            if given != UNKNOWN and attrs.get(name, given) != given:
                raise SceneError(f"{name} is {given!r} but attributes say {attrs[name]!r}", source=where)
            attrs[name] = given if given != UNKNOWN else attrs.get(name, UNKNOWN)
            object.__setattr__(self, name, attrs[name])
        object.__setattr__(self, "attributes", attrs)
        if self.alternatives:
            object.__setattr__(self, "alternatives", check_alternatives(self.alternatives, where))
        for name in ("score", "visible"):
            if getattr(self, name) is not None:
                object.__setattr__(self, name, _number(getattr(self, name), name, where, low=0.0, high=1.0))
        if self.bbox == _NO_BOX:
            raise SceneError("an object needs a bbox (x, y, w, h)", source=where)
        if not isinstance(self.bbox, (tuple, list)) or len(self.bbox) != 4:
            raise SceneError(f"bbox must be four integers (x, y, w, h), got {_show(self.bbox)}", source=where)
        x, y, w, h = (int(_number(v, "bbox", where)) for v in self.bbox)
        if w <= 0 or h <= 0:
            raise SceneError(f"bbox width and height must be positive, got {self.bbox!r}", source=where)
        object.__setattr__(self, "bbox", (x, y, w, h))
        if self.centroid is None:
            object.__setattr__(self, "centroid", (x + w / 2.0, y + h / 2.0))
        else:
            if not isinstance(self.centroid, (tuple, list)) or len(self.centroid) != 2:
                raise SceneError(f"centroid must be two numbers, got {_show(self.centroid)}", source=where)
            cx, cy = (_number(v, "centroid", where) for v in self.centroid)
            object.__setattr__(self, "centroid", (cx, cy))
        if self.area is None:
            object.__setattr__(self, "area", float(w * h))
        else:
            object.__setattr__(self, "area", _number(self.area, "area", where, low=0, high=float(MAX_COORD) ** 2))
        if self.alpha not in _ALPHAS:
            raise SceneError(f"alpha must be one of {_ALPHAS}, got {_show(self.alpha)}", source=where)

    def attribute(self, name: str) -> str:
        """The value of attribute ``name`` (``unknown`` when the object does not carry it)."""
        return self.attributes.get(name, UNKNOWN)

    def chance(self, name: str, value: str) -> float:
        """How likely the object's ``name`` is ``value``: its alternatives' probability when
        perception gave some for ``name``, else 1 for its value and 0 for any other."""
        alternatives = self.alternatives.get(name)
        if alternatives is None:
            return 1.0 if self.attribute(name) == value else 0.0
        return alternatives.get(value, 0.0)

    def may_be(self, name: str, value: str) -> bool:
        """Whether the object's ``name`` may be ``value``: its value, or one of perception's
        alternatives at least :data:`MAY_BE` likely (an answer keeps it as a candidate)."""
        return self.attribute(name) == value or self.chance(name, value) >= MAY_BE

    @property
    def category(self) -> str:
        """What the object is ("mug"), or ``unknown``."""
        return self.attribute("category")

    @property
    def center(self) -> tuple[float, float]:
        """The centroid, never ``None``."""
        assert self.centroid is not None
        return self.centroid

    def to_dict(self) -> dict[str, Any]:
        data: dict[str, Any] = {
            "id": self.id,
            "shape": self.shape,
            "color": self.color,
            "bbox": list(self.bbox),
            "centroid": list(self.center),
            "area": self.area,
            "alpha": self.alpha,
            "attributes": dict(self.attributes),
        }
        for name in ("score", "visible", "detection_id"):
            if getattr(self, name) is not None:
                data[name] = getattr(self, name)
        if self.alternatives:
            data["alternatives"] = {a: dict(v) for a, v in self.alternatives.items()}
        if self.contour is not None:
            data["contour"] = [list(p) for p in self.contour]
        return data

    @classmethod
    def from_dict(cls, data: Any, *, source: str | None = None) -> SceneObject:
        if not isinstance(data, dict):
            raise SceneError(f"an object must be a JSON object, got {type(data).__name__}", source=source)
        unknown = [k for k in data if k not in OBJECT_KEYS]
        if unknown:
            key = str(unknown[0])[:40]
            raise SceneError(f"unknown key {key!r} in an object (known: {', '.join(OBJECT_KEYS)})"
                             f"{suggest(key, OBJECT_KEYS)}; other things perception knows go in 'attributes'",
                             source=source)
        missing = [k for k in ("id", "bbox") if k not in data]
        if missing:
            raise SceneError(f"object is missing {', '.join(missing)}", source=source)
        if "color" in data and "colour" in data:
            raise SceneError("give 'color' or 'colour', not both", source=source)
        attributes = data.get("attributes", {})
        if not isinstance(attributes, dict):
            raise SceneError("'attributes' must be a mapping of name to value", source=source)
        if "category" in data:
            if "category" in attributes and attributes["category"] != data["category"]:
                raise SceneError(f"category is {data['category']!r} but attributes say {attributes['category']!r}",
                                 source=source)
            attributes = {**attributes, "category": data["category"]}
        contour = data.get("contour")
        try:
            return cls(
                id=data["id"],
                shape=data.get("shape", UNKNOWN),
                color=str(data.get("color", data.get("colour", UNKNOWN))) if data.get("color", data.get("colour"))
                is not None else UNKNOWN,
                bbox=tuple(data["bbox"]) if isinstance(data["bbox"], (list, tuple)) else data["bbox"],
                centroid=tuple(data["centroid"]) if data.get("centroid") is not None else None,
                area=data.get("area"),
                alpha=data.get("alpha", 0),
                contour=tuple((int(p[0]), int(p[1])) for p in contour) if contour else None,
                attributes=attributes,
                score=data.get("score"),
                visible=data.get("visible"),
                alternatives=data.get("alternatives") or {},
                detection_id=data.get("detection_id"),
            )
        except SceneError as exc:
            raise SceneError(str(exc), source=source) from exc
        except (TypeError, ValueError, IndexError) as exc:
            raise SceneError(f"malformed object: {exc}", source=source) from exc


def _parse_json(text: str, source: str | None) -> Any:
    """JSON text, parsed; a SceneError says where it is not JSON (or not acceptable JSON)."""
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise SceneError(f"not valid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}", source=source) from exc
    except (ValueError, RecursionError) as exc:  # a 5000-digit number, nesting beyond Python's stack
        raise SceneError(f"not acceptable JSON: {str(exc)[:120]}", source=source) from exc


def _read_json(path: str | Path, limit: int, what: str) -> Any:
    """A JSON file of at most ``limit`` bytes (a regular file only), parsed."""
    where = str(path)
    data = read_capped(path, limit, lambda why: SceneError(why, source=where))
    try:
        return _parse_json(data.decode("utf-8"), where)
    except UnicodeDecodeError as exc:
        raise SceneError(f"{what} is UTF-8 JSON text", source=where) from exc


def _sized(objects: list[SceneObject]) -> list[SceneObject]:
    """``objects``, each of a category given its ``size`` from the areas if it has none
    (:mod:`itr_engine.sizes`: "the big plate", "the small one")."""
    if not any(o.category != UNKNOWN and "size" not in o.attributes for o in objects):
        return objects

    words = size_words([(o.category, o.area or 0.0) for o in objects])
    return [_with_attribute(o, "size", w) if o.category != UNKNOWN and "size" not in o.attributes
            else o for o, w in zip(objects, words, strict=True)]


def _with_attribute(obj: SceneObject, name: str, value: str) -> SceneObject:
    """``obj`` with attribute ``name`` set to ``value``, a word already checked (a size word):
    a copy, not checked again (``dataclasses.replace`` would check every field of it anew)."""
    out = SceneObject.__new__(SceneObject)
    out.__dict__.update(obj.__dict__, attributes={**obj.attributes, name: value})
    return out


@dataclass(frozen=True)
class Scene:
    """What a robot sees: the image size and the objects in it (of a category without ``size``:
    one from the areas). A scene does not change once made, so what is derived from it alone
    (ids, each attribute's values, counts a prompt says) is made once and kept (:meth:`derived`):
    a question or answer over a 10,000-object scene does not walk every object again."""

    MAX_FILE: ClassVar[int] = MAX_SCENE_FILE  # bytes of a scene's JSON at most (a file, a stored one)

    width: int
    height: int
    objects: list[SceneObject] = field(default_factory=list)
    source: str | None = field(default=None, compare=False)
    _index: dict[int, SceneObject] = field(init=False, repr=False, compare=False, default_factory=dict)
    _derived: dict[Hashable, Any] = field(init=False, repr=False, compare=False, default_factory=dict)

    def __post_init__(self) -> None:
        if not all(isinstance(v, int) and not isinstance(v, bool) and 0 < v <= MAX_COORD
                   for v in (self.width, self.height)):
            raise SceneError(f"width and height must be whole numbers from 1 to {MAX_COORD}, got "
                             f"{_show(self.width)} x {_show(self.height)}", source=self.source)
        if len(self.objects) > MAX_OBJECTS:
            raise SceneError(f"a scene holds at most {MAX_OBJECTS} objects, got {len(self.objects)}",
                             source=self.source)
        for obj in self.objects:
            if not isinstance(obj, SceneObject):
                raise SceneError(f"objects must be SceneObject, got {type(obj).__name__}", source=self.source)
        object.__setattr__(self, "objects", _sized(list(self.objects)))
        for obj in self.objects:
            if obj.id in self._index:
                raise SceneError(f"duplicate object id {obj.id}", source=self.source)
            self._index[obj.id] = obj

    def by_id(self, object_id: int) -> SceneObject:
        obj = self._index.get(object_id)
        if obj is not None:
            return obj
        raise SceneError(f"no object with id {object_id}", source=self.source)

    @property
    def ids(self) -> list[int]:  # (a new list each time: the caller may change it)
        return list(self.derived("ids", lambda: tuple(o.id for o in self.objects)))

    @property
    def id_set(self) -> frozenset[int]:
        """The objects' ids, to test membership in (made once)."""
        return self.derived("id_set", lambda: frozenset(self._index))

    def position(self, object_id: int) -> int | None:
        """Where object ``object_id`` is in :attr:`objects` (none: not in the scene)."""
        return self.derived("positions", lambda: {o.id: i for i, o in enumerate(self.objects)}).get(object_id)

    def values_of(self, attribute: str) -> frozenset[str]:
        """Every value of ``attribute`` the objects have (``unknown`` for one that has none)."""
        return self.derived(("values", attribute), lambda: frozenset(o.attribute(attribute) for o in self.objects))

    def derived(self, key: Hashable, make: Callable[[], T]) -> T:
        """What ``make()`` derives from this scene alone, made on first use and kept under
        ``key`` (what is derived, and from what). Two threads making it at once get equal values."""
        try:
            value: T = self._derived[key]
        except KeyError:
            value = self._derived[key] = make()
        return value

    def to_dict(self) -> dict[str, Any]:
        return {"width": self.width, "height": self.height, "objects": [o.to_dict() for o in self.objects]}

    def to_json(self, **kwargs: Any) -> str:
        return json.dumps(self.to_dict(), **kwargs)

    @classmethod
    def from_dict(cls, data: Any, *, source: str | None = None) -> Scene:
        if not isinstance(data, dict):
            raise SceneError(f"a scene must be a JSON object, got {type(data).__name__}", source=source)
        for key in ("width", "height", "objects"):
            if key not in data:
                raise SceneError(f"scene is missing {key!r}", source=source)
        if not isinstance(data["objects"], list):
            raise SceneError("'objects' must be a list", source=source)

        objects = []
        for i, o in enumerate(data["objects"]):
            if not i % 256:
                check("reading a scene")  # (a request past its time limit stops here)
            objects.append(SceneObject.from_dict(o, source=f"{source or 'scene'}: objects[{i}]"))
        return cls(width=data["width"], height=data["height"], objects=objects, source=source)

    @classmethod
    def from_json(cls, text: str, *, source: str | None = None) -> Scene:
        return cls.from_dict(_parse_json(text, source), source=source)

    @classmethod
    def from_detections(cls, data: Any, labels: Any = None, image: Any = None, *, width: int | None = None,
                        height: int | None = None, min_score: float | None = None, nms_iou: float | None = None,
                        source: str | None = None) -> Scene:
        """A scene from a detector's output: a ROS vision_msgs/Detection2DArray or COCO results
        (parsed JSON, or a file), with ``labels`` naming numeric classes (a file, a COCO
        ``categories`` list or a mapping). With ``image`` (a BGR array or a path) each object's
        colour is measured from its pixels; without one, give ``width`` and ``height``.
        Detections scored below ``min_score`` are dropped, and duplicates of one category
        overlapping by more than ``nms_iou`` merged (:mod:`itr_engine.detections`)."""
        from . import detections as d

        for name, value in (("min_score", min_score), ("nms_iou", nms_iou)):
            if value is not None:
                _number(value, name, source or "detections", low=0.0, high=1.0)
        if isinstance(data, (str, Path)):
            source = source or str(data)
            data = _read_json(data, d.MAX_FILE, "detections")
        names = d.read_labels(labels) if labels is not None else None
        found = d.select(d.read_detections(data, names), min_score=d.MIN_SCORE if min_score is None else min_score,
                         nms_iou=d.NMS_IOU if nms_iou is None else nms_iou)
        if image is not None:
            from .perception.image import load_frame

            image = load_frame(image)
            height, width = image.shape[:2]
        if width is None or height is None:
            raise SceneError("detections do not say how big the image is: give the image, or width and height",
                             source=source)
        return cls.from_dict(d.scene_data(found, width, height, image), source=source)

    @classmethod
    def load(cls, path: str | Path) -> Scene:
        """Read a scene JSON file (the format ``itr perceive --json`` prints)."""
        return cls.from_dict(_read_json(path, MAX_SCENE_FILE, "a scene file"), source=str(path))
