"""Fair admission: one client flooding a real ``itr serve`` with slow requests (images to
perceive, on more connections than the server has workers) does not hold up another client's
``start`` and answers, which find a worker kept for light requests (docs/protocol.md,
*Limits*)."""

from __future__ import annotations

import json
import socket
import threading
import time
from pathlib import Path

from itr_engine.bench.isolation import slow_image
from itr_engine.serve.transport import LIGHT_LINE, RESERVED, WORKERS, heavy

from ..conftest import SCENES
from .conftest import TcpServer

FIG6 = json.loads((SCENES / "figure6.json").read_text())
FLOOD = WORKERS + 8  # the flooding client's connections: more than every worker
LIMIT_S = 6  # the server's --timeout: each slow request may hold its worker this long


def _flood(port: int, line: bytes, stop: threading.Event, sent: list[int]) -> list[socket.socket]:
    """``FLOOD`` connections, each sending ``line`` again as soon as it is answered, until ``stop``."""
    socks = [socket.create_connection(("127.0.0.1", port), timeout=60) for _ in range(FLOOD)]

    def run(sock: socket.socket) -> None:
        with sock.makefile("rb") as replies:
            while not stop.is_set():
                try:
                    sock.sendall(line)
                    sent.append(1)
                    if not replies.readline():
                        return
                except OSError:  # closed at the end of the test
                    return

    for sock in socks:
        threading.Thread(target=run, args=(sock,), daemon=True).start()
    return socks


def test_a_client_flooding_slow_requests_does_not_hold_up_another_clients_start(tmp_path: Path) -> None:
    image = slow_image(tmp_path)
    server = TcpServer("memory", "--images", str(tmp_path), "--timeout", str(LIMIT_S), "--grace", "0").start()
    stop, sent = threading.Event(), list[int]()
    socks: list[socket.socket] = []
    try:
        with server.client() as other:
            other.request("start", scene=FIG6, flow="thesis")  # (the flow is loaded before the flood)
            socks = _flood(server.port, json.dumps({"op": "perceive", "image": str(image)}).encode() + b"\n", stop,
                           sent)
            time.sleep(2.0)  # every worker the flood may have is at work, the rest of it queued
            assert len(sent) >= FLOOD
            slowest = 0.0
            for _ in range(5):
                t0 = time.perf_counter()
                sid = other.request("start", scene=FIG6, flow="thesis")["session"]
                other.request("answer", session=sid, text="square")
                slowest = max(slowest, time.perf_counter() - t0)
                time.sleep(0.2)
            assert slowest < 1.0, (f"a start and an answer took {slowest:.2f} s while one client kept {FLOOD} slow "
                                   "requests in flight")
    finally:
        stop.set()
        for sock in socks:
            sock.close()
        server.kill()


def test_what_is_heavy() -> None:
    """Heavy: a long line, or one naming an image, a video or a camera; the rest is light."""
    small = json.dumps({"op": "start", "scene": FIG6}).encode()
    assert len(small) < LIGHT_LINE and not heavy(small)
    assert not heavy(b'{"op": "answer", "session": "abc", "text": "red"}') and not heavy(b"not json")
    for key, value in (("image", "a.png"), ("image_data", "iVBOR"), ("video", "v.mp4"), ("camera", 0)):
        assert heavy(json.dumps({"op": "perceive", key: value}).encode()), key
    assert heavy(json.dumps({"op": "start", "scene": FIG6, "pad": "x" * LIGHT_LINE}).encode())
    assert 0 < RESERVED < WORKERS
