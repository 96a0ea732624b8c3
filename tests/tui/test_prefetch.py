"""The scene is read while the app starts (tui/prefetch.py), and what it reads is what the app
would have read; a bad file is reported by the app as it always was."""

from __future__ import annotations

from pathlib import Path

import pytest
from itr_tui import prefetch
from itr_tui.model import bundled_scene, load_source

from itr_engine import ImageError
from itr_engine.defaults import DEFAULT_PERCEPTION

from ..conftest import SCENES


def test_the_bundled_scene_is_read_ahead_and_taken_once() -> None:
    prefetch.start_from_argv([])
    started = prefetch.take(str(bundled_scene()), DEFAULT_PERCEPTION)
    assert started is not None
    image, scene = started.result(timeout=30)
    direct_image, direct = prefetch.read(str(bundled_scene()), DEFAULT_PERCEPTION)
    assert scene == direct and (image == direct_image).all()
    assert prefetch.take(str(bundled_scene()), DEFAULT_PERCEPTION) is None  # taken once


def test_nothing_is_read_ahead_for_a_camera_or_help() -> None:
    for argv in (["--camera", "0"], ["--help"], ["x.png", "-h"]):
        prefetch.start_from_argv(argv)
        assert prefetch._pending == {}


def test_an_error_read_ahead_reaches_the_app_as_its_own(tmp_path: Path) -> None:
    from itr_engine import Engine

    bad = tmp_path / "bad.png"
    bad.write_text("not a picture")
    prefetch.start_from_argv([str(bad), "--dialog", "thesis"])
    with pytest.raises(ImageError, match=r"bad\.png"):
        load_source(str(bad), Engine.from_yaml("thesis"))
    scene_file = str(SCENES / "figure6.json")
    prefetch.start_from_argv([scene_file])
    assert len(load_source(scene_file, Engine.from_yaml("thesis")).scene.objects) == 6


async def test_a_scene_read_ahead_is_in_the_first_frame() -> None:
    """When the reading started before Textual is done, the app shows it as it mounts: the first
    question is in the first frame, and no loading worker runs."""
    from itr_tui import ItrApp
    from textual.widgets import RichLog

    prefetch.start_from_argv([])
    started = prefetch.peek(str(bundled_scene()), DEFAULT_PERCEPTION)
    assert started is not None
    started.result(timeout=30)
    app = ItrApp(None, measure=False)
    async with app.run_test(size=(120, 36)):
        lines = [str(line.text) for line in app.query_one("#dialogue", RichLog).lines]
        assert any(line.startswith("robot: ") and line.endswith("?") for line in lines), lines
        assert not [w for w in app.workers if w.group == "load"]
    assert prefetch.take(str(bundled_scene()), DEFAULT_PERCEPTION) is None  # the app took it
