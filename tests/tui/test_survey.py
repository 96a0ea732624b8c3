"""``itr survey`` driven by Textual's Pilot, as a person would: rate, go back, skip, quit, resume;
find objects by dialogue and record the questions; ``itr calibrate`` on what it wrote."""

from __future__ import annotations

import csv
import io
import shutil
from pathlib import Path

import pytest
from textual.widgets import Input, Static

from itr_engine import ItrError
from itr_engine.cli.main import main
from itr_engine.metrics import load_categories
from itr_engine.metrics.survey_file import SurveyFile
from itr_engine.simulate import truthful_answer
from itr_tui.survey import SurveyApp, survey_images

from ..helpers import SCENES

NAMES = ("blocks_01.jpg", "blocks_02.jpg", "figure23.jpg")


@pytest.fixture
def images(tmp_path: Path) -> Path:
    folder = tmp_path / "scenes"
    folder.mkdir()
    for name in NAMES:
        shutil.copy(SCENES / name, folder / name)
    (folder / "notes.txt").write_text("not an image", encoding="utf-8")
    return folder


def _progress(app: SurveyApp) -> str:
    return str(app.query_one("#progress", Static).render())


def _rows(path: Path) -> list[dict[str, str]]:
    return list(csv.DictReader(path.read_text("utf-8").splitlines()))


async def _settle(pilot) -> None:  # type: ignore[no-untyped-def]
    await pilot.pause()
    await pilot.app.workers.wait_for_complete()
    await pilot.pause()


async def test_rate_back_skip_quit_and_resume(images: Path, tmp_path: Path) -> None:
    out = tmp_path / "ratings.csv"
    app = SurveyApp(survey_images([str(images)]), SurveyFile(out, "ann"))
    async with app.run_test(size=(100, 32)) as pilot:
        await _settle(pilot)
        assert _progress(app).startswith("1 of 3: blocks_01.jpg")
        assert app.query_one("#scene").picture is not None  # the picture is drawn
        await pilot.press("2")
        await _settle(pilot)
        assert _progress(app).startswith("2 of 3: blocks_02.jpg")
        await pilot.press("b")
        await _settle(pilot)
        assert "(you said 2 Moderately Cluttered)" in _progress(app)
        await pilot.click("#rate-3")  # the button, with Table 6's words
        await _settle(pilot)
        assert _progress(app).startswith("2 of 3")
        await pilot.press("9", "x", "s")  # not ratings; s skips
        await _settle(pilot)
        assert _progress(app).startswith("3 of 3: figure23.jpg")
        await pilot.press("q")
    assert [(r["image"], r["rater"], r["rating"]) for r in _rows(out)] == [
        ("blocks_01.jpg", "ann", "2"), ("blocks_01.jpg", "ann", "3")]
    again = SurveyApp(survey_images([str(images)]), SurveyFile(out, "ann"))
    async with again.run_test(size=(100, 32)) as pilot:
        await _settle(pilot)
        assert _progress(again).startswith("2 of 3: blocks_02.jpg")  # the first not rated
        await pilot.press("4", "5")
        await _settle(pilot)
        assert _progress(again).startswith("Done: 3 of 3 scenes rated")
        await pilot.press("1")  # nothing left to rate: nothing written
        await pilot.press("q")
    assert [r["rating"] for r in _rows(out)] == ["2", "3", "4", "5"]
    assert SurveyFile(out, "ann").ratings == {"blocks_01.jpg": 3, "blocks_02.jpg": 4, "figure23.jpg": 5}
    assert SurveyFile(out, "bob").ratings == {}


async def test_questions_finds_objects_and_records_how_many_questions(images: Path, tmp_path: Path) -> None:
    out = tmp_path / "ratings.csv"
    app = SurveyApp(survey_images([str(images / "figure23.jpg")]), SurveyFile(out, "ann"), questions=True,
                    dialog="thesis")
    async with app.run_test(size=(100, 36)) as pilot:
        await _settle(pilot)
        await pilot.press("1")
        await _settle(pilot)
        assert app.screen.has_class("asking")
        box = app.query_one("#say", Input)
        for text in ("0", "nine"):  # not an object's number: asked again
            box.value = text
            await pilot.press("enter")
        assert app.session is None
        box.value = "1"
        await pilot.press("enter")
        await _settle(pilot)
        assert app.session is not None and app.scene is not None
        target = app.scene.objects[0]
        session = app.session
        while not session.finished:
            box.value = truthful_answer(session.prompt, target, app.scene)
            await pilot.press("enter")
            await pilot.pause()
        asked = session.result.questions if session.result else -1
        box.value = "2"  # another object, given up on: not recorded
        await pilot.press("enter")
        await _settle(pilot)
        box.value = "quit"
        await pilot.press("enter")
        await _settle(pilot)
        assert app.session is None
        box.value = ""
        await pilot.press("enter")  # the next scene: there is none
        await _settle(pilot)
        assert _progress(app).startswith("Done: 1 of 1")
        await pilot.press("q")
    rows = _rows(out)
    assert len(rows) == 2 and rows[0]["rating"] == "1"
    assert (rows[1]["image"], rows[1]["object"], rows[1]["questions"]) == ("figure23.jpg", str(target.id), str(asked))
    assert asked >= 1
    # calibrated from it: the workload levels too (the scenes' objects' W from --images)
    err = io.StringIO()
    cats = tmp_path / "mine.yaml"
    assert main(["calibrate", str(out), "--images", str(images), "--dialog", "thesis", "--out", str(cats)],
                stdout=io.StringIO(), stderr=err) == 0, err.getvalue()
    assert load_categories(cats).questions_by == "the survey's dialogues"


async def test_a_scene_that_cannot_be_read_cannot_be_rated_and_is_skipped(images: Path, tmp_path: Path) -> None:
    (images / "a_broken.jpg").write_bytes(b"not a jpeg at all")
    out = tmp_path / "ratings.csv"
    app = SurveyApp(survey_images([str(images)]), SurveyFile(out, "ann"))  # broken.jpg comes first, by name
    async with app.run_test(size=(100, 32)) as pilot:
        await _settle(pilot)
        assert "a_broken.jpg cannot be shown: s skips it" in _progress(app)
        assert not app.query_one("#scene").display
        await pilot.press("3")  # nothing to rate: not written
        await _settle(pilot)
        assert not out.exists() and "a_broken.jpg" in _progress(app)
        await pilot.press("s")
        await _settle(pilot)
        assert _progress(app).startswith("2 of 4: blocks_01.jpg") and app.query_one("#scene").display
        await pilot.press("3", "q")
    assert [r["image"] for r in _rows(out)] == ["blocks_01.jpg"]


def test_a_survey_needs_images_and_a_survey_file(tmp_path: Path) -> None:
    with pytest.raises(ItrError, match="no such image or folder"):
        survey_images([str(tmp_path / "nothing")])
    with pytest.raises(ItrError, match="no images in"):
        survey_images([str(tmp_path)])
    other = tmp_path / "other.csv"
    other.write_text("a,b\n1,2\n", encoding="utf-8")
    with pytest.raises(ItrError, match="not a survey file"):
        SurveyFile(other, "ann")
    with pytest.raises(ItrError, match="without commas"):
        SurveyFile(tmp_path / "new.csv", "ann, bob")
