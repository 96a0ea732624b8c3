"""The ops of a remote front end (``view``, ``sessions``; serve/views.py), in-process and
through a real ``itr serve --tcp`` killed and started again on its SQLite store."""

from __future__ import annotations

import base64
import json
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pytest

from itr_engine.serve.server import Server
from itr_engine.serve.store import MemoryStore, SQLiteStore
from itr_engine.serve.views import FRAME_SIZE, MAX_FRAME, MAX_LISTED, frame_record

from ..helpers import ROOT, SCENES, TcpServer

FIGURE26 = ROOT / "itr_engine" / "data" / "figure26.jpg"
FIG6 = json.loads((SCENES / "figure6.json").read_text())


def _b64(path: Path) -> str:
    return base64.b64encode(path.read_bytes()).decode("ascii")


def _call(server: Server, **request: Any) -> dict[str, Any]:
    reply: dict[str, Any] = json.loads(server.handle(json.dumps(request)))
    return reply


def _jpeg(reply: dict[str, Any]) -> np.ndarray:
    data = base64.b64decode(reply["frame"]["jpeg"])
    assert len(data) <= MAX_FRAME
    image = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)
    assert image is not None
    return image


@pytest.mark.parametrize("store", ["memory", "sqlite"])
def test_a_view_is_the_session_as_a_screen_shows_it(store: str, tmp_path: Path) -> None:
    server = Server(MemoryStore() if store == "memory" else SQLiteStore(tmp_path / "s.db"))
    sid = _call(server, op="start", image_data=_b64(FIGURE26))["session"]
    _call(server, op="answer", session=sid, text="gren", turn=1)
    view = _call(server, op="view", session=sid)
    assert view["ok"] and view["turn"] == 1 and view["flow"] == "adaptive" and not view["finished"]
    assert view["prompt"]["kind"] == "choose" and len(view["prompt"]["candidates"]) == 4
    assert len(view["scene"]["objects"]) == 11 and len(view["workload"]["objects"]) == 11
    assert [e["role"] for e in view["history"]] == ["engine", "person", "engine"]
    assert view["history"][1]["text"] == "gren" and view["history"][-1]["text"] == view["prompt"]["text"]
    image = _jpeg(view)  # the photo it was started on, shrunk: not a drawing of the objects
    assert (view["frame"]["width"], view["frame"]["height"]) == image.shape[1::-1] == FRAME_SIZE
    original = cv2.resize(cv2.imread(str(FIGURE26)), FRAME_SIZE, interpolation=cv2.INTER_AREA)
    assert np.abs(image.astype(int) - original.astype(int)).mean() < 6
    assert "snapshot" not in view
    assert _call(server, op="view", session=sid, snapshot=True)["snapshot"]["flow"] == "adaptive"
    assert "frame" not in _call(server, op="view", session=sid, frame=False)


def test_since_the_turn_shown_a_view_says_unchanged_until_someone_answers() -> None:
    server = Server()
    sid = _call(server, op="start", scene=FIG6)["session"]
    assert _call(server, op="view", session=sid, since=0) == {"id": None, "ok": True, "session": sid, "turn": 0,
                                                             "unchanged": True}
    _call(server, op="answer", session=sid, text="square")
    moved = _call(server, op="view", session=sid, since=0)
    assert moved["turn"] == 1 and "unchanged" not in moved and moved["history"][1]["text"] == "square"
    drawn = _jpeg(moved)  # a scene given as objects has no photo: its objects are drawn
    assert drawn.shape[1::-1] == (moved["frame"]["width"], moved["frame"]["height"])


def test_a_frame_is_kept_bounded_whatever_the_image() -> None:
    noise = np.random.default_rng(7).integers(0, 256, (2000, 3000, 3), np.uint8)  # JPEG's worst case
    record = frame_record(noise)
    assert len(base64.b64decode(record["jpeg"])) <= MAX_FRAME
    assert record["width"] <= FRAME_SIZE[0] and record["height"] <= FRAME_SIZE[1]
    assert record["width"] / record["height"] == pytest.approx(1.5, rel=0.02)
    tiny = frame_record(np.full((10, 12, 3), 200, np.uint8))
    assert (tiny["width"], tiny["height"]) == (12, 10)  # never enlarged


def test_bad_view_and_sessions_requests_get_clear_errors() -> None:
    server = Server()
    sid = _call(server, op="start", scene=FIG6)["session"]
    for request, code, words in [
        ({"op": "view"}, "bad_request", "needs 'session'"),
        ({"op": "view", "session": "nope"}, "unknown_session", "no session"),
        ({"op": "view", "session": "../x"}, "bad_request", "1-64 letters"),
        ({"op": "view", "session": sid, "since": -1}, "bad_request", "'since'"),
        ({"op": "view", "session": sid, "since": True}, "bad_request", "'since'"),
        ({"op": "view", "session": sid, "frame": "yes"}, "bad_request", "'frame' is true or false"),
        ({"op": "sessions", "limit": 0}, "bad_request", "'limit'"),
        ({"op": "sessions", "limit": MAX_LISTED + 1}, "bad_request", "'limit'"),
        ({"op": "sessions", "open": 1}, "bad_request", "'open'"),
    ]:
        reply = _call(server, **request)
        assert reply["error"]["code"] == code and words in reply["error"]["message"], (request, reply)
    assert _call(server, op="ping")["pong"]  # and the server goes on
    # a null is as if not given (it was an AssertionError, 'internal')
    assert "sessions" in _call(server, op="sessions", limit=None)
    assert "unchanged" not in _call(server, op="view", session=sid, since=None)


@pytest.mark.parametrize("store", ["memory", "sqlite"])
def test_sessions_are_listed_newest_first_and_open_ones_can_be_asked_for(store: str, tmp_path: Path) -> None:
    server = Server(MemoryStore() if store == "memory" else SQLiteStore(tmp_path / "s.db"))
    first = _call(server, op="start", scene=FIG6, flow="thesis")["session"]
    second = _call(server, op="start", scene=FIG6, flow="thesis")["session"]
    assert [s["session"] for s in _call(server, op="sessions")["sessions"]] == [second, first]
    for text in ("square", "purple", "yes", "yes"):  # the newest ends
        _call(server, op="answer", session=second, text=text)
    listed = _call(server, op="sessions")["sessions"]
    assert listed[0] == {"session": second, "flow": "thesis", "turn": 4, "finished": True,
                         "updated": listed[0]["updated"]}
    assert [s["session"] for s in _call(server, op="sessions", open=True, limit=1)["sessions"]] == [first]
    _call(server, op="answer", session=first, text="square")  # written last: the newest now
    assert _call(server, op="sessions", limit=1)["sessions"][0]["session"] == first
    _call(server, op="close", session=first)
    assert _call(server, op="sessions", open=True)["sessions"] == []


def test_the_frame_outlives_answers_and_a_killed_server(tmp_path: Path) -> None:
    server = TcpServer(str(tmp_path / "sessions.db")).start()
    try:
        with server.client() as client:
            sid = client.request("start", image_data=_b64(FIGURE26))["session"]
            frame = client.request("view", session=sid)["frame"]
            client.request("answer", session=sid, text="gren", turn=1)
        server.kill()
        server = TcpServer(str(tmp_path / "sessions.db")).start()
        with server.client() as client:
            assert client.request("sessions", open=True)["sessions"][0]["session"] == sid
            view = client.request("view", session=sid)
            assert view["frame"] == frame and view["turn"] == 1
            assert client.request("answer", session=sid, text="2", turn=2)["prompt"]["kind"] == "confirm"
            assert client.request("view", session=sid, frame=True)["frame"] == frame
    finally:
        server.stop()


def test_a_front_ends_bookmark_in_the_store_is_not_a_session_and_breaks_no_listing() -> None:
    """itr ros keeps the id of the session it runs under an id of its own; the records check took
    that bookmark for a malformed session (the node's restart was lost, 'sessions' failed)."""
    store = MemoryStore()
    server = Server(store)
    sid = _call(server, op="start", scene=FIG6, flow="thesis")["session"]
    store.put("ros-itr_itr", {"bookmark": sid, "ros_node": "ros-itr_itr"}, version=None)
    stored = store.get("ros-itr_itr")
    assert stored is not None and stored.record["bookmark"] == sid
    assert [s["session"] for s in _call(server, op="sessions")["sessions"]] == [sid]
