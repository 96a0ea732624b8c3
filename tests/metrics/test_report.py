"""The flow's workload figures through one public call (what the TUI and `itr workload` show), a
typed report, and W written so that a person can read it."""

from __future__ import annotations

import dataclasses
import json
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any, cast

import pytest

from itr_engine import Engine, ItrError, Scene
from itr_engine.errors import LocaleError
from itr_engine.flow.load import load_flow
from itr_engine.metrics import (
    Category,
    WorkloadReport,
    category,
    flow_workload,
    format_w,
    load_categories,
    scene_workload,
    thesis_categories,
)

from ..helpers import ROOT, SCENES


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
    with pytest.raises(LocaleError, match=r"no words for locale 'de' \(locales with words: en, es, fr"):
        category(3, "de")  # a locale with no words: refused, never English


# -- the report read back from its JSON (the remote app decodes the server's) ------------------------
STRICT = ROOT / "tests" / "conversations" / "flows" / "strict_categories.yaml"


@pytest.mark.parametrize(("scene", "flow", "categories"), [
    ("figure26.json", "thesis", None), ("kitchen_01.json", "kitchen", None), ("kitchen_table.json", "adaptive", STRICT),
])
def test_a_report_comes_back_from_its_json_as_it_was(scene: str, flow: str, categories: Path | None) -> None:
    engine = Engine.from_yaml(flow, categories=categories)
    report = flow_workload(Scene.load(SCENES / scene), engine)
    data = json.loads(json.dumps(report.to_dict()))
    back = WorkloadReport.from_dict(data)
    assert back == report and back.to_dict() == data
    assert json.dumps(back.to_dict()) == json.dumps(report.to_dict())  # byte for byte
    empty = flow_workload(Scene(width=10, height=10), engine)
    assert WorkloadReport.from_dict(json.loads(json.dumps(empty.to_dict()))) == empty


def test_a_category_comes_back_from_its_json_in_any_locale() -> None:
    for cats in (thesis_categories(), load_categories(STRICT)):
        for level in (1, 2, 3, 4, 5):
            for locale in (None, "fr", "es"):
                cat = cats.category(level, locale)
                assert Category.from_dict(json.loads(json.dumps(cat.to_dict()))) == cat


def test_a_category_in_a_locale_keeps_its_files_level_colour_and_questions() -> None:
    strict = load_categories(STRICT)
    for cats in (thesis_categories(), strict):
        for level in (1, 2, 3, 4, 5):
            for locale in (None, "en", "fr", "es"):
                assert cats.category(level).localized(locale) == cats.category(level, locale)
    fr = strict.category(5).localized("fr")
    assert fr.object_words == "très difficile à distinguer" and fr.color == strict.category(5).color
    assert fr.questions == strict.category(5).questions and "a survey's dialogues" in fr.sentence


def _report() -> dict[str, Any]:
    report = flow_workload(Scene.load(SCENES / "kitchen_01.json"), "kitchen")
    return cast(dict[str, Any], json.loads(json.dumps(report.to_dict())))


@pytest.mark.parametrize(("change", "said"), [
    (lambda d: d.pop("attributes"), "a workload report: is missing attributes"),
    (lambda d: d.update(objects={}), "a workload report: objects must be a list, not dict"),
    (lambda d: d["objects"].__setitem__(1, 7), r"objects\[1\]: must be a JSON object, not int"),
    (lambda d: d["objects"][0]["category"].update(level=7), r"objects\[0\].category: level must be a whole number "
                                                           "from 1 to 5, not '7'"),
    (lambda d: d["objects"][0]["category"].update(level=True), r"objects\[0\].category: level must be a whole"),
    (lambda d: d["objects"][0].update(W="big"), r"objects\[0\]: W must be a finite number, not 'big'"),
    (lambda d: d["objects"][0].update(W=float("inf")), r"objects\[0\]: W must be a finite number, not 'inf'"),
    (lambda d: d["objects"][0].update(V=float("-inf")), r"objects\[0\]: V must be a finite number, not '-inf'"),
    (lambda d: d["objects"][2].update(C=float("nan")), r"objects\[2\]: C must be a finite number, not 'nan'"),
    (lambda d: d["objects"][0].update(E=None), r"objects\[0\]: E must be a finite number, not 'None'"),
    (lambda d: d["scene_clutter"].update(value=float("inf")), "scene_clutter: value must be a finite number"),
    (lambda d: d["averaged_object_clutter"].update(value=float("nan")),
     "averaged_object_clutter: value must be a finite number"),
    (lambda d: d["objects"][0]["shared"].pop("category"), r"objects\[0\].shared: is missing category"),
    (lambda d: d["objects"][0]["shared"].update(weight=2), r"objects\[0\].shared: names \['category', 'color', "
                                                           r"'material', 'size', 'weight'\], not the report's"),
    (lambda d: d["objects"][0].update(h=99), r"objects\[0\]: s and h \(1, 99\) disagree with shared"),
    (lambda d: d["objects"][1].update(id=d["objects"][0]["id"]), "an object id is given twice"),
    (lambda d: d.pop("scene_clutter"), "a workload report: is missing scene_clutter"),
    (lambda d: d["scene_clutter"]["category"].update(sentence="hard"), r"scene_clutter.category: sentence is not "
                                                                       "'SHORT: N questions with METHOD'"),
    (lambda d: d["averaged_object_clutter"]["category"].update(object_words="hard"),
     "averaged_object_clutter.category: object_words does not end with what a level says of an object"),
])
def test_a_report_that_is_not_one_is_refused_saying_where(change: Callable[[dict[str, Any]], object],
                                                           said: str) -> None:
    data = _report()
    change(data)
    with pytest.raises(ItrError, match=said):
        WorkloadReport.from_dict(data)
    with pytest.raises(ItrError, match="a workload report: must be a JSON object, not list"):
        WorkloadReport.from_dict([])


def test_keys_a_report_does_not_know_are_left_out_at_any_depth() -> None:
    """As docs/api.md says: ``itr workload --json``'s ``predicted_questions`` and what a newer
    server adds are read past, and ``to_dict()`` gives the report without them."""
    data = _report()
    report = WorkloadReport.from_dict(data)
    for i, o in enumerate(data["objects"]):
        o["predicted_questions"] = i
    data["scene_clutter"]["newer"] = data["newest"] = {"x": float("nan")}
    assert WorkloadReport.from_dict(data) == report and "newest" not in report.to_dict()


def test_by_id_of_an_object_the_report_has_not_names_it() -> None:
    report = WorkloadReport.from_dict(_report())
    assert report.by_id(report.objects[-1].id) is report.objects[-1]
    with pytest.raises(KeyError, match="no object 99 in the workload report"):
        report.by_id(99)
