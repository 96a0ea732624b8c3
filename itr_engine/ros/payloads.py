"""The node's JSON messages (std_msgs/String ``data``): what comes in read and checked, what
goes out made from the protocol's objects (``docs/protocol.md``), so one schema serves every
remote front end.

Out: ``prompt`` (the protocol's prompt plus ``session`` and ``turn``), ``result`` (the
protocol's result plus ``session``; its ``object`` with ``description``), ``candidates``
(ids, detection ids and boxes), ``workload`` (clutter, each object's W and category) and
``error`` (``{code, message, topic}``). In: ``detections/json`` (a Detection2DArray or COCO
results as JSON, with its ``header.stamp``).
"""

from __future__ import annotations

import json
from typing import Any

from .. import Scene, describe
from ..errors import ItrError, RequestError

__all__ = ["MAX_TEXT", "Stamp", "candidates", "dumps", "error", "prompt", "read_detections_json", "result",
           "stamp_of", "workload"]

#: Bytes of one incoming JSON message at most (5000 detections fit).
MAX_TEXT = 16 * 2**20
#: A header stamp, (sec, nanosec); (0, 0) is none.
Stamp = tuple[int, int]


def dumps(payload: dict[str, Any]) -> str:
    """Strict JSON: never NaN or Infinity (other JSON readers refuse them)."""
    return json.dumps(payload, allow_nan=False, separators=(",", ":"))


def _refuse(name: str) -> Any:
    raise RequestError("bad_json", f"{name} is not a JSON number (only finite numbers are)")


def stamp_of(data: Any) -> Stamp | None:
    """A message's ``header.stamp`` (JSON or typed), or None when it has none (or it is zero)."""
    header = data.get("header") if isinstance(data, dict) else getattr(data, "header", None)
    stamp = header.get("stamp") if isinstance(header, dict) else getattr(header, "stamp", None)
    if isinstance(stamp, dict):
        sec, nano = stamp.get("sec"), stamp.get("nanosec", 0)
    else:
        sec, nano = getattr(stamp, "sec", None), getattr(stamp, "nanosec", 0)
    if not all(isinstance(v, int) and not isinstance(v, bool) for v in (sec, nano)):
        return None
    assert isinstance(sec, int) and isinstance(nano, int)
    return (sec, nano) if (sec, nano) != (0, 0) else None


def read_detections_json(text: str) -> tuple[Any, Stamp | None]:
    """The parsed detections of a ``detections/json`` message and its stamp; checked as a scene
    would read them (a RequestError or SceneError names what is wrong)."""
    if len(text) > MAX_TEXT:
        raise RequestError("too_large", f"a detections message is at most {MAX_TEXT} bytes, got {len(text)}")
    try:
        data = json.loads(text, parse_constant=_refuse)
    except (ValueError, RecursionError) as exc:
        raise RequestError("bad_json", f"not JSON: {str(exc)[:160]}") from exc
    if not isinstance(data, (dict, list)):
        raise RequestError("bad_request", "detections are a vision_msgs/Detection2DArray as JSON "
                           "({\"header\": ..., \"detections\": [...]}) or COCO results ([...])")
    Scene.from_detections(data, width=1_000_000, height=1_000_000, source="detections/json")  # checks every field
    return data, stamp_of(data)


def prompt(state: dict[str, Any], turn: int) -> dict[str, Any]:
    return {**state["prompt"], "session": state["session"], "turn": turn, "finished": state["finished"]}


def result(state: dict[str, Any], scene: Scene | None, locale: str | None) -> dict[str, Any]:
    out: dict[str, Any] = {**state["result"], "session": state["session"]}
    obj = out.get("object")
    if isinstance(obj, dict) and scene is not None:
        out["object"] = {**obj, "description": describe(scene.by_id(int(obj["id"])), scene, locale or "en")}
    return out


def candidates(state: dict[str, Any], turn: int, scene: Scene) -> dict[str, Any]:
    ids = state["prompt"]["candidates"]
    return {"session": state["session"], "turn": turn, "candidates": [
        {"id": o.id, "detection_id": o.detection_id, "bbox": list(o.bbox)} for o in map(scene.by_id, ids)]}


def workload(sid: str, scene: Scene, attributes: tuple[str, ...]) -> dict[str, Any]:
    from ..metrics import workload_report

    report = workload_report(scene, attributes)
    objects = [{"id": o.id, "detection_id": scene.by_id(o.id).detection_id, "W": o.W,
                "category": o.category.to_dict()} for o in report.objects]
    clutter = {"scene_clutter": report.scene_clutter, "averaged_object_clutter": report.averaged_object_clutter}
    return {"session": sid, "attributes": list(attributes), "objects": objects,
            **{k: c.to_dict() for k, c in clutter.items() if c is not None}}


def error(exc: ItrError, topic: str) -> dict[str, Any]:
    return {"code": exc.code, "message": str(exc), "topic": topic}
