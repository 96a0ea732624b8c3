"""The scene model: the objects a robot sees, as perception reports them.

``bbox`` is ``(x, y, w, h)`` in image pixels (OpenCV's ``boundingRect``
convention); ``centroid`` is ``(cx, cy)`` and defaults to the centre of the box;
``area`` defaults to ``w * h``; ``alpha`` is the thesis' occlusion level
(0 free, 1 one neighbour or the border, 4 more than one or inseparable).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .errors import SceneError
from .suggest import suggest
from .vocabulary import vocabulary

__all__ = ["Scene", "SceneObject"]

_ALPHAS = (0, 1, 4)
UNKNOWN = "unknown"


def _known(kind: str) -> tuple[str, ...]:
    vocab = vocabulary()
    names = vocab.shapes if kind == "shape" else vocab.colors
    return (*names, UNKNOWN)


def _check_name(kind: str, value: object, where: str) -> str:
    if not isinstance(value, str) or not value.strip():
        raise SceneError(f"{kind} must be a non-empty string, got {value!r}", source=where)
    name = value.strip().lower()
    known = _known(kind)
    if name not in known:
        raise SceneError(f"unknown {kind} {value!r} (known: {', '.join(known)}){suggest(name, known, cutoff=60)}",
                         source=where)
    return name


@dataclass(frozen=True)
class SceneObject:
    """One object of a scene."""

    id: int
    shape: str
    color: str
    bbox: tuple[int, int, int, int]
    centroid: tuple[float, float] | None = None
    area: float | None = None
    alpha: int = 0
    contour: tuple[tuple[int, int], ...] | None = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        where = f"object {self.id!r}"
        if not isinstance(self.id, int) or isinstance(self.id, bool):
            raise SceneError(f"id must be an integer, got {self.id!r}", source=where)
        object.__setattr__(self, "shape", _check_name("shape", self.shape, where))
        object.__setattr__(self, "color", _check_name("color", self.color, where))
        try:
            x, y, w, h = (int(v) for v in self.bbox)
        except (TypeError, ValueError) as exc:
            raise SceneError(f"bbox must be four integers (x, y, w, h), got {self.bbox!r}", source=where) from exc
        if w <= 0 or h <= 0:
            raise SceneError(f"bbox width and height must be positive, got {self.bbox!r}", source=where)
        object.__setattr__(self, "bbox", (x, y, w, h))
        if self.centroid is None:
            object.__setattr__(self, "centroid", (x + w / 2.0, y + h / 2.0))
        else:
            try:
                cx, cy = (float(v) for v in self.centroid)
            except (TypeError, ValueError) as exc:
                raise SceneError(f"centroid must be two numbers, got {self.centroid!r}", source=where) from exc
            object.__setattr__(self, "centroid", (cx, cy))
        if self.area is None:
            object.__setattr__(self, "area", float(w * h))
        if self.alpha not in _ALPHAS:
            raise SceneError(f"alpha must be one of {_ALPHAS}, got {self.alpha!r}", source=where)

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
        }
        if self.contour is not None:
            data["contour"] = [list(p) for p in self.contour]
        return data

    @classmethod
    def from_dict(cls, data: Any, *, source: str | None = None) -> SceneObject:
        if not isinstance(data, dict):
            raise SceneError(f"an object must be a JSON object, got {type(data).__name__}", source=source)
        missing = [k for k in ("id", "shape", "bbox") if k not in data]
        if "color" not in data and "colour" not in data:
            missing.append("color")
        if missing:
            raise SceneError(f"object is missing {', '.join(missing)}", source=source)
        contour = data.get("contour")
        try:
            return cls(
                id=data["id"],
                shape=data["shape"],
                color=str(data.get("color", data.get("colour"))),
                bbox=tuple(data["bbox"]),
                centroid=tuple(data["centroid"]) if data.get("centroid") is not None else None,
                area=float(data["area"]) if data.get("area") is not None else None,
                alpha=data.get("alpha", 0),
                contour=tuple((int(p[0]), int(p[1])) for p in contour) if contour else None,
            )
        except SceneError as exc:
            raise SceneError(str(exc), source=source) from exc
        except (TypeError, ValueError, IndexError) as exc:
            raise SceneError(f"malformed object {data!r}: {exc}", source=source) from exc


@dataclass(frozen=True)
class Scene:
    """What a robot sees: the image size and the objects in it."""

    width: int
    height: int
    objects: list[SceneObject] = field(default_factory=list)
    source: str | None = field(default=None, compare=False)
    _index: dict[int, SceneObject] = field(init=False, repr=False, compare=False, default_factory=dict)

    def __post_init__(self) -> None:
        if not (isinstance(self.width, int) and isinstance(self.height, int)) or self.width <= 0 or self.height <= 0:
            raise SceneError(f"width and height must be positive integers, got {self.width!r}x{self.height!r}",
                             source=self.source)
        object.__setattr__(self, "objects", list(self.objects))
        for obj in self.objects:
            if not isinstance(obj, SceneObject):
                raise SceneError(f"objects must be SceneObject, got {type(obj).__name__}", source=self.source)
            if obj.id in self._index:
                raise SceneError(f"duplicate object id {obj.id}", source=self.source)
            self._index[obj.id] = obj

    def by_id(self, object_id: int) -> SceneObject:
        obj = self._index.get(object_id)
        if obj is not None:
            return obj
        raise SceneError(f"no object with id {object_id}", source=self.source)

    @property
    def ids(self) -> list[int]:
        return [o.id for o in self.objects]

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
        objects = [SceneObject.from_dict(o, source=f"{source or 'scene'}: objects[{i}]")
                   for i, o in enumerate(data["objects"])]
        return cls(width=data["width"], height=data["height"], objects=objects, source=source)

    @classmethod
    def from_json(cls, text: str, *, source: str | None = None) -> Scene:
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise SceneError(f"not valid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}",
                             source=source) from exc
        return cls.from_dict(data, source=source)

    @classmethod
    def load(cls, path: str | Path) -> Scene:
        """Read a scene JSON file (the format ``itr perceive --json`` prints)."""
        p = Path(path)
        try:
            text = p.read_text("utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise SceneError(f"cannot read scene: {exc}", source=str(p)) from exc
        return cls.from_json(text, source=str(p))
