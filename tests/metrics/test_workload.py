"""The thesis' workload model: Equations 1-5, Tables 10-13, Appendix B, the worked examples."""

from __future__ import annotations

import math

import pytest

from itr_engine import Scene, SceneObject
from itr_engine.metrics import category, reproduce, scene_workload
from itr_engine.metrics.reproduction import exact_v
from itr_engine.metrics.tables import appendix_b, noq_category, upper_category, workload_category
from itr_engine.metrics.workload import clutter_of, ease, workload

from ..helpers import SCENES


@pytest.fixture(scope="module")
def report() -> dict:  # type: ignore[type-arg]
    return reproduce()


def test_table12_and_the_combined_figure(report: dict) -> None:  # type: ignore[type-arg]
    t12 = report["table12"]
    for k, printed in {1: 96.67, 2: 39.29, 3: 10.81, 4: 8.6, 5: 70.93}.items():
        assert abs(t12["percent_match"][k] - printed) < 0.01
    assert abs(t12["combined_3_4"]["percent_match"] - 16.92) < 0.01
    assert sum(t12["objects_per_noq_category"].values()) == 507


def test_all_507_w_values_reproduce_to_a_tenth_of_a_percent() -> None:
    rows = appendix_b()
    assert len(rows) == 507
    for r in rows:
        w = workload(clutter_of(ease(exact_v(r["V"]), r["alpha"])))
        assert abs(w - r["W"]) <= 1e-3 * r["W"], r


def test_worked_examples(report: dict) -> None:  # type: ignore[type-arg]
    names = [ex["name"] for ex in report["worked_examples"] if ex["reproduced"]]
    assert len(names) == 4
    red = report["worked_examples"][0]["recomputed"]
    assert red["C"] == pytest.approx(0.06) and red["W"] == pytest.approx(1.0618, abs=1e-4)
    hidden = report["worked_examples"][1]["recomputed"]
    assert hidden["C"] == pytest.approx(3.84) and hidden["W"] == pytest.approx(46.53, abs=0.01)


def test_table14_is_reported_as_not_reproducible(report: dict) -> None:  # type: ignore[type-arg]
    t14 = report["table14"]
    assert not t14["reproduced"]
    assert len(t14["images"]) == 27
    image85 = next(r for r in t14["images"] if r["image"] == 85)
    assert image85["averaged_object_clutter"] == pytest.approx(6.14, abs=0.01)  # above Table 13's 3.0672
    assert "does not follow" in t14["why_not"]


@pytest.mark.parametrize(("w", "cat"), [(1.0, 1), (1.6239, 1), (1.7, 2), (2.8292, 2), (3.0, 3), (5.8124, 3),
                                        (5.81244, 3), (6.9, 4), (20.0, 5), (math.inf, 5)])
def test_table10_categories_with_gaps(w: float, cat: int) -> None:
    assert workload_category(w) == cat


def test_table11_and_13() -> None:
    assert [noq_category(n) for n in (1, 2, 3, 4, 5, 6, 7, 8, 9, 12, 50)] == [1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 5]
    assert upper_category(0.08, "averaged_object_clutter_upper") == 1
    assert upper_category(0.02, "scene_clutter_upper") == 2
    assert upper_category(9.0, "scene_clutter_upper") == 5


def test_categories_mean_something_to_a_person() -> None:
    words = [category(k).words for k in range(1, 6)]
    assert words == ["Not Cluttered", "Moderately Cluttered", "Very Cluttered", "Very, Very Cluttered",
                     "Extremely Cluttered"]
    assert category(4).sentence == "hard: 7-8 questions with the thesis' method"
    colors = [category(k).color for k in range(1, 6)]
    assert len(set(colors)) == 5 and colors[0].startswith("#")


def test_figure23_red_square_from_a_scene() -> None:
    scene = Scene.load(SCENES / "figure23.json")
    report = scene_workload(scene)
    red_square = next(o for o in report["objects"] if (o["shape"], o["color"]) == ("square", "red"))
    assert (red_square["s"], red_square["h"]) == (2, 3)
    assert red_square["C"] == pytest.approx(0.06) and red_square["category"]["level"] == 1


def test_figure26_hidden_green_rectangle_from_a_scene() -> None:
    scene = Scene.load(SCENES / "figure26.json")
    report = scene_workload(scene)
    hidden = next(o for o in report["objects"] if o["alpha"] == 4)
    assert (hidden["shape"], hidden["color"], hidden["s"], hidden["h"]) == ("rectangle", "green", 6, 4)
    assert hidden["W"] == pytest.approx(46.53, abs=0.01)
    assert hidden["category"]["level"] == 5


def test_scene_clutter_is_equation_3() -> None:
    objs = [SceneObject(id=i, shape="circle", color="white", bbox=(10 * i, 0, 5, 5)) for i in range(4)]
    report = scene_workload(Scene(width=100, height=100, objects=objs))  # Image 74: four plates
    assert all(o["C"] == pytest.approx(0.16) for o in report["objects"])
    assert report["scene_clutter"]["value"] == pytest.approx(1 / (100 * 4 * (1 / 16)))


def test_unknown_shape_counts_every_object_as_alike() -> None:
    objs = [SceneObject(id=0, shape="unknown", color="red", bbox=(0, 0, 5, 5)),
            SceneObject(id=1, shape="square", color="blue", bbox=(10, 0, 5, 5))]
    report = scene_workload(Scene(width=100, height=100, objects=objs))
    assert report["objects"][0]["s"] == 2 and report["objects"][1]["s"] == 1
    assert scene_workload(Scene(width=10, height=10))["objects"] == []


def test_predicted_questions_end_on_a_flow_that_loops() -> None:
    """The menu flow offers "try again" after a failed search for ever: the simulated person
    gives up, and an object never found counts the flow's max_questions (it used to hang the TUI)."""
    from itr_engine import Engine
    from itr_engine.metrics import predict_questions

    engine = Engine.from_yaml("menu")
    scene = Scene.load(SCENES / "figure26.json")
    predicted = predict_questions(engine, scene)
    assert set(predicted) == set(scene.ids)
    assert all(0 < q <= engine.flow.spec.max_questions for q in predicted.values())
