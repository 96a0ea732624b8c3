"""What the tests of a remote front end share: a robot's server, a real process."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from ..helpers import Robot


@pytest.fixture
def robot(tmp_path: Path) -> Iterator[Robot]:
    server = Robot(tmp_path / "sessions.db").start()
    yield server
    server.stop()
