"""A detector's output as a scene (issue 14): vision_msgs/Detection2DArray and COCO results,
colours measured from real pixels (OpenCV), sizes from areas, α from the boxes' contacts."""

from __future__ import annotations

import base64
import json
import os
import re
from pathlib import Path
from typing import Any

import cv2
import pytest

from itr_engine import Engine, Scene, SceneError
from itr_engine.detections import MAX_DETECTIONS, read_detections, select
from itr_engine.perception import render_scene
from itr_engine.serve.server import Server
from itr_engine.serve.store import MemoryStore
from itr_engine.sizes import size_words

from .helpers import SCENES, run

TRUTH = Scene.load(SCENES / "kitchen_01.json")
NAMES = sorted({o.category for o in TRUTH.objects})
COCO_CATEGORIES = [{"id": 40 + i, "name": n, "supercategory": "kitchen"} for i, n in enumerate(NAMES)]


def _ros2(objects: list[Any], score: float = 0.8) -> dict[str, Any]:
    return {"header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": "camera"}, "detections": [
        {"id": str(o.id), "results": [{"hypothesis": {"class_id": o.category, "score": score},
                                       "pose": {"pose": {}, "covariance": [0.0] * 36}}],
         "bbox": {"center": {"position": {"x": o.center[0], "y": o.center[1]}, "theta": 0.0},
                  "size_x": o.bbox[2], "size_y": o.bbox[3]}} for o in objects]}


def _coco(objects: list[Any]) -> list[dict[str, Any]]:
    ids = {c["name"]: c["id"] for c in COCO_CATEGORIES}
    return [{"image_id": 7, "category_id": ids[o.category], "bbox": list(o.bbox), "score": 0.9} for o in objects]


@pytest.fixture(scope="module")
def photo(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("kitchen") / "kitchen.png"
    assert cv2.imwrite(str(path), render_scene(TRUTH))
    return path


def _same(found: Scene) -> None:
    assert [(o.category, o.color, o.bbox) for o in found.objects] == \
        [(o.category, o.color, o.bbox) for o in TRUTH.objects]


def test_vision_msgs_with_the_image_gives_categories_and_measured_colours(photo: Path) -> None:
    found = Scene.from_detections(_ros2(TRUTH.objects), image=photo)
    _same(found)
    assert {o.attribute("size") for o in found.objects} == {"small", "medium", "large"}
    assert all(o.score == 0.8 for o in found.objects)


def test_ros1_field_names_and_numeric_classes_with_labels(photo: Path) -> None:
    msg = _ros2(TRUTH.objects)
    for det in msg["detections"]:
        hyp = det["results"][0].pop("hypothesis")
        det["results"][0].update({"id": 40 + NAMES.index(hyp["class_id"]), "score": hyp["score"]})
        det["bbox"]["center"] = det["bbox"]["center"]["position"] | {"theta": 0.0}
    _same(Scene.from_detections(msg, COCO_CATEGORIES, image=photo))


def test_coco_results_with_a_coco_dataset_or_a_names_file(photo: Path, tmp_path: Path) -> None:
    dataset = tmp_path / "instances.json"
    dataset.write_text(json.dumps({"images": [], "annotations": [], "categories": COCO_CATEGORIES}))
    results = tmp_path / "results.json"
    results.write_text(json.dumps(_coco(TRUTH.objects)))
    _same(Scene.from_detections(results, dataset, photo))
    names = tmp_path / "kitchen.names"
    names.write_text("\n".join(["background"] * 40 + NAMES) + "\n")
    _same(Scene.from_detections(_coco(TRUTH.objects), names, photo))


def test_duplicates_and_weak_detections_are_left_out() -> None:
    msg = _ros2(TRUTH.objects)
    dup = json.loads(json.dumps(msg["detections"][0]))
    dup["bbox"]["center"]["position"]["x"] += 4
    dup["results"][0]["hypothesis"]["score"] = 0.5
    weak = json.loads(json.dumps(msg["detections"][3]))
    weak["results"][0]["hypothesis"]["score"] = 0.1
    weak["bbox"]["center"]["position"]["x"] = 320
    msg["detections"] += [dup, weak]
    found = Scene.from_detections(msg, width=640, height=480)
    assert len(found.objects) == len(TRUTH.objects)
    assert len(Scene.from_detections(msg, width=640, height=480, min_score=0.05, nms_iou=0.99).objects) == 14
    other = read_detections(msg)[0]
    assert len(select([other, type(other)("mug", 0.7, other.bbox)])) == 2  # another category is another object


def test_alpha_comes_from_the_boxes_contacts() -> None:
    boxes = [[10, 10, 40, 40], [52, 10, 40, 40], [300, 300, 40, 40], [310, 305, 35, 30], [600, 200, 40, 40]]
    data = [{"category_id": "mug", "bbox": b, "score": 0.9} for b in boxes]
    assert [o.alpha for o in Scene.from_detections(data, width=640, height=480, nms_iou=1.0).objects] == \
        [1, 1, 4, 4, 1]  # touching; touching; more than half covered (both ways: 4); at the border


@pytest.mark.parametrize(("data", "why"), [
    ({"detections": [{"results": [], "bbox": {}}]}, "detections[0].results: must be a non-empty list"),
    ({"detections": [{"results": [{"hypothesis": {"class_id": "cup", "score": 0.9}}]}]},
     "detections[0]: has no 'bbox'"),
    ({"detections": [{"results": [{"hypothesis": {"class_id": "cup", "score": 2}}], "bbox": {}}]},
     "score: must be a finite number from 0 to 1"),
    ([{"category_id": 3, "bbox": [0, 0, 5, 5]}], "class 3 has no name; give the labels"),
    ([{"category_id": "cup", "bbox": [0, 0, 5]}], "[0].bbox: must be [x, y, width, height]"),
    ([{"category_id": "cup", "bbox": [0, 0, float("nan"), 5]}], "must be a finite number"),
    ({"boxes": []}, "expected a vision_msgs/Detection2DArray"),
    ([{"category_id": "cup", "bbox": [0, 0, 5, 5]}] * (MAX_DETECTIONS + 1), f"at most {MAX_DETECTIONS}"),
])
def test_bad_detections_say_which_field(data: Any, why: str) -> None:
    with pytest.raises(SceneError, match=re.escape(why)):
        Scene.from_detections(data, width=100, height=100)


def test_no_image_and_no_size_or_a_fifo_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(SceneError, match="give the image, or width and height"):
        Scene.from_detections([])
    fifo = tmp_path / "detections.json"
    os.mkfifo(fifo)
    with pytest.raises(SceneError, match="regular file"):
        Scene.from_detections(fifo, width=10, height=10)
    with pytest.raises(SceneError, match="min_score"):
        Scene.from_detections([], width=10, height=10, min_score=float("nan"))


def test_sizes_within_a_category_else_over_the_scene() -> None:
    assert size_words([("plate", 100), ("plate", 400), ("plate", 200), ("mug", 50), ("fork", 30)]) == \
        ["small", "large", "medium", "small", "small"]
    assert size_words([("mug", 100), ("mug", 110)]) == ["medium", "medium"]  # alike: nobody says "the big one"


def test_a_kitchen_dialogue_on_a_detectors_scene(photo: Path) -> None:
    session = Engine.from_yaml("kitchen").start(Scene.from_detections(_coco(TRUTH.objects), COCO_CATEGORIES, photo))
    assert session.answer("a cup").kind == "color"
    assert session.answer("black").kind == "confirm" and session.prompt.highlight == 9


def test_the_cli_reads_detections_for_an_image(photo: Path, tmp_path: Path) -> None:
    det = tmp_path / "boxes.json"
    det.write_text(json.dumps(_ros2(TRUTH.objects)))
    code, out, _ = run("perceive", str(photo), "--detections", str(det), "--json")
    assert code == 0 and [o["color"] for o in json.loads(out)["objects"]] == [o.color for o in TRUTH.objects]
    code, out, _ = run("perceive", str(photo), "--detections", str(det))
    assert code == 0 and "red mug" in out and "score 0.80" in out
    with pytest.raises(SystemExit) as exit_:
        run("perceive", str(photo), "--labels", str(det))
    assert exit_.value.code == 2


def test_the_protocol_takes_detections_inline_and_nothing_else(photo: Path) -> None:
    server = Server(MemoryStore())

    def ask(**request: Any) -> dict[str, Any]:
        reply: dict[str, Any] = json.loads(server.handle(json.dumps({"id": 1, **request})))
        return reply

    image = base64.b64encode(photo.read_bytes()).decode()
    reply = ask(op="perceive", detections=_coco(TRUTH.objects), labels=COCO_CATEGORIES, image_data=image)
    assert [o["color"] for o in reply["scene"]["objects"]] == [o.color for o in TRUTH.objects]
    reply = ask(op="start", flow="kitchen", detections=_ros2(TRUTH.objects), width=640, height=480)
    assert reply["prompt"]["kind"] == "category"
    for bad, code in ((dict(detections=str(photo), width=9, height=9), "bad_request"),
                      (dict(detections=[], labels="/etc/passwd", width=9, height=9), "bad_request"),
                      (dict(detections=[], scene=TRUTH.to_dict()), "bad_request"),
                      (dict(detections=[]), "bad_scene"),
                      (dict(detections=[], width="wide", height=9), "bad_request")):
        assert ask(op="perceive", **bad)["error"]["code"] == code, bad


def test_alpha_and_suppression_agree_with_the_plain_definitions_on_many_boxes() -> None:
    """The vectorised versions against the definitions written out, box by box (and a hostile
    client's 5000 boxes are read at all: the plain loops took half a minute)."""
    import random

    from itr_engine.detections import Detection, _alphas
    from itr_engine.geometry import CONTACT_PX, alpha_for

    rng = random.Random(3)
    boxes = [[rng.randint(-5, 600), rng.randint(-5, 440), rng.randint(5, 60), rng.randint(5, 60)] for _ in range(150)]

    def plain(i: int) -> int:
        x, y, w, h = boxes[i]
        contacts, separable = int(x <= 0 or y <= 0 or x + w >= 640 or y + h >= 480), True
        for j, (u, v, s, t) in enumerate(boxes):
            ix, iy = min(x + w, u + s) - max(x, u), min(y + h, v + t) - max(y, v)
            if i != j and ix >= -CONTACT_PX and iy >= -CONTACT_PX:
                contacts += 1
                separable = separable and not (ix > 0 and iy > 0 and ix * iy > 0.5 * w * h)
        return alpha_for(contacts, separable=separable)

    assert _alphas(boxes, 640, 480) == [plain(i) for i in range(len(boxes))]
    found = [Detection(rng.choice("ab"), rng.random(), (b[0], b[1], b[2], b[3])) for b in boxes]
    kept: list[Detection] = []
    for d in sorted((d for d in found if d.score >= 0.3), key=lambda d: -d.score):
        if all(k.label != d.label or _iou(k.bbox, d.bbox) <= 0.5 for k in kept):
            kept.append(d)
    assert select(found) == kept
    many = [{"category_id": "mug", "bbox": [rng.uniform(0, 600), rng.uniform(0, 440), 40, 40], "score": 0.9}
            for _ in range(MAX_DETECTIONS)]
    assert len(Scene.from_detections(many, width=640, height=480, nms_iou=1.0).objects) == MAX_DETECTIONS


def _iou(a: tuple[float, ...], b: tuple[float, ...]) -> float:
    ix = max(0.0, min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0]))
    iy = max(0.0, min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1]))
    return ix * iy / (a[2] * a[3] + b[2] * b[3] - ix * iy)
