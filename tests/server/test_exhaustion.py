"""No client can exhaust a real ``itr serve``: 16 hostile requests of one kind at once (a
snapshot of a 10,000-object scene with a long history; a small PNG of 7000 x 7000 pixels for
the thesis backend), and meanwhile another client's ``ping`` is answered within a second, the
server's peak resident memory (VmHWM, from /proc) stays under 1.5 GB, and the hostile work
stops at the time limit (the process goes idle), not only the replies."""

from __future__ import annotations

import base64
import json
import socket
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from itr_engine.serve.client import Client

from ..helpers import TcpServer

HOSTILE = 16
LIMIT_S = 3  # the server's --timeout: short, so the test is
PEAK_LIMIT = 1.5e9


def _status(pid: int, key: str) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(key + ":"):
            return int(line.split()[1]) * 1024
    raise AssertionError(key)


def _cpu_seconds(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / 100.0  # utime + stime, in clock ticks of 1/100 s


@pytest.fixture
def server(tmp_path: Path) -> Iterator[TcpServer]:
    srv = TcpServer("memory", "--timeout", str(LIMIT_S), "--grace", "0").start()
    yield srv
    srv.kill()


def _send_all(port: int, line: str) -> list[socket.socket]:
    """``HOSTILE`` connections, each sending ``line`` (their replies are not waited for)."""
    socks = []
    for _ in range(HOSTILE):
        sock = socket.create_connection(("127.0.0.1", port), timeout=60)
        sock.sendall(line.encode() + b"\n")
        socks.append(sock)
    return socks


def _hold_out(server: TcpServer, line: str) -> None:
    """Send the hostile requests; ping from another client until they are over; check."""
    assert server.proc is not None
    pid = server.proc.pid
    with Client.connect(server.port, timeout=30) as other:
        other.request("ping")
        socks = _send_all(server.port, line)
        slowest, end = 0.0, time.monotonic() + LIMIT_S + 1.5
        while time.monotonic() < end:
            t0 = time.perf_counter()
            assert other.request("ping")["pong"]
            slowest = max(slowest, time.perf_counter() - t0)
            time.sleep(0.1)
        assert slowest < 1.0, f"a ping took {slowest:.2f} s while {HOSTILE} hostile requests ran"
        replies = [json.loads(s.makefile().readline()) for s in socks]
        assert all("error" in r or r.get("ok") for r in replies)
        before = _cpu_seconds(pid)
        time.sleep(1.0)
        spent = _cpu_seconds(pid) - before
        assert spent < 0.5, f"the server still worked {spent:.2f} s a second after every reply (time limit {LIMIT_S} s)"
        assert _status(pid, "VmHWM") < PEAK_LIMIT, f"peak resident memory {_status(pid, 'VmHWM') / 1e9:.2f} GB"
        assert other.request("ping")["pong"]
        for s in socks:
            s.close()


def _huge_png_line() -> str:
    """A perceive request with a 7000 x 7000 one-colour PNG (about 160 KB) for the thesis backend."""
    import cv2
    import numpy as np

    ok, png = cv2.imencode(".png", np.full((7000, 7000, 3), (40, 160, 60), np.uint8), [cv2.IMWRITE_PNG_COMPRESSION, 9])
    assert ok and len(png) < 768 * 1024
    return json.dumps({"op": "perceive", "backend": "thesis", "image_data": base64.b64encode(png.tobytes()).decode()})


def test_huge_snapshots_neither_starve_others_nor_outlive_their_time_limit(server: TcpServer) -> None:
    with server.client() as c:
        tiny = {"width": 100, "height": 100, "objects": [{"id": 0, "shape": "square", "color": "red",
                                                          "bbox": [1, 1, 5, 5]}]}
        sid = c.request("start", scene=tiny, flow="adaptive")["session"]
        snapshot = c.request("snapshot", session=sid)["snapshot"]
    side = 100
    ids = list(range(side * side))
    snapshot["scene"] = {"width": 2000, "height": 2000, "objects": [
        {"id": i, "bbox": [(i % side) * 20, (i // side) * 20, 10, 10]} for i in ids]}
    snapshot["candidates"] = ids
    snapshot["history"] = [ids[k * 1000:(k + 1) * 1000] for k in range(40)]
    line = json.dumps({"op": "resume", "snapshot": snapshot}, separators=(",", ":"))
    assert len(line) < 1 << 20
    _hold_out(server, line)


def test_small_pngs_of_huge_images_neither_starve_others_nor_fill_the_memory(server: TcpServer) -> None:
    _hold_out(server, _huge_png_line())



def test_a_stop_while_hostile_requests_are_at_work_ends_cleanly() -> None:
    """Requests still at work after the grace (answered at their time limit, or in OpenCV)
    neither log a traceback nor abort the process at exit ("terminate called without an
    active exception", seen once with 16 PNGs)."""
    line = _huge_png_line()
    srv = TcpServer("memory", "--grace", "1").start()
    assert srv.proc is not None and srv.proc.stderr is not None
    socks = []
    try:
        for _ in range(4):
            sock = socket.create_connection(("127.0.0.1", srv.port), timeout=60)
            sock.sendall(line.encode() + b"\n")
            socks.append(sock)
        time.sleep(1.0)
        srv.proc.terminate()
        assert srv.proc.wait(timeout=60) == 0
        text = srv.proc.stderr.read()
        assert "Traceback" not in text and "terminate called" not in text, text[-2000:]
    finally:
        for sock in socks:
            sock.close()
        srv.kill()
