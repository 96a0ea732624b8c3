"""`itr workload`, `itr clutter`, `itr reproduce`, `itr bench clutter`."""

from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

from ..helpers import SCENES, run

FC = Path(__file__).resolve().parent.parent / "data" / "fc_reference"


def test_workload_json_on_a_scene_and_an_image() -> None:
    code, out, _ = run("workload", str(SCENES / "figure23.json"), "--json")
    assert code == 0
    data = json.loads(out)
    assert {"objects", "scene_clutter", "averaged_object_clutter"} <= set(data)
    assert {"V", "E", "C", "W", "category"} <= set(data["objects"][0])
    code, out, _ = run("workload", str(SCENES / "figure23.jpg"))
    assert code == 0 and "Not Cluttered" in out and "scene clutter" in out


def test_clutter_one_image_and_a_folder(tmp_path: Path) -> None:
    code, out, _ = run("clutter", str(FC / "640x480_rects3.png"), "--json")
    assert code == 0 and abs(json.loads(out)["feature_congestion"] - 2.014265) < 0.02
    folder = tmp_path / "imgs"
    folder.mkdir()
    shutil.copy(FC / "640x480_rects3.png", folder)
    shutil.copy(FC / "640x480_blank.png", folder)
    (folder / "broken.png").write_text("no")
    table = tmp_path / "out.csv"
    code, out, err = run("clutter", str(folder), "--csv", str(table), "--jobs", "2")
    assert code == 0 and "2 images measured, 1 unreadable" in out and "broken.png" in err
    with table.open() as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 3 and rows[0]["image"].endswith("640x480_blank.png")
    code, _, err = run("clutter", str(folder))
    assert code == 1 and "--csv" in err
    code, _, err = run("clutter", str(tmp_path / "nope.png"))
    assert code == 1 and "nope.png" in err and len(err.splitlines()) == 1


def test_reproduce_says_what_reproduces() -> None:
    code, out, _ = run("reproduce")
    assert code == 0
    assert "Table 12 (NOQ category k with W category k): REPRODUCED" in out
    assert "16.92 % (printed 16.92 %) REPRODUCED" in out
    assert "Table 14" in out and "NOT reproduced" in out
    code, out, _ = run("reproduce", "--json")
    assert json.loads(out)["table12"]["reproduced"] is True


def test_bench_clutter_small() -> None:
    code, out, _ = run("bench", "clutter", "--scenes", "1", "--json")
    assert code == 0
    report = json.loads(out)
    assert set(report["sizes"]) == {"640x480", "1280x720"}
    assert report["speedup_640x480_vs_recorded"] > 1
