"""Real ``itr serve --tcp`` processes for the benchmarks: started, found listening, stopped."""

from __future__ import annotations

import re
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager

from ..errors import ItrError

__all__ = ["running_server", "start_server", "stop_server"]

SERVE = [sys.executable, "-m", "itr_engine.cli", "serve", "--tcp", "127.0.0.1:0"]
_LISTENING = re.compile(r"listening on 127\.0\.0\.1:(\d+)")


def start_server(*args: str, timeout: float = 60.0) -> tuple[subprocess.Popen[bytes], int]:
    """``itr serve --tcp 127.0.0.1:0 ARGS``; (the process, its port) once it listens. Its stderr
    goes to a temporary file, so a server that logs later never blocks on a full pipe."""
    with tempfile.TemporaryFile() as log:  # the child keeps its own copy of the file open
        proc = subprocess.Popen([*SERVE, *args], stderr=log)
        end, text = time.monotonic() + timeout, ""
        while time.monotonic() < end and proc.poll() is None:
            log.seek(0)
            text = log.read().decode("utf-8", "replace")
            found = _LISTENING.search(text)
            if found:
                return proc, int(found.group(1))
            time.sleep(0.02)
        log.seek(0)
        text = log.read().decode("utf-8", "replace")  # what it said before it ended
    proc.kill()
    proc.wait(timeout=10)
    raise ItrError(f"itr serve did not start: {(text.strip().splitlines() or ['no output'])[-1]}")


def stop_server(proc: subprocess.Popen[bytes]) -> None:
    """A clean stop (SIGTERM: the server closes its store)."""
    if proc.poll() is None:
        proc.terminate()
        proc.wait(timeout=30)


@contextmanager
def running_server(*args: str) -> Iterator[tuple[subprocess.Popen[bytes], int]]:
    proc, port = start_server(*args)
    try:
        yield proc, port
    finally:
        stop_server(proc)
