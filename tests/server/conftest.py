from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from itr_engine.bench.fleet import Redis
from itr_engine.serve.client import Client

SERVE = [sys.executable, "-m", "itr_engine.cli", "serve"]


class TcpServer:
    def __init__(self, store: str, *extra: str) -> None:
        self.store = store
        self.extra = extra
        self.proc: subprocess.Popen[str] | None = None
        self.port = 0

    def start(self) -> TcpServer:
        self.proc = subprocess.Popen([*SERVE, "--tcp", f"127.0.0.1:{self.port}", "--store", self.store, *self.extra],
                                     stderr=subprocess.PIPE, text=True)  # (started again: on the same port)
        assert self.proc.stderr is not None
        line = self.proc.stderr.readline()
        found = re.search(r"listening on 127\.0\.0\.1:(\d+)", line)
        assert found, line
        self.port = int(found.group(1))
        return self

    def client(self) -> Client:
        return Client.connect(self.port)

    def kill(self) -> None:
        assert self.proc is not None
        self.proc.kill()  # SIGKILL: no clean-up at all
        self.proc.wait(timeout=10)
        self._close()

    def stop(self) -> None:
        """A clean stop (SIGTERM). A request still in flight (a huge image being decoded on a
        loaded machine) may hold it up for a while; a server that has not stopped after a
        minute is killed, so no test leaves a process behind, and the test fails."""
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=60)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=10)
                self._close()
                raise AssertionError("the server did not stop within 60 s of SIGTERM") from None
        self._close()

    def _close(self) -> None:
        if self.proc is not None and self.proc.stderr is not None:
            self.proc.stderr.close()


def stop_all(*servers: TcpServer) -> None:
    """Stop every one of ``servers``, even when one of them does not stop (then fail)."""
    failed: AssertionError | None = None
    for server in servers:
        try:
            server.stop()
        except AssertionError as exc:
            failed = failed or exc
    if failed is not None:
        raise failed


@pytest.fixture
def tcp_server(tmp_path: Path) -> Iterator[TcpServer]:
    server = TcpServer(str(tmp_path / "sessions.db"), "--images", str(tmp_path)).start()
    yield server
    server.stop()


@pytest.fixture
def redis_server() -> Iterator[Redis]:
    """A real redis-server of our own on loopback (the one the fleet benchmark starts)."""
    if shutil.which("redis-server") is None:
        if os.environ.get("CI"):
            pytest.fail("redis-server is not installed; the test command installs it (Debian package)")
        pytest.skip("redis-server is not installed (make test installs it)")
    redis = Redis()
    yield redis
    redis.stop()


@pytest.fixture
def redis_url(redis_server: Redis) -> str:
    return redis_server.url
