"""A store write whose outcome is unknown is never reported as "nothing applied": a real
``itr serve`` on a real Redis, through a proxy that holds back Redis' reply to the
compare-and-set for longer than the store waits (the write is applied, the reply is late)."""

from __future__ import annotations

import contextlib
import socket
import threading
import time
from collections.abc import Iterator

import pytest

from itr_engine.errors import ProtocolError

from ..helpers import RedisServer, TcpServer

FIG = {"width": 200, "height": 100, "objects": [
    {"id": 1, "shape": "square", "color": "red", "bbox": [10, 10, 30, 30]},
    {"id": 2, "shape": "circle", "color": "blue", "bbox": [100, 10, 30, 30]},
    {"id": 3, "shape": "circle", "color": "red", "bbox": [150, 50, 30, 30]}]}


class SlowProxy:
    """Loopback TCP proxy to Redis. With ``hold`` seconds, Redis' reply to the next EVALSHA
    (the compare-and-set) is held that long; with ``quiet`` too, so is every reply after it,
    on every connection (Redis gone quiet once the write is in)."""

    def __init__(self, upstream: int) -> None:
        self.upstream = upstream
        self.hold = 0.0
        self.quiet = False
        self._silent = False
        self._socks: list[socket.socket] = []
        self.listener = socket.create_server(("127.0.0.1", 0))
        self.port = self.listener.getsockname()[1]
        threading.Thread(target=self._accept, daemon=True).start()

    def reset(self) -> None:
        self.hold, self.quiet, self._silent = 0.0, False, False

    def _accept(self) -> None:
        while True:
            try:
                client, _ = self.listener.accept()
            except OSError:
                return
            server = socket.create_connection(("127.0.0.1", self.upstream))
            self._socks += [client, server]
            cas = threading.Event()
            threading.Thread(target=self._up, args=(client, server, cas), daemon=True).start()
            threading.Thread(target=self._down, args=(server, client, cas), daemon=True).start()

    def _up(self, src: socket.socket, dst: socket.socket, cas: threading.Event) -> None:
        while data := self._recv(src):
            if self.hold and b"EVALSHA" in data.upper():
                cas.set()
            self._send(dst, data)

    def _down(self, src: socket.socket, dst: socket.socket, cas: threading.Event) -> None:
        while data := self._recv(src):
            if cas.is_set() or self._silent:
                cas.clear()
                self._silent = self.quiet
                time.sleep(self.hold)
            self._send(dst, data)

    @staticmethod
    def _recv(sock: socket.socket) -> bytes:
        try:
            return sock.recv(65536)
        except OSError:
            return b""

    @staticmethod
    def _send(sock: socket.socket, data: bytes) -> None:
        with contextlib.suppress(OSError):
            sock.sendall(data)

    def close(self) -> None:
        self.listener.close()
        for sock in self._socks:
            sock.close()


@pytest.fixture
def proxied(redis_server: RedisServer) -> Iterator[tuple[SlowProxy, TcpServer]]:
    port = int(redis_server.url.rsplit(":", 1)[1].split("/")[0])
    proxy = SlowProxy(port)
    server = TcpServer(f"redis://127.0.0.1:{proxy.port}/0").start()
    yield proxy, server
    server.kill()
    proxy.close()


def test_an_answer_whose_reply_from_redis_is_late_is_found_applied_and_applied_once(
        proxied: tuple[SlowProxy, TcpServer]) -> None:
    proxy, server = proxied
    with server.client() as c:
        sid = c.request("start", scene=FIG, flow="adaptive")["session"]
        proxy.hold = 3.0  # more than the store's 2 s
        reply = c.request("answer", session=sid, text="red")  # before: 'store' "Timeout reading", though applied
        proxy.reset()
        assert reply["turn"] == 1
        assert c.request("prompt", session=sid)["turn"] == 1


def test_an_answer_whose_outcome_stays_unknown_says_so_and_a_resend_with_its_turn_applies_once(
        proxied: tuple[SlowProxy, TcpServer]) -> None:
    proxy, server = proxied
    with server.client() as c:
        sid = c.request("start", scene=FIG, flow="adaptive")["session"]
        proxy.hold, proxy.quiet = 3.0, True  # the reply, and the read-back after it, are late
        with pytest.raises(ProtocolError) as err:
            c.request("answer", session=sid, text="red")
        proxy.reset()
        assert err.value.code == "store_unknown", err.value  # before: 'store' (nothing applied), a lie
        again = c.request("answer", session=sid, text="red", turn=1)
        assert again["turn"] == 1 and again.get("repeated") is True
        assert c.request("prompt", session=sid)["turn"] == 1
