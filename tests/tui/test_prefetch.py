"""The scene is read while the app starts (itr_tui/prefetch.py), and what it reads is what the app
would have read; a bad file is reported by the app as it always was."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from itr_engine import ImageError
from itr_engine.defaults import DEFAULT_PERCEPTION
from itr_tui import prefetch
from itr_tui.model import bundled_scene, load_source

from ..helpers import SCENES


@pytest.fixture(autouse=True)
def _collector_runs_after() -> Iterator[None]:
    """start_from_argv pauses the garbage collector until an app's first frame; a test here
    that starts no app resumes it as the app would."""
    yield
    prefetch.first_frame_shown()


def test_the_bundled_scene_is_read_ahead_and_taken_once() -> None:
    prefetch.start_from_argv([])
    started = prefetch.take(str(bundled_scene()), DEFAULT_PERCEPTION)
    assert started is not None
    picture, scene = started.result(timeout=30)
    direct_picture, direct = prefetch.read(str(bundled_scene()), DEFAULT_PERCEPTION)
    assert scene == direct and (picture.array == direct_picture.array).all()
    picture.release()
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
    from textual.widgets import RichLog

    from itr_tui import ItrApp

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


#: Run in a process of its own (no other thread: as ``itr tui`` starts, so the helper process
#: is forked): what the helper reads and draws is what this process would read and draw.
HELPER_CHECK = """
import os, sys
from itr_tui import prefetch
from itr_tui.picture import Marks, cells
from itr_tui.model import bundled_scene
from itr_engine.defaults import DEFAULT_PERCEPTION as B
assert prefetch._may_fork()
prefetch.start_from_argv([])
picture, scene = prefetch.take(str(bundled_scene()), B).result(timeout=60)
child = picture._helper
assert child is not None and "numpy" not in sys.modules  # nothing of numpy here yet
direct, direct_scene = prefetch.read(str(bundled_scene()), B)
assert scene == direct_scene
ids = tuple(scene.ids)
for marks in (Marks(ids), Marks(ids[:3], highlight=ids[1]), Marks((), found=ids[0])):
    for cols, rows in ((46, 20), (20, 5), (2, 1), (120, 40)):
        assert picture.cells(scene, marks, cols, rows) == cells(direct.array, scene, marks, cols, rows)
assert (picture.array == direct.array).all()
picture.release()
try:
    os.kill(child.pid, 0)
    raise AssertionError("the helper still runs")
except ProcessLookupError:
    pass  # ended and reaped
assert picture.cells(scene, Marks(ids), 46, 20) == cells(direct.array, scene, Marks(ids), 46, 20)
bad = sys.argv[1]
prefetch.start(bad, B)  # threads run now: a thread reads it
try:
    prefetch.take(bad, B).result(timeout=60)
    raise AssertionError("a bad image was read")
except Exception as exc:
    assert "bad.png" in str(exc), exc
print("ok")
"""


def test_as_itr_tui_starts_a_helper_process_reads_and_draws_what_the_app_would(tmp_path: Path) -> None:
    import subprocess
    import sys

    bad = tmp_path / "bad.png"
    bad.write_text("not a picture")
    done = subprocess.run([sys.executable, "-c", HELPER_CHECK, str(bad)], capture_output=True, text=True,
                          timeout=120, check=False)
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr[-3000:]


def test_a_helper_that_cannot_read_the_scene_leaves_the_error_to_the_app(tmp_path: Path) -> None:
    """Forked with a file it cannot read, the helper sends nothing and ends; the error is the
    one this process meets reading it itself."""
    import subprocess
    import sys

    bad = tmp_path / "bad.png"
    bad.write_text("not a picture")
    script = ("import sys\nfrom itr_tui import prefetch\nassert prefetch._may_fork()\n"
              "prefetch.start(sys.argv[1], 'blocks')\n"
              "try:\n    prefetch.take(sys.argv[1], 'blocks').result(timeout=60)\nexcept Exception as exc:\n"
              "    print(type(exc).__name__, exc)\n")
    done = subprocess.run([sys.executable, "-c", script, str(bad)], capture_output=True, text=True, timeout=120,
                          check=False)
    assert done.returncode == 0 and done.stdout.startswith("ImageError") and "bad.png" in done.stdout, (
        done.stdout, done.stderr[-2000:])


def test_a_helper_that_dies_is_done_without() -> None:
    """The helper ends while its picture is shown: the cells are drawn here from then on."""
    from itr_tui.picture import Marks, Picture, cells

    picture, scene = prefetch.read(str(bundled_scene()), DEFAULT_PERCEPTION)

    class Gone:
        closed = False

        def cells(self, marks: Marks, cols: int, rows: int) -> object:
            raise EOFError("the helper process ended")

        def close(self) -> None:
            self.closed = True

    gone = Gone()
    raw = Picture(raw=picture.array.tobytes(), shape=picture.shape, helper=gone)
    marks = Marks(tuple(scene.ids))
    assert raw.cells(scene, marks, 46, 20) == cells(picture.array, scene, marks, 46, 20)
    assert gone.closed and raw._helper is None  # (the real helper's end: checked in a process of its own)



def test_an_option_value_is_not_taken_for_the_source() -> None:
    prefetch.start_from_argv(["--dialog", "thesis", "--locale", "es"])  # "thesis" is no file to read
    assert list(prefetch._pending) == [(str(bundled_scene()), DEFAULT_PERCEPTION)]
    started = prefetch.take(str(bundled_scene()), DEFAULT_PERCEPTION)
    assert started is not None
    started.result(timeout=30).picture.release()


def test_the_collector_paused_as_itr_tui_starts_runs_again_after_the_first_frame() -> None:
    import gc

    assert gc.isenabled()
    try:
        prefetch.start_from_argv([])
        assert not gc.isenabled()  # while Textual and the engine are imported
        prefetch.first_frame_shown()
        assert gc.isenabled()
        prefetch.first_frame_shown()  # once only; and never enabling one a host disabled itself
        gc.disable()
        prefetch.first_frame_shown()
        assert not gc.isenabled()
    finally:
        gc.enable()
        started = prefetch.take(str(bundled_scene()), DEFAULT_PERCEPTION)
        if started is not None:
            started.result(timeout=30).picture.release()


def test_a_helper_cut_off_while_it_sends_is_let_go_and_the_scene_read_here() -> None:
    import os
    import struct
    import subprocess

    from itr_tui.prefetch import _Child

    for sent in (b"", struct.pack("<Q", 100) + b"only part of it", struct.pack("<Q", 5) + b"junk!"):
        stand_in = subprocess.Popen(["sleep", "30"])  # a process for the helper's pid
        req_r, req_w = os.pipe()
        rep_r, rep_w = os.pipe()
        os.write(rep_w, sent)
        os.close(rep_w)
        child = _Child(stand_in.pid, req_w, rep_r)
        assert child.receive() is None
        assert child._closed  # let go: its pipes closed, the process ended and reaped
        stand_in.wait(timeout=10)
        os.close(req_r)
