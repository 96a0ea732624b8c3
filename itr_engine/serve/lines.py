"""What clients may hold of a TCP or Unix-socket server: connections, idle time, buffered bytes.

Every connection's reader buffers at most :data:`SHORT_LINE` bytes of a line it has not yet
seen the end of. A longer line (up to the server's line limit, 1 MiB) is gathered in a share
of :data:`Limits.buffered`, the bytes all connections may hold of long lines together; a
line that finds none free is read to its end and dropped (``busy``), so however many clients
send long lines slowly, the server holds at most that much. A connection that sends no whole
line for ``idle`` seconds is told so (``idle``) and closed; past ``max_connections`` a new
connection is told ``too_many`` and closed. Accepting that fails for want of file
descriptors is logged once, not once per retry.
"""

from __future__ import annotations

import asyncio
from dataclasses import dataclass
from typing import Any, TextIO

from ..defaults import IDLE, MAX_CONNECTIONS
from ..errors import RequestError

__all__ = ["IDLE", "MAX_CONNECTIONS", "SHORT_LINE", "Limits", "LineBudget", "TooLong", "quiet_accept_errors",
           "read_line"]

#: Bytes of an unfinished line each connection's reader buffers before it needs a share.
SHORT_LINE = 32 * 1024
#: Bytes of long unfinished lines all connections hold together.
BUFFERED = 16 * 2**20


@dataclass(frozen=True)
class Limits:
    max_connections: int = MAX_CONNECTIONS
    idle: float = IDLE
    buffered: int = BUFFERED


class TooLong(RequestError):
    """A line was dropped: ``code`` is ``too_large`` (over the line limit) or ``busy`` (no
    share of the long-line budget was free)."""

    def __init__(self, code: str) -> None:
        super().__init__(code, "the line was over the limit" if code == "too_large" else
                         "the server holds too many long lines at once; send it again")


class LineBudget:
    """The bytes of long lines held by all connections (the event loop's thread only)."""

    def __init__(self, total: int) -> None:
        self.total = total
        self.held = 0

    def take(self, n: int) -> bool:
        if self.held + n > self.total:
            return False
        self.held += n
        return True

    def give(self, n: int) -> None:
        self.held -= n


async def _drop_rest(reader: asyncio.StreamReader) -> None:
    """Read to the end of the line (or of the stream: a client that goes meanwhile)."""
    while True:
        try:
            await reader.readuntil(b"\n")
            return
        except asyncio.IncompleteReadError:
            return
        except asyncio.LimitOverrunError as more:
            await reader.readexactly(more.consumed)


async def read_line(reader: asyncio.StreamReader, budget: LineBudget, max_line: int) -> tuple[bytes, int]:
    """The next line (``b""`` at the end of the stream) and the bytes of the budget it holds
    (give them back once it is answered); :class:`TooLong` if it was dropped."""
    try:
        return await reader.readuntil(b"\n"), 0
    except asyncio.IncompleteReadError as exc:
        return exc.partial, 0
    except asyncio.LimitOverrunError:
        pass
    parts, held = bytearray(), 0
    while True:
        try:
            chunk = await reader.readuntil(b"\n")
            end = True
        except asyncio.LimitOverrunError as more:
            chunk, end = await reader.readexactly(more.consumed), False
        except asyncio.IncompleteReadError as exc:
            chunk, end = exc.partial, True
        if len(parts) + len(chunk) > max_line + 2 or not budget.take(len(chunk)):
            budget.give(held)
            if not end:
                await _drop_rest(reader)
            raise TooLong("too_large" if len(parts) + len(chunk) > max_line + 2 else "busy")
        parts += chunk
        held += len(chunk)
        if end:
            return bytes(parts), held


def quiet_accept_errors(loop: asyncio.AbstractEventLoop, log: TextIO) -> None:
    """Log a failing ``accept`` (no file descriptors left) once, in one line, instead of a
    traceback each time asyncio retries it; other errors go to the loop's default handler."""
    said = False

    def handler(loop: asyncio.AbstractEventLoop, context: dict[str, Any]) -> None:
        nonlocal said
        exc = context.get("exception")
        if isinstance(exc, OSError) and "accept" in str(context.get("message", "")):
            if not said:
                print(f"itr serve: cannot accept connections ({exc.strerror or exc}); new clients wait until "
                      "some close (reported once)", file=log, flush=True)
                said = True
            return
        loop.default_exception_handler(context)

    loop.set_exception_handler(handler)
