"""A detector's output as a scene: ROS ``vision_msgs/Detection2DArray`` and COCO results.

The detector says what each thing is (its category) and where (a box); with the image, each
object's colour is measured from its own pixels (:mod:`itr_engine.perception.colours`), α
from the boxes' contacts, and ``size`` from the areas (:mod:`itr_engine.sizes`). Formats:

- **vision_msgs/Detection2DArray** as JSON, with the message's field names: ``detections[]``
  each with ``results[].hypothesis.class_id`` and ``.score`` (ROS 2; ROS 1 and Foxy's
  ``results[].id``/``.score`` too), ``bbox.center.position.x/y`` (or ``bbox.center.x/y``),
  ``bbox.size_x/size_y`` (pixels, the box's centre and size) and ``id``. A ``class_id`` may be
  a name ("cup") or a number ("47", looked up in the labels).
- **COCO results**: ``[{image_id, category_id, bbox: [x, y, w, h], score}]``; the names of
  the categories come from the labels (a COCO dataset's ``categories``).

Labels: a COCO dataset (or just its ``categories`` list of ``{id, name}``), a mapping of id to
name, or a text file of one name per line (line 0 is id 0, as a YOLO ``.names`` file).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .defaults import DETECTION_MIN_SCORE, DETECTION_NMS_IOU
from .errors import SceneError
from .files import read_capped
from .geometry import CONTACT_PX, alpha_for

__all__ = ["MAX_DETECTIONS", "MIN_SCORE", "NMS_IOU", "Detection", "read_detections", "read_labels",
           "scene_data", "select"]

#: Detections in one message at most (a detector gives a few hundred; COCO keeps 100).
MAX_DETECTIONS = 5000
#: Bytes of a detections or labels file at most.
MAX_FILE = 16 * 2**20
#: Characters of a detection's own id at most (the scene keeps it as the object's ``detection_id``).
MAX_REF = 64
#: Defaults (named in :mod:`itr_engine.defaults`, which the ROS node's parameters start from):
#: detections scored below MIN_SCORE are dropped; boxes of one category overlapping by more
#: than NMS_IOU intersection over union are one object (non-maximum suppression).
MIN_SCORE = DETECTION_MIN_SCORE
NMS_IOU = DETECTION_NMS_IOU


@dataclass(frozen=True)
class Detection:
    """One box from a detector: what it is, how sure, where (x, y, w, h in pixels)."""

    label: str
    score: float
    bbox: tuple[float, float, float, float]
    ref: str | int | None = None  # the detection's own id, if it had one (the object's detection_id)

    def to_object(self, id: int, width: int, height: int) -> dict[str, Any]:
        """The object in scene JSON (the box clipped to the image; one wholly outside it is an error;
        ``detection_id`` the detection's own id)."""
        x, y, w, h = self.bbox
        x0, y0 = max(0, math.floor(x)), max(0, math.floor(y))
        x1, y1 = min(width, math.ceil(x + w)), min(height, math.ceil(y + h))
        if x1 <= x0 or y1 <= y0:
            raise _bad(f"detection {self.ref if self.ref is not None else id}", f"its box "
                       f"{[round(v, 2) for v in self.bbox]} ({self.label}) lies outside the {width}x{height} image")
        out = {"id": id, "category": self.label, "score": round(self.score, 4),
               "bbox": [x0, y0, max(1, x1 - x0), max(1, y1 - y0)]}
        return out if self.ref is None else {**out, "detection_id": self.ref}


def _bad(where: str, why: str) -> SceneError:
    return SceneError(why, source=where)


def _number(value: Any, where: str, *, low: float = -1e6, high: float = 1e6) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(float(value)) \
            or not low <= float(value) <= high:
        raise _bad(where, f"must be a finite number from {low:g} to {high:g}, got {str(value)[:40]!r}")
    return float(value)


def _get(data: Any, where: str, *keys: str) -> Any:
    """``data[k0][k1]...``; a SceneError names the missing field."""
    for key in keys:
        if not isinstance(data, dict) or key not in data:
            raise _bad(where, f"has no {key!r}")
        data, where = data[key], f"{where}.{key}"
    return data


def _ref(det: Any, where: str) -> str | int | None:
    """A detection's own id: vision_msgs' ``id`` (a string; empty is none) or a COCO annotation's
    ``id`` (a number or a string), kept as given."""
    raw = det.get("id") if isinstance(det, dict) else None
    if raw is None or raw == "":
        return None
    if isinstance(raw, str) and len(raw) <= MAX_REF:
        return raw
    if isinstance(raw, int) and not isinstance(raw, bool) and abs(raw) <= 2**53:
        return raw
    raise _bad(f"{where}.id", f"a detection's id is a string of at most {MAX_REF} characters or an integer of at "
               f"most 2^53, got {str(raw)[:40]!r}")


def _label(raw: Any, labels: Mapping[str, str], where: str) -> str:
    """A category name from a class id: the name itself, or a number looked up in ``labels``."""
    if isinstance(raw, bool) or not isinstance(raw, (str, int)):
        raise _bad(where, f"a class id is a name or a number, got {str(raw)[:40]!r}")
    key = str(raw).strip()
    if key in labels:
        return labels[key]
    if key.lstrip("-").isdigit():
        hint = f" (the labels have {len(labels)} names)" if labels else "; give the labels (--labels FILE)"
        raise _bad(where, f"class {key} has no name{hint}")
    if not key:
        raise _bad(where, "a class id is empty")
    return key


def _vision_msgs(data: dict[str, Any], labels: Mapping[str, str]) -> list[Detection]:
    items = data["detections"]
    if not isinstance(items, list):
        raise _bad("detections", "must be a list (of vision_msgs/Detection2D)")
    out = []
    for i, det in enumerate(items[: MAX_DETECTIONS + 1]):
        where = f"detections[{i}]"
        results = _get(det, where, "results")
        if not isinstance(results, list) or not results:
            raise _bad(f"{where}.results", "must be a non-empty list of hypotheses")
        best = None
        for j, r in enumerate(results):
            at = f"{where}.results[{j}]"
            hyp = r.get("hypothesis", r) if isinstance(r, dict) else r
            raw = _get(hyp, at, "class_id") if isinstance(hyp, dict) and "class_id" in hyp else _get(hyp, at, "id")
            score = _number(_get(hyp, at, "score"), f"{at}.score", low=0.0, high=1.0)
            if best is None or score > best[1]:
                best = (_label(raw, labels, f"{at}.class_id"), score)
        assert best is not None
        box = _get(det, where, "bbox")
        center = _get(box, f"{where}.bbox", "center")
        point = center.get("position", center) if isinstance(center, dict) else center
        cx = _number(_get(point, f"{where}.bbox.center", "x"), f"{where}.bbox.center.x")
        cy = _number(_get(point, f"{where}.bbox.center", "y"), f"{where}.bbox.center.y")
        w = _number(_get(box, f"{where}.bbox", "size_x"), f"{where}.bbox.size_x", low=0.0)
        h = _number(_get(box, f"{where}.bbox", "size_y"), f"{where}.bbox.size_y", low=0.0)
        out.append(Detection(best[0], best[1], (cx - w / 2, cy - h / 2, w, h), _ref(det, where)))
    return out


def _coco(items: list[Any], labels: Mapping[str, str]) -> list[Detection]:
    out = []
    for i, det in enumerate(items[: MAX_DETECTIONS + 1]):
        where = f"[{i}]"
        box = _get(det, where, "bbox")
        if not isinstance(box, list) or len(box) != 4:
            raise _bad(f"{where}.bbox", "must be [x, y, width, height]")
        x, y = (_number(v, f"{where}.bbox") for v in box[:2])
        w, h = (_number(v, f"{where}.bbox", low=0.0) for v in box[2:])
        score = _number(det.get("score", 1.0), f"{where}.score", low=0.0, high=1.0)
        out.append(Detection(_label(_get(det, where, "category_id"), labels, f"{where}.category_id"), score,
                             (x, y, w, h), _ref(det, where)))
    return out


def read_detections(data: Any, labels: Mapping[str, str] | None = None) -> list[Detection]:
    """The detections of a Detection2DArray (a mapping with ``detections``) or of COCO results
    (a list); a SceneError says which field is wrong."""
    names = dict(labels or {})
    if isinstance(data, dict) and "detections" in data:
        found = _vision_msgs(data, names)
    elif isinstance(data, list):
        found = _coco(data, names)
    else:
        raise _bad("detections", "expected a vision_msgs/Detection2DArray ({\"detections\": [...]}) or COCO "
                   "results ([{\"category_id\", \"bbox\", \"score\"}, ...])")
    if len(found) > MAX_DETECTIONS:
        raise _bad("detections", f"at most {MAX_DETECTIONS} detections, got more")
    return found


def read_labels(source: str | Path | Any) -> dict[str, str]:
    """Category names by id, from a file (JSON or one name per line) or from its parsed JSON."""
    if isinstance(source, (str, Path)):
        where = str(source)
        text = read_capped(source, MAX_FILE, lambda why: _bad(where, why)).decode("utf-8", "replace")
        if not text.lstrip().startswith(("{", "[")):
            return {str(i): line.strip() for i, line in enumerate(text.splitlines()) if line.strip()}
        try:
            source = json.loads(text)
        except (ValueError, RecursionError) as exc:
            raise _bad(where, f"labels are not valid JSON: {str(exc)[:80]}") from exc
    if isinstance(source, dict) and "categories" in source:
        source = source["categories"]
    if isinstance(source, list) and all(isinstance(c, dict) and "id" in c and isinstance(c.get("name"), str)
                                        and c["name"].strip() for c in source):  # (a name null is no name)
        return {str(c["id"]): str(c["name"]) for c in source}
    if isinstance(source, dict) and all(isinstance(v, str) for v in source.values()):
        return {str(k): v for k, v in source.items()}
    if isinstance(source, list) and all(isinstance(v, str) for v in source):
        return {str(i): v for i, v in enumerate(source)}
    raise _bad("labels", "labels are a COCO 'categories' list ([{id, name}]), a mapping of id to name, or names "
               "in class order (a list, or one per line)")


def _overlaps(boxes: Any, rows: slice) -> tuple[Any, Any]:
    """Overlap widths and heights (negative: the gap) of the boxes ``rows`` with every box, (n, 4) x, y, w, h."""
    import numpy as np

    a = boxes[rows]
    ix = np.minimum(a[:, None, 0] + a[:, None, 2], boxes[None, :, 0] + boxes[None, :, 2]) - \
        np.maximum(a[:, None, 0], boxes[None, :, 0])
    iy = np.minimum(a[:, None, 1] + a[:, None, 3], boxes[None, :, 1] + boxes[None, :, 3]) - \
        np.maximum(a[:, None, 1], boxes[None, :, 1])
    return ix, iy


_ROWS = 256  # boxes compared with all the others at once (bounds the memory: 256 x 5000 floats)


def select(found: list[Detection], *, min_score: float = MIN_SCORE, nms_iou: float = NMS_IOU) -> list[Detection]:
    """The detections scored at least ``min_score``, with duplicates of one category (boxes
    overlapping by more than ``nms_iou``) reduced to the best scored: non-maximum suppression
    (greedy, best first; vectorised, so 5000 boxes take a fraction of a second)."""
    import numpy as np

    ranked = sorted((d for d in found if d.score >= min_score and d.bbox[2] > 0 and d.bbox[3] > 0),
                    key=lambda d: -d.score)
    keep = np.ones(len(ranked), bool)
    by_label: dict[str, list[int]] = {}
    for i, d in enumerate(ranked):
        by_label.setdefault(d.label, []).append(i)
    for members in by_label.values():
        idx = np.array(members)
        boxes = np.array([ranked[i].bbox for i in members], np.float64)
        area = boxes[:, 2] * boxes[:, 3]
        alive = np.ones(len(members), bool)
        for k in range(len(members)):
            if not alive[k]:
                continue
            ix, iy = _overlaps(boxes, slice(k, k + 1))
            inter = np.clip(ix[0], 0, None) * np.clip(iy[0], 0, None)
            iou = inter / np.maximum(area[k] + area - inter, 1e-12)
            later = np.arange(len(members)) > k
            alive &= ~(later & (iou > nms_iou))
        keep[idx] = alive
    return [d for d, k in zip(ranked, keep, strict=True) if k]


def _alphas(boxes: list[list[int]], width: int, height: int) -> list[int]:
    """The thesis' α from the boxes: contacts with other boxes (touching within CONTACT_PX)
    and with the image border; a box more than half covered by another is inseparable."""
    import numpy as np

    if not boxes:
        return []
    b = np.array(boxes, np.float64)
    n = len(b)
    border = (b[:, 0] <= 0) | (b[:, 1] <= 0) | (b[:, 0] + b[:, 2] >= width) | (b[:, 1] + b[:, 3] >= height)
    contacts = border.astype(np.int64)
    covered = np.zeros(n, bool)
    for start in range(0, n, _ROWS):
        rows = slice(start, min(start + _ROWS, n))
        ix, iy = _overlaps(b, rows)
        touch = (ix >= -CONTACT_PX) & (iy >= -CONTACT_PX)
        own = np.arange(rows.start, rows.stop)
        touch[np.arange(len(own)), own] = False
        contacts[rows] += touch.sum(axis=1)
        half = 0.5 * b[rows, 2] * b[rows, 3]
        covered[rows] = (touch & (ix > 0) & (iy > 0) & (ix * iy > half[:, None])).any(axis=1)
    return [alpha_for(int(c), separable=not bool(v)) for c, v in zip(contacts, covered, strict=True)]


def scene_data(found: list[Detection], width: int, height: int, image: Any = None) -> dict[str, Any]:
    """Scene JSON for ``found`` in an image of ``width`` x ``height``: category and score from the
    detector, α from the boxes; with ``image`` (BGR), the colour of each object measured from
    its pixels (the scene adds ``size`` from the areas)."""
    objects = [d.to_object(i, width, height) for i, d in enumerate(found)]
    for o, a in zip(objects, _alphas([o["bbox"] for o in objects], width, height), strict=True):
        o["alpha"] = a
    if image is not None:
        from .perception.colours import object_colors

        for o, color in zip(objects, object_colors(image, [o["bbox"] for o in objects]), strict=True):
            o["color"] = color
    return {"width": width, "height": height, "objects": objects}
