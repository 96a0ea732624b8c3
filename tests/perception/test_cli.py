"""`itr perceive`, `itr scenes`, `itr bench perception` from the command line."""

from __future__ import annotations

import json
from pathlib import Path

import cv2

from itr_engine import Scene

from ..helpers import FC, SCENES, run


def test_perceive_json_is_the_design_format(tmp_path: Path) -> None:
    drawn = tmp_path / "drawn.png"
    code, out, _ = run("perceive", str(SCENES / "figure23.jpg"), "--json", "--draw", str(drawn))
    assert code == 0
    data = json.loads(out)
    assert set(data) == {"width", "height", "objects"}
    assert len(data["objects"]) == 6
    for obj in data["objects"]:  # alternatives only where perception is unsure (issue 16)
        keys = {"id", "shape", "color", "bbox", "centroid", "area", "alpha", "attributes"}
        assert set(obj) - {"alternatives"} == keys
        assert obj["attributes"] == {"shape": obj["shape"], "color": obj["color"]}
        if "alternatives" in obj:
            assert obj["color"] in obj["alternatives"]["color"] and sum(obj["alternatives"]["color"].values()) <= 1
    picture = cv2.imread(str(drawn))
    assert picture is not None and picture.shape == (480, 640, 3)
    _, out, _ = run("perceive", str(SCENES / "figure23.jpg"), "--json", "--contours")
    assert all(len(o["contour"]) >= 3 for o in json.loads(out)["objects"])


def test_perceive_table_and_backends() -> None:
    code, out, _ = run("perceive", str(SCENES / "figure23.jpg"), "--backend", "thesis")
    assert code == 0 and "(thesis)" in out
    code, out, _ = run("perceive", "--list")
    assert "blocks  (default)" in out and "thesis" in out
    code, _, err = run("perceive", str(SCENES / "figure23.jpg"), "--backend", "nope")
    assert code == 1 and "no such plug-in" in err


def test_chat_on_an_image_runs_perception() -> None:
    code, out, _ = run("chat", str(SCENES / "figure23.jpg"), "--dialog", "thesis", stdin="square\nred\nyes\n")
    assert code == 0
    assert "[identified, 2 questions]" in out


def test_scenes_writes_images_and_truth(tmp_path: Path) -> None:
    code, _, _ = run("scenes", str(tmp_path), "--count", "2", "--seed", "3", "--objects", "4")
    assert code == 0
    truth = json.loads((tmp_path / "scene_00003.json").read_text())
    assert len(truth["objects"]) == 4 and truth["image"] == "scene_00003.jpg"
    assert (tmp_path / "scene_00004.jpg").exists()
    code, _, err = run("scenes", str(tmp_path), "--size", "big")
    assert code == 1 and "WIDTHxHEIGHT" in err


def test_scenes_can_be_photo_like_and_say_their_light(tmp_path: Path) -> None:
    """``--photo`` draws what the bench's photo sets do, and says which light each scene has;
    perception names the tungsten scene's colours as its truth has them."""
    from itr_engine.perception.backends import perceive
    from itr_engine.perception.evaluate import match

    code, out, _ = run("scenes", str(tmp_path), "--count", "2", "--seed", "22", "--photo")
    assert code == 0 and "lit by tungsten 2700k" in out and "lit by daylight" in out
    truth = Scene.from_dict(json.loads((tmp_path / "scene_00022.json").read_text()))
    pairs = match(truth, perceive(tmp_path / "scene_00022.jpg"))
    assert len(pairs) == len(truth.objects) and all(t.color == f.color for t, f in pairs)


def test_bench_perception_small(tmp_path: Path) -> None:
    code, out, _ = run("bench", "perception", "--scenes", "2", "--json", "--draw", str(tmp_path / "fail"))
    assert code == 0
    report = json.loads(out)
    for set_name in ("apart", "touching"):
        row = report["sets"][set_name]["blocks"]
        assert 0 <= row["precision"] <= 1 and row["median_ms"] > 0
        assert "thesis" in report["sets"][set_name]
    code, out, _ = run("bench", "perception", "--scenes", "1", "--backend", "blocks",
                       "--photos", str(FC / "lego_labels.yaml"))
    assert code == 0 and "[apart]" in out and "[photos:" in out
    two = [str(FC / "lego_labels.yaml"), str(FC.parent / "photos2" / "dev.yaml")]
    code, out, _ = run("bench", "perception", "--scenes", "0", "--backend", "blocks", "--json",
                       "--photos", two[0], "--photos", two[1])
    report = json.loads(out)
    assert code == 0 and report["sets"] == {} and sorted(report["photos"]) == sorted(two)
    assert report["photos"][two[0]]["blocks"]["bricks"] == 15


def test_bench_perception_at_another_size() -> None:
    code, out, _ = run("bench", "perception", "--scenes", "1", "--backend", "blocks", "--size", "1280x720", "--json")
    assert code == 0 and json.loads(out)["size"] == [1280, 720]
    for bad in ("big", "4x4"):
        code, _, err = run("bench", "perception", "--scenes", "1", "--size", bad)
        assert code == 1 and "--size" in err and len(err.strip().splitlines()) == 1
