"""What the tests of a remote front end share: a robot's server, a real process."""

from __future__ import annotations

import re
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from itr_engine.serve import Client

from ..conftest import ROOT

BUNDLED = ROOT / "itr_engine" / "data" / "figure26.jpg"
SERVE = [sys.executable, "-m", "itr_engine.cli", "serve"]


class Robot:
    """An ``itr serve --tcp`` process on a SQLite store, that can be killed and started again on
    the same port."""

    def __init__(self, store: Path, *extra: str) -> None:
        self.store = store
        self.extra = extra
        self.port = 0
        self.proc: subprocess.Popen[str] | None = None

    def start(self) -> Robot:
        self.proc = subprocess.Popen([*SERVE, "--tcp", f"127.0.0.1:{self.port}", "--store", str(self.store),
                                      *self.extra], stderr=subprocess.PIPE, text=True)
        assert self.proc.stderr is not None
        line = self.proc.stderr.readline()
        found = re.search(r"listening on 127\.0\.0\.1:(\d+)", line)
        assert found, line
        self.port = int(found.group(1))
        return self

    @property
    def url(self) -> str:
        return f"tcp://127.0.0.1:{self.port}"

    def client(self) -> Client:
        return Client.connect(self.port)

    def kill(self) -> None:
        assert self.proc is not None and self.proc.stderr is not None
        self.proc.kill()  # SIGKILL: the store is all that is left
        self.proc.wait(timeout=10)
        self.proc.stderr.close()

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()
            self.proc.wait(timeout=60)
        if self.proc is not None and self.proc.stderr is not None:
            self.proc.stderr.close()


@pytest.fixture
def robot(tmp_path: Path) -> Iterator[Robot]:
    server = Robot(tmp_path / "sessions.db").start()
    yield server
    server.stop()
