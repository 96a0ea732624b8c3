"""``itr tui --connect``: the app as the screen of a running robot, on real ``itr serve --tcp``
processes (itr_tui/remote.py, itr_tui/remote_app.py), driven with Pilot as a person would."""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from textual.coordinate import Coordinate
from textual.widgets import DataTable, Input, RichLog, Static

from itr_engine import ItrError
from itr_tui.launch import main as tui_main
from itr_tui.model import Loaded
from itr_tui.picture import Picture
from itr_tui.remote import ATTACH, Link, Remote, parse_url
from itr_tui.remote_app import RemoteApp

from ..helpers import BUNDLED, SCENES, Robot


async def _until(pilot, what: Callable[[], bool], seconds: float = 30.0) -> None:  # type: ignore[no-untyped-def]
    """Let the app run until ``what`` holds (the server answers in worker threads)."""
    for _ in range(int(seconds / 0.05)):
        if what():
            return
        await pilot.pause(0.05)
    raise AssertionError(f"the app did not get there in time; its dialogue:\n{_log(pilot.app)}")


def _log(app: RemoteApp) -> str:
    return "\n".join(str(line.text) for line in app.query_one("#dialogue", RichLog).lines)


async def _say(pilot, app: RemoteApp, text: str) -> None:  # type: ignore[no-untyped-def]
    turn = app.remote.session.turn if app.remote.session else 0
    box = app.query_one("#answer", Input)
    box.focus()
    box.value = text
    await pilot.press("enter")
    await _until(pilot, lambda: app.remote.session is not None and app.remote.session.turn > turn)
    await pilot.pause()


def _app(robot: Robot, source: str | None = None, attach: str | None = None) -> RemoteApp:
    remote = Remote(Link(robot.url), attach=attach)
    return RemoteApp(ATTACH if attach else source, remote, measure=False)


def _stored(robot: Robot, sid: str) -> dict:  # type: ignore[type-arg]
    with robot.client() as client:
        return client.request("view", session=sid, frame=False)


async def test_a_dialogue_started_from_here_plays_to_the_end_on_the_server(robot: Robot) -> None:
    app = _app(robot, str(BUNDLED))
    async with app.run_test(size=(120, 36)) as pilot:
        await _until(pilot, lambda: app.session is not None)
        assert "What colour is it?" in _log(app)
        assert app.loaded is not None and len(app.loaded.scene.objects) == 11
        assert app.query_one("#candidates").row_count == 11  # type: ignore[attr-defined]
        for text in ("gren", "2", "yes"):
            await _say(pilot, app, text)
        assert "Found it: the green rectangle at top right" in _log(app)
        sid = app.remote.session.sid  # type: ignore[union-attr]
        assert app.session is not None and app.session.finished
    view = _stored(robot, sid)  # the server's record is the dialogue the screen showed
    assert view["finished"] and view["result"]["outcome"] == "identified" and view["turn"] == 3


async def test_attaching_shows_the_dialogue_so_far_and_what_another_client_answers(robot: Robot) -> None:
    with robot.client() as other:
        started = other.request("start", image_data=_b64(BUNDLED))
        sid = started["session"]
        other.request("answer", session=sid, text="green", turn=1)
        app = _app(robot, attach="newest")
        async with app.run_test(size=(120, 36)) as pilot:
            await _until(pilot, lambda: app.session is not None)
            log = _log(app)
            assert "What colour is it?" in log and "other: green" in log and "Which one is it?" in log
            assert app.remote.session is not None and app.remote.session.sid == sid
            assert app.query_one("#candidates").row_count == 4  # type: ignore[attr-defined]
            other.request("answer", session=sid, text="2", turn=2)  # the robot's own screen answers
            await _until(pilot, lambda: "Is this it" in _log(app))  # seen by polling
            assert "other: 2" in _log(app)
            await _say(pilot, app, "yes")
            assert "Found it" in _log(app)
            assert _log(app).count("Is this it") == 1  # each line once
        assert other.request("view", session=sid, frame=False)["result"]["outcome"] == "identified"


async def test_an_answer_another_screen_gave_first_is_not_applied_twice(robot: Robot) -> None:
    with robot.client() as other:
        sid = other.request("start", image_data=_b64(BUNDLED))["session"]
        app = _app(robot, attach=sid)
        async with app.run_test(size=(120, 36)) as pilot:
            await _until(pilot, lambda: app.session is not None)
            app._polling = True  # (as if its next look were still to come)
            other.request("answer", session=sid, text="green", turn=1)  # before this screen has seen it
            session = app.remote.session
            assert session is not None and session.turn == 0
            await _say(pilot, app, "blue")  # sent as turn 1: refused, theirs stands
            await _until(pilot, lambda: "answered first" in _log(app), 10)
            assert "other: green" in _log(app)
        assert other.request("view", session=sid, frame=False)["turn"] == 1


async def test_the_server_killed_mid_dialogue_comes_back_and_the_dialogue_ends_identified(robot: Robot) -> None:
    app = _app(robot, str(BUNDLED))
    async with app.run_test(size=(120, 36)) as pilot:
        await _until(pilot, lambda: app.session is not None)
        await _say(pilot, app, "gren")
        robot.kill()
        box = app.query_one("#answer", Input)
        box.value = "2"
        await pilot.press("enter")  # typed while the server is gone: kept, and sent when it is back
        link = app.query_one("#link", Static)
        await _until(pilot, lambda: bool(link.display))
        assert "Lost the robot's server" in str(link.render())
        assert "What colour is it?" in _log(app) and "you:   2" in _log(app)  # the screen is kept
        box.value = "yes"
        await pilot.press("enter")  # a second answer waits for the first: not taken for the same turn
        assert "you:   yes" not in _log(app) and app.remote.session is not None
        assert app.remote.session.pending == (2, "2")
        robot.start()  # the same port, the same SQLite store
        await _until(pilot, lambda: "Is this it" in _log(app))
        assert not link.display
        await _say(pilot, app, "yes")
        assert "Found it: the green rectangle at top right" in _log(app)
        sid = app.remote.session.sid  # type: ignore[union-attr]
    view = _stored(robot, sid)
    assert view["result"]["outcome"] == "identified" and view["turn"] == 3


async def test_the_servers_token_is_given_and_a_wrong_one_is_said_not_retried(tmp_path: Path) -> None:
    token = tmp_path / "token"
    token.write_text("robot-secret\n")
    robot = Robot(tmp_path / "sessions.db", "--token-file", str(token)).start()
    try:
        for given, works in (("robot-secret", True), ("guess", False)):
            app = RemoteApp(str(BUNDLED), Remote(Link(robot.url, given)), measure=False)
            async with app.run_test(size=(120, 36)) as pilot:
                indicator = app.query_one("#indicator", Static)
                await _until(pilot, lambda a=app, i=indicator: a.session is not None  # type: ignore[misc]
                             or "No session" in str(i.render()))
                assert (app.session is not None) == works
                if not works:  # said for the person, without "o to open another image"
                    said = str(indicator.render()) + _log(app).replace("\n", " ")
                    assert "the robot's server refused the token: give --token-file or ITR_TOKEN" in said
                    assert "unauthorized" not in said and "open another" not in said
                    assert not app.query_one("#link").display
    finally:
        robot.stop()


async def test_a_session_the_robot_closes_is_said_once_and_no_longer_polled(robot: Robot) -> None:
    with robot.client() as other:
        sid = other.request("start", image_data=_b64(BUNDLED))["session"]
        app = _app(robot, attach=sid)
        async with app.run_test(size=(120, 36)) as pilot:
            await _until(pilot, lambda: app.session is not None)
            other.request("close", session=sid)
            await _until(pilot, lambda: sid in app._gone)
            await _until(pilot, lambda: not app._polling)
            app._poll()  # the timer's next tick: no request is made
            assert not app._polling
            said = [n.message for n in app._notifications]
            assert sum("unknown_session" in m for m in said) == 1, said
            assert "What colour is it?" in _log(app)  # the screen is kept


@pytest.mark.parametrize("slow", [0.0, 2.5], ids=["load", "slow load"])
async def test_newest_waits_for_the_robots_dialogue_and_follows_it_to_the_next(robot: Robot, slow: float) -> None:
    """A slow load (a loaded machine) spans polls; each must not follow the robot a second time
    (the second load started the screen again, without the last dialogue's note)."""
    app = _app(robot, attach="newest")
    load = app.remote.load

    def slow_load(source: str | int) -> Any:
        if app.session is not None:  # (the first attach is not slowed: the robot starts no dialogue yet)
            time.sleep(slow)
        return load(source)

    app.remote.load = slow_load  # type: ignore[method-assign]
    async with app.run_test(size=(120, 36)) as pilot:
        link = app.query_one("#link", Static)
        await _until(pilot, lambda: bool(link.display))
        assert "waiting for the robot to start one" in str(link.render()) and app.session is None
        with robot.client() as other:
            first = other.request("start", image_data=_b64(BUNDLED))["session"]
            await _until(pilot, lambda: app.session is not None)
            assert not link.display and app.remote.session is not None and app.remote.session.sid == first
            for turn, text in enumerate(("green", "2", "yes"), start=1):  # the robot's own screen plays it
                other.request("answer", session=first, text=text, turn=turn)
            await _until(pilot, lambda: "Found it" in _log(app))
            second = other.request("start", scene=json.loads((SCENES / "figure6.json").read_text()))["session"]
            await _until(pilot, lambda: app.remote.session is not None and app.remote.session.sid == second)
            await _until(pilot, lambda: app.session is not None and app.loaded is not None
                         and len(app.loaded.scene.objects) == 6)
            # a new dialogue, the last one's end kept in one line, and the box asks for an answer again
            said = _log(app).split("\n")
            assert said[0].startswith("note:  The robot's last dialogue ended: Found it") and len(said) >= 2
            assert "Found it" not in " ".join(said[1:]) and "type r to start again" not in _log(app)
            assert app.query_one("#answer", Input).placeholder == app.labels["answer"]


async def test_a_session_in_french_is_shown_in_french(robot: Robot) -> None:
    with robot.client() as other:
        sid = other.request("start", image_data=_b64(BUNDLED), locale="fr")["session"]
        app = _app(robot, attach=sid)
        async with app.run_test(size=(120, 36)) as pilot:
            await _until(pilot, lambda: app.session is not None)
            table = app.query_one("#candidates", DataTable)
            cells = " ".join(str(table.get_cell_at(Coordinate(r, 1))) for r in range(table.row_count))
            assert "vert" in cells and "green" not in cells
            assert "De quelle couleur est-il" in _log(app)


async def test_another_file_starts_another_session_and_r_starts_it_again(robot: Robot) -> None:
    app = _app(robot, attach="newest")
    with robot.client() as other:
        robots = other.request("start", image_data=_b64(BUNDLED))["session"]
        async with app.run_test(size=(120, 36)) as pilot:
            await _until(pilot, lambda: app.session is not None)
            await pilot.press("ctrl+r")  # the robot's dialogue: not this screen's to start again
            await _until(pilot, lambda: any("the robot's" in n.message for n in app._notifications))
            app.load(str(SCENES / "figure6.json"))  # as the open screen does with a file chosen
            await _until(pilot, lambda: app.remote.session is not None and app.remote.session.sid != robots)
            mine = app.remote.session.sid
            await _until(pilot, lambda: app.loaded is not None and len(app.loaded.scene.objects) == 6)
            await pilot.press("ctrl+r")
            await _until(pilot, lambda: app.remote.session is not None and app.remote.session.sid != mine)
        listed = {s["session"] for s in other.request("sessions")["sessions"]}
        assert {robots, mine, app.remote.session.sid} <= listed  # each on the server; none closed


def test_urls_and_options_are_checked_before_anything_is_sent(capsys: pytest.CaptureFixture[str]) -> None:
    assert parse_url("tcp://127.0.0.1:8765") == ("tcp", "127.0.0.1", 8765)
    assert parse_url("unix:/run/itr.sock") == ("unix", "/run/itr.sock", 0)
    for bad in ("127.0.0.1:8765", "tcp://host", "tcp://host:99999", "unix:", "http://x:1"):
        with pytest.raises(ItrError, match=r"tcp://HOST:PORT|unix:PATH"):
            parse_url(bad)
    with pytest.raises(SystemExit):
        tui_main(["--connect", "tcp://127.0.0.1:1", "--session", "newest", str(BUNDLED)])
    assert "not both" in capsys.readouterr().err
    assert tui_main(["--connect", "nowhere"]) == 1
    assert "give tcp://HOST:PORT or unix:PATH" in capsys.readouterr().err


def _b64(path: Path) -> str:
    import base64

    return base64.b64encode(path.read_bytes()).decode("ascii")


def test_nothing_is_read_ahead_here_for_a_scene_that_is_the_servers() -> None:
    from itr_tui import prefetch

    try:
        prefetch.start_from_argv(["--connect", "tcp://127.0.0.1:1", str(BUNDLED)])
        assert prefetch.peek(str(BUNDLED), "blocks") is None
    finally:
        prefetch.first_frame_shown()  # (the collector, paused by start_from_argv, runs again)


async def test_over_a_unix_socket(tmp_path: Path) -> None:
    import subprocess

    from ..helpers import SERVE

    socket = tmp_path / "itr.sock"
    proc = subprocess.Popen([*SERVE, "--unix", str(socket), "--store", str(tmp_path / "s.db")],
                            stderr=subprocess.PIPE, text=True)
    try:
        assert proc.stderr is not None and "listening on" in proc.stderr.readline()
        app = RemoteApp(str(BUNDLED), Remote(Link(f"unix:{socket}")), measure=False)
        async with app.run_test(size=(120, 36)) as pilot:
            await _until(pilot, lambda: app.session is not None)
            await _say(pilot, app, "gren")
            assert "Which one is it?" in _log(app)
    finally:
        proc.terminate()
        proc.wait(timeout=60)
        assert proc.stderr is not None
        proc.stderr.close()


@pytest.mark.parametrize("size", [(1, 1), (8, 100000)], ids=["1x1", "8x100000"])
async def test_a_session_of_a_tiny_scene_is_shown_and_answered(robot: Robot, size: tuple[int, int]) -> None:
    scene = json.loads((SCENES / "figure6.json").read_text())
    scene["width"], scene["height"] = size  # the objects' boxes as they are: outside such a scene
    with robot.client() as other:
        sid = other.request("start", scene=scene)["session"]
    app = _app(robot, attach=sid)
    async with app.run_test(size=(120, 36)) as pilot:
        await _until(pilot, lambda: app.session is not None
                     or "No scene" in str(app.query_one("#indicator", Static).render()))
        assert app.session is not None, _log(app)
        assert "could not read" not in _log(app)
        link = app.query_one("#link", Static)  # the note: the picture is left out or blank
        assert link.display and "No picture" in str(link.render())
        question = app.session.prompt.text
        await _say(pilot, app, "red")
        await _until(pilot, lambda: app.session is not None and app.session.prompt.text != question)
    assert _stored(robot, sid)["turn"] == 1


def test_the_servers_workload_report_is_decoded_not_worked_out_again(robot: Robot) -> None:
    """The figures shown are the server's (its categories, not this machine's): a level and colour
    the server sends are the ones the list shows; a report that is not one is refused, said."""
    from itr_engine import Scene
    from itr_engine.metrics import WorkloadReport
    from itr_tui.model import rows_for
    from itr_tui.remote import _workload

    with robot.client() as other:
        sid = other.request("start", scene=Scene.load(SCENES / "figure6.json").to_dict())["session"]
        view = other.request("view", session=sid, frame=False)
    scene = Scene.from_dict(view["scene"])
    assert _workload(view, scene) == WorkloadReport.from_dict(view["workload"])
    sent = view["workload"]["objects"][0]
    sent["category"] = {**sent["category"], "level": 5, "color": "#123456"}  # a calibrated server's, say
    report = _workload(view, scene)
    assert report.by_id(sent["id"]).category.color == "#123456"
    loaded = Loaded("server", Picture(np.zeros((8, 8, 3), np.uint8)), scene, report)
    row = rows_for(loaded, [sent["id"]], "fr")[0]
    assert (row.level, row.color, row.words) == (5, "#123456", "très difficile")
    del view["workload"]["objects"][0]
    with pytest.raises(ItrError, match="not of the objects of its scene"):
        _workload(view, scene)
    view["workload"] = {"objects": "none"}
    with pytest.raises(ItrError, match="the server's workload report: is missing attributes"):
        _workload(view, scene)
