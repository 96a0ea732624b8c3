"""The categories file and the thesis' calibration (Tables 7-9), through the API and the CLI."""

from __future__ import annotations

import io
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from itr_engine.cli.main import main
from itr_engine.errors import CategoriesError
from itr_engine.metrics import load_categories, read_categories, reproduce, scene_workload, thesis_categories
from itr_engine.metrics.calibration import calibrate, read_survey
from itr_engine.metrics.survey_tables import thesis_calibration, thesis_fc, thesis_ratings
from itr_engine.metrics.tables import tables
from itr_engine.scene import Scene

#: The cells of Table 8 that do not follow from the thesis' own method, and why (docs/calibration.md).
TABLE8_OFF = {(2, "low"): "image 99", (3, "low"): "image 87", (5, "low"): "image 92"}


def test_calibrating_table7_and_table9_gives_table8_or_the_reason_per_cell() -> None:
    cal = thesis_calibration()
    printed = thesis_categories().feature_congestion
    for level, (lo, hi) in printed.items():
        for end, p, ours in (("low", lo, cal.ranges[level][0]), ("high", hi, cal.ranges[level][1])):
            if (level, end) in TABLE8_OFF:
                assert ours != pytest.approx(p)
            else:
                assert ours == pytest.approx(p), (level, end)
    assert cal.chosen == {1: ["74", "77"], 2: ["76"], 3: ["78", "83"], 4: ["89", "90", "91"], 5: ["25", "98"]}
    t8 = reproduce()["table8"]
    reasons = {(r["level"], c["end"]): c["why_not"] for r in t8["levels"] for c in r["cells"] if not c["reproduced"]}
    assert set(reasons) == set(TABLE8_OFF)
    for cell, image in TABLE8_OFF.items():
        assert image in reasons[cell]
    assert "rounds to level 4, not 3" in reasons[(3, "low")]
    assert "every image of the level" in reasons[(2, "low")]


def test_table9_follows_from_table8_by_averaging_the_overlapping_levels() -> None:
    thesis = thesis_categories()
    for image, row in tables()["images"].items():
        assert thesis.fc_category(row["fc"]) == row["fc_category"], image
    # 74 lies in levels 1 and 2 (1.5 rounds up to 2), 76 in 2, 3 and 5 (3.33 -> 3): not a threshold
    assert thesis.fc_levels(1.5993) == [1, 2] and thesis.fc_category(1.7764) == 3
    assert thesis.fc_category(1.2) == 1 and thesis.fc_category(9.0) == 5  # outside every range: nearest
    t9 = reproduce()["table9"]
    assert t9["reproduced"] and t9["from_table8_matching"] == 27


def test_workload_levels_from_appendix_b_questions_are_reported_beside_table10() -> None:
    t10 = reproduce()["table10_from_questions"]
    uppers = [hi for _, hi in t10["ours"].values()]
    assert uppers == sorted(uppers) and uppers[-1] == float("inf")
    assert uppers[:4] != [hi for _, hi in t10["printed"].values()][:4] and "knee" in t10["why_not"]
    assert set(t10["percent_match"]) == {1, 2, 3, 4, 5}
    out = io.StringIO()
    assert main(["reproduce"], stdout=out) == 0
    text = out.getvalue()
    for words in ("Table 7 (means and deviations of the ratings, 108 cells): REPRODUCED",
                  "Table 8 (Feature Congestion ranges by least deviation): 7/10 cells NOT reproduced",
                  "Table 9 (each image one level): 27/27", "Table 10 from Appendix B's questions"):
        assert words in text


def test_table7_means_and_deviations_reproduce() -> None:
    t7 = reproduce()["table7"]
    assert t7["reproduced"] and t7["cells"] == 108
    ratings = thesis_ratings()
    assert ratings["40"].mean == 2.5 and ratings["40"].level == 3  # half up, as printed (round() gives 2)
    assert ratings["93"].sd == pytest.approx(1.732, abs=5e-4)


def _survey(tmp_path: Path) -> Path:
    path = tmp_path / "ratings.csv"
    lines = ["image,rater,rating,time,object,questions"]
    for image, r in tables()["images"].items():
        for rater in ("singular", "A", "B", "C"):
            lines.append(f"img{image}.jpg,{rater},{r[rater]},2026-01-01T00:00:00,,")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def test_cli_calibrate_writes_a_categories_file_itr_clutter_takes(tmp_path: Path) -> None:
    ratings = _survey(tmp_path)
    fc = tmp_path / "fc.csv"
    fc.write_text("image,feature_congestion\n" + "".join(f"photos/img{k}.jpg,{v}\n" for k, v in thesis_fc().items()),
                  encoding="utf-8")
    out, err = io.StringIO(), io.StringIO()
    cats = tmp_path / "mine.yaml"
    assert main(["calibrate", str(ratings), "--fc", str(fc), "--out", str(cats)], stdout=out, stderr=err) == 0
    text = out.getvalue()
    assert "Table 8" in text and "Table 9" in text and "1.7764 - 1.7764" in text
    mine = load_categories(cats)
    assert mine.feature_congestion[3] == (1.6567, 1.8403)
    assert mine.workload == thesis_categories().workload  # no questions: the thesis' workload levels
    assert (mine.fc_category(1.6), thesis_categories().fc_category(1.6)) == (1, 2)
    image = Path(__file__).resolve().parents[2] / "examples" / "scenes" / "figure23.jpg"
    out = io.StringIO()
    assert main(["clutter", str(image), "--categories", str(cats), "--json"], stdout=out, stderr=err) == 0
    import json

    result = json.loads(out.getvalue())
    assert result["category"]["by"] == str(cats)
    assert result["category"]["level"] == mine.fc_category(result["feature_congestion"])


def test_calibrated_workload_levels_from_questions() -> None:
    images, fc = thesis_ratings(), thesis_fc()
    from itr_engine.metrics.calibration import Agreement

    objects = {("25", i): Agreement((float(q),)) for i, q in enumerate([1, 2, 3, 4, 5, 6, 7, 8, 9, 50])}
    workloads = {("25", i): w for i, w in enumerate([1.0, 1.2, 2.0, 2.5, 3.0, 4.0, 9.0, 12.0, 30.0, 80.0])}
    cal = calibrate(images, fc, objects=objects, workloads=workloads)
    cats = cal.categories
    assert [cats.workload_category(w) for w in (1.1, 2.2, 3.5, 11.0, 40.0)] == [1, 2, 3, 4, 5]
    assert cats.category(2).sentence == "moderate: 3-4 questions with the survey's dialogues"
    assert cal.workload is not None and cal.workload.percent_match == {1: 100.0, 2: 100.0, 3: 100.0, 4: 100.0, 5: 100.0}
    read_categories(cats.to_yaml(), "again.yaml")  # what it writes reads back


@pytest.mark.parametrize(("text", "where", "says"), [
    ("format: itr-categories 1\nworkload:\n  1: [0, 2]\n  2: [2, 3]\n  3: [3, 1]\n  4: [4, 5]\n  5: [5, .inf]\n",
     ":5:", "runs backwards"),
    ("format: itr-categories 1\nfeature_congestion:\n  1: [1, 2]\n  2: [2, 3]\n", ":3:", "level 3, 4, 5 missing"),
    ("format: itr-categories 1\nlevels:\n" + "".join(
        f"  {k}: {{words: a, short: b, {'colour' if k == 3 else 'color'}: c}}\n" for k in range(1, 6)),
     ":5:", "unknown key 'colour'"),
    ("format: itr-categories 2\n", ":1:", "'format' must be"),
    ("format: itr-categories 1\nscene_clutter_upper: [1, 2, x, 4, 5]\n", ":2:", "must be a number"),
    ("format: itr-categories 1\nbogus: 1\n", ":2:", "unknown key 'bogus'"),
    ("format: [\n", ":2:", "not YAML"),
    ("format: itr-categories 1\nabout: !!python/name:os.system x\n", ":2:", "not a plain value"),
])
def test_a_bad_categories_file_says_file_and_line(tmp_path: Path, text: str, where: str, says: str) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(CategoriesError) as info:
        load_categories(path)
    assert f"bad.yaml{where}" in str(info.value) and says in str(info.value)
    err = io.StringIO()
    assert main(["clutter", str(tmp_path / "none.png"), "--categories", str(path)], stdout=io.StringIO(),
                stderr=err) == 1
    assert says in err.getvalue()


def test_a_bad_survey_row_names_its_line(tmp_path: Path) -> None:
    path = tmp_path / "r.csv"
    path.write_text("image,rater,rating,time\na.jpg,ann,3,t\nb.jpg,ann,7,t\n", encoding="utf-8")
    with pytest.raises(CategoriesError, match=r"r\.csv:3: rating must be 1-5, not 7"):
        read_survey(path)


def test_workload_takes_the_categories_given() -> None:
    scene = Scene.from_dict({"width": 100, "height": 100, "objects": [
        {"id": 0, "shape": "square", "color": "red", "bbox": [0, 0, 10, 10]},
        {"id": 1, "shape": "square", "color": "red", "bbox": [50, 50, 10, 10]}]})
    text = "format: itr-categories 1\nworkload:\n" + "".join(f"  {k}: [{k - 1}, {k}]\n" for k in range(1, 5)) + \
        "  5: [4, .inf]\n"
    mine = read_categories(text, "mine.yaml", base=thesis_categories())
    w = scene_workload(scene)["objects"][0]["W"]  # e^(1/(100 * 1/4)) = 1.04: the thesis' level 1
    assert scene_workload(scene)["objects"][0]["category"]["level"] == 1
    assert scene_workload(scene, categories=mine)["objects"][0]["category"]["level"] == mine.workload_category(w) == 2


_THESIS_TEXT = (Path(__file__).resolve().parents[2] / "itr_engine" / "data" / "categories.yaml").read_text("utf-8")


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, len(_THESIS_TEXT) - 1), st.integers(0, 30), st.text(max_size=10))
def test_a_corrupted_categories_file_is_refused_cleanly_or_read(at: int, cut: int, insert: str) -> None:
    """Any corruption of the thesis' file: a CategoriesError with its file, or a file that reads
    (and then every lookup works)."""
    text = _THESIS_TEXT[:at] + insert + _THESIS_TEXT[at + cut:]
    try:
        cats = read_categories(text, "fuzz.yaml", base=thesis_categories())
    except CategoriesError as exc:
        assert str(exc).startswith("fuzz.yaml")
        return
    for value in (0.0, 1.6, 2.0, 50.0):
        assert cats.fc_category(value) in (1, 2, 3, 4, 5)
        assert cats.workload_category(value) in (1, 2, 3, 4, 5)
        assert cats.noq_category(int(value)) in (1, 2, 3, 4, 5)


def test_a_value_beyond_every_range_is_the_lowest_or_highest_level_whatever_the_order() -> None:
    """A calibration from few ratings may put level 4's range below level 1's: a blank table (a
    value below every range) was then 'Very, Very Cluttered', the nearest range's level."""
    text = ("format: itr-categories 1\nfeature_congestion:\n  1: [1.7741, 1.80]\n  2: [1.81, 1.85]\n"
            "  3: [1.86, 1.90]\n  4: [1.7627, 2.1270]\n  5: [2.13, 2.20]\n")
    mine = read_categories(text, "few.yaml", base=thesis_categories())
    assert mine.fc_category(1.2483) == 1
    assert mine.fc_category(5.0) == 5
    assert thesis_categories().fc_category(1.0) == 1 and thesis_categories().fc_category(9.0) == 5
