from __future__ import annotations

import json
import math

import pytest

from itr_engine import Scene, SceneError, SceneObject


def test_centroid_and_area_from_bbox() -> None:
    o = SceneObject(id=1, shape="square", color="red", bbox=(10, 20, 50, 40))
    assert o.centroid == (35.0, 40.0)
    assert o.area == 2000.0
    assert o.alpha == 0


def test_round_trip_json(fig6: Scene) -> None:
    again = Scene.from_json(fig6.to_json())
    assert again == fig6
    data = json.loads(fig6.to_json())
    assert set(data) == {"width", "height", "objects"}
    assert set(data["objects"][0]) == {"id", "shape", "color", "bbox", "centroid", "area", "alpha", "attributes"}


@pytest.mark.parametrize(("obj", "message"), [
    ({"id": 0, "shape": "sqare", "color": "red", "bbox": [0, 0, 5, 5]}, "did you mean 'square'"),
    ({"id": 0, "shape": "square", "color": "purpel", "bbox": [0, 0, 5, 5]}, "did you mean 'purple'"),
    ({"id": 0, "shape": "square", "color": "red", "bbox": [0, 0, 0, 5]}, "positive"),
    ({"id": 0, "shape": "square", "color": "red", "bbox": [0, 0]}, "bbox"),
    ({"id": "x", "shape": "square", "color": "red", "bbox": [0, 0, 5, 5]}, "id must be an integer"),
    ({"id": 0, "shape": "square", "color": "red", "bbox": [0, 0, 5, 5], "alpha": 2}, "alpha"),
    ({"shape": "square"}, "missing"),
])
def test_bad_objects_are_clear_errors(obj: dict[str, object], message: str) -> None:
    with pytest.raises(SceneError, match=message):
        Scene.from_dict({"width": 10, "height": 10, "objects": [obj]}, source="s.json")


def test_bad_scene_files(tmp_path) -> None:  # type: ignore[no-untyped-def]
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(SceneError, match=r"bad.json: not valid JSON"):
        Scene.load(bad)
    with pytest.raises(SceneError, match="cannot read"):
        Scene.load(tmp_path / "missing.json")
    one = {"id": 0, "shape": "circle", "color": "red", "bbox": [0, 0, 2, 2]}
    dup = {"width": 10, "height": 10, "objects": [one, one]}
    with pytest.raises(SceneError, match="duplicate object id"):
        Scene.from_dict(dup)


@pytest.mark.parametrize(("change", "why"), [
    ({"bbox": [0, 0, float("inf"), 10]}, "bbox must be a finite number"),
    ({"bbox": [0, 0, 1e300, 10]}, "bbox must be a finite number from"),
    ({"bbox": [0, 0, 10**400, 10]}, "an integer of 1329 bits"),
    ({"bbox": [0, 0, True, 10]}, "bbox must be a number"),
    ({"centroid": [float("nan"), 1]}, "centroid must be a finite number"),
    ({"centroid": [1]}, "centroid must be two numbers"),
    ({"area": float("-inf")}, "area must be a finite number"),
    ({"area": "big"}, "area must be a number"),
    ({"alpha": 10**5000}, "alpha must be one of"),
    ({"id": 10**400}, "id must be an integer of at most 2\\^53"),
    ({"shape": "x" * 5000}, "shape must be printable text of at most 64 characters"),
])
def test_numbers_in_a_scene_are_finite_and_bounded(change: dict[str, object], why: str) -> None:
    obj = {"id": 0, "shape": "square", "color": "red", "bbox": [1, 2, 30, 40], **change}
    with pytest.raises(SceneError, match=why) as caught:
        Scene.from_dict({"width": 100, "height": 100, "objects": [obj]})
    assert len(str(caught.value)) < 400


def test_scene_size_and_object_count_are_bounded() -> None:
    for w in (10**400, 0, 2_000_000, 1.5):
        with pytest.raises(SceneError, match="width and height"):
            Scene.from_dict({"width": w, "height": 100, "objects": []})
    many = [{"id": i, "shape": "square", "color": "red", "bbox": [0, 0, 1, 1]} for i in range(10_001)]
    with pytest.raises(SceneError, match="at most 10000 objects"):
        Scene.from_dict({"width": 100, "height": 100, "objects": many})


def test_workload_of_a_thousand_indistinguishable_objects_saturates() -> None:
    from itr_engine.metrics import scene_workload

    objs = [{"id": i, "shape": "unknown", "color": "unknown", "bbox": [i % 90, i // 90, 5, 5], "alpha": 4}
            for i in range(1000)]
    report = scene_workload(Scene.from_dict({"width": 200, "height": 200, "objects": objs}))
    assert all(math.isfinite(o["W"]) for o in report["objects"]) and report["objects"][0]["category"]["level"] == 5
