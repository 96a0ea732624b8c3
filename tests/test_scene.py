from __future__ import annotations

import json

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
    assert set(data["objects"][0]) == {"id", "shape", "color", "bbox", "centroid", "area", "alpha"}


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
