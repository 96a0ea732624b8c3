"""What tests share that is not a fixture: the repository's paths, ``itr`` run in-process, waiting
for a condition with a deadline. Fixtures stay in the ``conftest.py`` files.

Importing this module reads no state: ``tests/conftest.py`` has pointed ``HOME`` and the XDG
folders into the run's own home before any test module (and so this one) is imported.
"""

from __future__ import annotations

import io
import select
import socket
import time
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

from itr_engine.cli.main import main

T = TypeVar("T")

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "examples" / "scenes"
DETECTED = ROOT / "examples" / "detections"  # a detector's boxes (vision_msgs JSON) with their image
DIALOGS = ROOT / "itr_engine" / "dialogs"
DATA = ROOT / "tests" / "data"


def run(*argv: str, stdin: str = "") -> tuple[int, str, str]:
    """The ``itr`` command in this process: (exit status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    code = main(list(argv), stdin=io.StringIO(stdin), stdout=out, stderr=err)
    return code, out.getvalue(), err.getvalue()


def wait_for(condition: Callable[[], T], what: str, *, timeout: float = 30.0, every: float = 0.01) -> T:
    """``condition()`` once it is true (its value), asked every ``every`` seconds; after ``timeout``
    seconds the test fails, saying ``what`` it waited for. The deadline is generous: it is there
    so a broken server fails the test instead of hanging it, not to time anything."""
    deadline = time.monotonic() + timeout
    while not (value := condition()):
        if time.monotonic() > deadline:
            raise AssertionError(f"waited {timeout:g} s for {what}")
        time.sleep(every)
    return value


def replied(sock: socket.socket) -> bool:
    """Whether a reply (or the end of the connection) is waiting to be read on ``sock``."""
    return bool(select.select([sock], [], [], 0)[0])
