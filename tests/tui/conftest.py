"""What the tests of a remote front end share: a robot's server, a real process."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from ..conftest import ROOT
from ..server.conftest import SERVE, TcpServer

BUNDLED = ROOT / "itr_engine" / "data" / "figure26.jpg"
__all__ = ["BUNDLED", "SERVE", "Robot", "robot"]


class Robot(TcpServer):
    """An ``itr serve --tcp`` process on a SQLite store, that can be killed (SIGKILL) and started
    again on the same port and store."""

    def __init__(self, store: Path, *extra: str) -> None:
        super().__init__(str(store), *extra)

    @property
    def url(self) -> str:
        return f"tcp://127.0.0.1:{self.port}"


@pytest.fixture
def robot(tmp_path: Path) -> Iterator[Robot]:
    server = Robot(tmp_path / "sessions.db").start()
    yield server
    server.stop()
