"""What a ``view`` costs (docs/protocol.md, ``view`` and *Fair admission*): a session started
on objects is drawn within the frame's size, in memory of that size whatever the scene's size
and number of objects, counted in the image budget; the drawing and the workload stop at the
request's time limit; and a view of a big session is heavy, so views of one do not hold up
another client's start. Real ``itr serve`` processes, as a hostile client meets them."""

from __future__ import annotations

import json
import os
import socket
import threading
import time
import tracemalloc
from pathlib import Path
from typing import Any

import pytest

from itr_engine import Scene
from itr_engine.errors import RequestError
from itr_engine.limits import Budget, RequestTimeout, within
from itr_engine.metrics import flow_workload
from itr_engine.perception import render_scene
from itr_engine.perception.generate import SS
from itr_engine.perception.picture import BYTES_PER_PIXEL
from itr_engine.serve import MemoryStore, Server
from itr_engine.serve.transport import heavy
from itr_engine.serve.views import FRAME_SIZE, LIGHT_OBJECTS, SESSION_OPS

from ..helpers import TcpServer

#: 10,000 small objects on 640x480 (a start line of about 750 KB)
BIG_DICT = {"width": 640, "height": 480, "objects": [
    {"id": i, "shape": ("square", "circle", "triangle")[i % 3], "color": ("red", "blue", "green", "yellow")[i // 3 % 4],
     "bbox": [i * 7 % 630, i * 13 % 470, 8, 8]} for i in range(10_000)]}
BIG = Scene.from_dict(BIG_DICT)
SQUARES = {"width": 3000, "height": 2000, "objects": [{"id": i, "shape": "square", "color": "red",
                                                       "bbox": [10 + 50 * i, 10, 40, 40]} for i in range(3)]}


def _status(pid: int, key: str) -> int:
    """A line of /proc/PID/status in MiB (VmHWM: the peak resident memory)."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(key + ":"):
            return int(line.split()[1]) // 1024
    raise AssertionError(key)


def _cpu(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _line(**request: Any) -> bytes:
    return json.dumps(request).encode() + b"\n"


def _send(port: int, line: bytes) -> dict[str, Any]:
    with socket.create_connection(("127.0.0.1", port), timeout=120) as sock, sock.makefile("rb") as replies:
        sock.sendall(line)
        reply: dict[str, Any] = json.loads(replies.readline())
        return reply


def test_a_drawing_within_a_size_holds_memory_of_that_size_whatever_the_objects() -> None:
    tracemalloc.start()
    try:
        image = render_scene(BIG, fit=FRAME_SIZE)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert image.shape == (240, 320, 3)  # the scene's proportions, within 320x240
    assert peak < 40 * 2**20, f"drawing 10,000 objects within 320x240 held {peak / 2**20:.0f} MiB"
    huge = Scene.from_dict(SQUARES)
    assert render_scene(huge, fit=FRAME_SIZE).shape == (213, 320, 3)
    small = Scene.from_dict({**SQUARES, "width": 200, "height": 100})
    assert render_scene(small, fit=FRAME_SIZE).shape == (100, 200, 3)  # never enlarged
    needs = BYTES_PER_PIXEL * 320 * 213 * SS * SS
    with within(None, Budget(needs - 1)), pytest.raises(RequestError, match="drawing the scene") as caught:
        render_scene(huge, fit=FRAME_SIZE)  # counted in the image budget of the requests in flight
    assert caught.value.code == "too_large"
    with within(None, Budget(needs)):
        render_scene(huge, fit=FRAME_SIZE)


def test_the_drawing_and_the_workload_stop_at_the_time_limit() -> None:
    for work in (lambda: render_scene(BIG, fit=FRAME_SIZE), lambda: flow_workload(BIG, "adaptive")):
        with within(0.001), pytest.raises(RequestTimeout):
            time.sleep(0.002)
            work()


def test_a_view_of_a_huge_canvas_or_of_many_objects_stays_small_in_memory() -> None:
    """Before: a 287-byte start of 3 squares on 3000x2000, then a view: 1.6 GB resident; a
    view of 10,000 objects drew one full-size mask per object (gigabytes, a minute)."""
    server = TcpServer("memory", "--timeout", "60").start()
    try:
        assert server.proc is not None
        with server.client() as client:
            for scene in (SQUARES, BIG_DICT):
                sid = client.request("start", scene=scene)["session"]
                frame = client.request("view", session=sid)["frame"]
                assert frame["width"] <= FRAME_SIZE[0] and frame["height"] <= FRAME_SIZE[1]
        peak = _status(server.proc.pid, "VmHWM")
        assert peak < 500, f"the server peaked at {peak} MiB for two views"
    finally:
        server.kill()


def test_a_view_past_its_time_limit_stops_working() -> None:
    """Before: views answered ``timeout`` at 1 s went on drawing for seconds (7.9 s of CPU
    after the replies, another client's start waiting behind them)."""
    server = TcpServer("memory", "--timeout", "1").start()
    try:
        assert server.proc is not None
        with server.client() as client:
            sids = [client.request("start", scene=BIG_DICT)["session"] for _ in range(4)]
        replies: list[dict[str, Any]] = []
        views = [threading.Thread(target=lambda s=sid: replies.append(_send(server.port, _line(op="view", session=s))))
                 for sid in sids]
        for view in views:
            view.start()
        for view in views:
            view.join(timeout=60)
        assert [r.get("error", {}).get("code") for r in replies] == ["timeout"] * 4
        time.sleep(0.3)  # (a worker between two checks finishes its step)
        before = _cpu(server.proc.pid)
        time.sleep(1.5)
        after = _cpu(server.proc.pid)
        assert after - before < 0.3, f"the server worked {after - before:.1f} s of CPU after every view timed out"
    finally:
        server.kill()


def test_views_of_a_big_session_do_not_hold_up_another_clients_start() -> None:
    """Before: 16 views of a 10,000-object session (light by their 61-byte line) took every
    worker, and another client's start waited 29 s."""
    assert len(BIG.objects) > LIGHT_OBJECTS
    server = TcpServer("memory", "--timeout", "60", "--grace", "0").start()
    socks: list[socket.socket] = []
    try:
        with server.client() as client:
            sid = client.request("start", scene=BIG_DICT)["session"]
            socks = [socket.create_connection(("127.0.0.1", server.port), timeout=120) for _ in range(16)]
            for sock in socks:
                sock.sendall(_line(op="view", session=sid))
            time.sleep(1.0)  # every view is in, waiting for the session or at work
            slowest = 0.0
            for _ in range(3):
                t0 = time.perf_counter()
                client.request("start", scene=SQUARES)
                slowest = max(slowest, time.perf_counter() - t0)
            assert slowest < 1.0, f"a start of 3 objects waited {slowest:.2f} s behind 16 views of a big session"
    finally:
        for sock in socks:
            sock.close()
        server.kill()


def test_what_a_short_line_names_may_make_it_heavy() -> None:
    """Judged by the server's cache, not the store: a view or snapshot of a big session, or of
    one not cached here, and a listing of sessions are heavy; the same of a small one is light."""
    server = Server(MemoryStore())
    small = json.loads(server.handle(json.dumps({"op": "start", "scene": SQUARES})))["session"]
    big = json.loads(server.handle(json.dumps({"op": "start", "scene": BIG_DICT})))["session"]
    for op in SESSION_OPS:
        assert not heavy(_line(op=op, session=small), server.costly)
        assert heavy(_line(op=op, session=big), server.costly)
        assert heavy(_line(op=op, session="not-cached-here"), server.costly)
    assert heavy(_line(op="sessions"), server.costly)
    assert not heavy(_line(op="answer", session=big, text="red"), server.costly)  # cached: the answer is cheap
    for op in ("answer", "prompt", "close"):  # not cached here: the record is read and its scene unpacked
        assert heavy(_line(op=op, session="not-cached-here", text="help"), server.costly)
    assert not heavy(_line(op="view", session=123), server.costly)  # answered bad_request at once
