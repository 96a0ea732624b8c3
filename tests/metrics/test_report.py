"""The flow's workload figures through one public call (what the TUI and `itr workload` show), a
typed report, and W written so that a person can read it."""

from __future__ import annotations

import dataclasses
import json
import sys

import pytest

from itr_engine import Engine, Scene
from itr_engine.flow.load import load_flow
from itr_engine.metrics import WorkloadReport, category, flow_workload, format_w, scene_workload

from ..helpers import SCENES


def test_format_w_stays_short_and_readable() -> None:
    assert [format_w(w) for w in (1.0, 1.2214, 9.996, 46.53, 99.96, 475.2, 999.4)] == \
        ["1.00", "1.22", "10.0", "46.5", "100", "475", "999"]
    assert [format_w(w) for w in (999.6, 100709.96, 31960138.0, sys.float_info.max)] == \
        ["1.0×10³", "1.0×10⁵", "3.2×10⁷", "1.8×10³⁰⁸"]
    assert all(len(format_w(10.0 ** k * 7.77)) <= 9 for k in range(0, 300))


def test_flow_workload_takes_an_engine_a_flow_or_a_name_and_gives_the_flows_figures() -> None:
    scene = Scene.load(SCENES / "kitchen_01.json")
    engine = Engine.from_yaml("kitchen")
    report = flow_workload(scene, engine)
    assert isinstance(report, WorkloadReport) and report == flow_workload(scene, engine.flow.spec)
    assert report == flow_workload(scene, "kitchen") == flow_workload(scene, load_flow("kitchen"))
    assert "category" in report.attributes and pytest.approx(100709.96, rel=1e-6) == report.by_id(0).W
    thesis = scene_workload(scene)  # shape and colour: every kitchen object alike
    assert {round(o["W"], 2) for o in thesis["objects"]} != {round(o.W, 2) for o in report.objects}
    data = json.loads(json.dumps(report.to_dict()))
    assert data["attributes"] == list(report.attributes) and data["objects"][0]["shared"]["category"] == 6
    assert data["objects"][0]["category"]["object_words"] == "very hard to single out"
    with pytest.raises(dataclasses.FrozenInstanceError):
        report.objects[0].W = 1.0  # type: ignore[misc]


def test_the_thesis_flow_gives_the_thesis_table() -> None:
    scene = Scene.load(SCENES / "figure26.json")
    assert flow_workload(scene, "thesis").to_dict() == scene_workload(scene)


def test_scene_workload_given_an_engine_says_which_call_takes_one() -> None:
    with pytest.raises(TypeError, match=r"flow_workload\(scene, engine\)"):
        scene_workload(Scene.load(SCENES / "figure6.json"), Engine.from_yaml("thesis"))  # type: ignore[arg-type]


def test_an_empty_scene_has_no_clutter_figures() -> None:
    report = flow_workload(Scene(width=10, height=10), "adaptive")
    assert report.objects == () and report.scene_clutter is None and "scene_clutter" not in report.to_dict()


def test_category_words_for_a_scene_and_for_an_object_in_each_locale() -> None:
    assert category(5).words == "Extremely Cluttered" and category(5).object_words == "very hard to single out"
    assert category(5, "fr").object_words == "très difficile à distinguer"
    assert category(1, "es").words == "Nada recargada" and category(1, "es").color == category(1).color
    assert category(3, "de").words == "Very Cluttered"  # a locale with no words: English
