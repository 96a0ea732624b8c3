"""What one request of ``itr serve`` may spend: its time, and its share of the decoded pixels
of every request in flight.

A server runs each request ``within(seconds, budget)``. The engine's long loops (reading a
scene or a snapshot, perceiving an image) call :func:`check`, so a request past its time
limit stops working (``RequestTimeout``, code ``timeout``), not only gets its reply late.
Image decoding calls :func:`claim` with what it is about to allocate, before it decodes: the
request waits until that much of the server's :class:`Budget` is free (the claims of one
request are given back when it ends), so all requests in flight together hold at most the
budget, however many arrive at once. Outside a request (the CLI, the TUI, the embedding API)
both are no-ops.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

from .errors import ItrError, RequestError

__all__ = ["BIG", "Budget", "RequestTimeout", "big_call", "check", "claim", "within"]

#: Bytes of JSON above which reading or writing it is one long call that holds Python's lock
#: (the GIL) throughout: about 60 ms for half a MiB.
BIG = 64 * 1024
_big = threading.Lock()


@contextmanager
def big_call(size: int) -> Iterator[None]:
    """Around a call that holds the GIL for its whole length (``json.loads`` of ``size``
    bytes): such calls of more than :data:`BIG` bytes take turns, so the event loop and small
    requests wait for one at most between two of their steps, however many arrive at once."""
    if size <= BIG:
        yield
        return
    with _big:
        yield


class RequestTimeout(ItrError):
    """A request ran past its time limit and was stopped (protocol code ``timeout``)."""

    code = "timeout"


class Budget:
    """Bytes that the requests in flight may hold at once (decoded and analysed pixels)."""

    def __init__(self, total: int) -> None:
        self.total = total
        self.free = total
        self._cond = threading.Condition()

    def take(self, amount: int, deadline: float | None, what: str) -> None:
        if amount > self.total:
            raise RequestError("too_large", f"{what} needs {amount / 2**20:.0f} MiB, more than the server's "
                               f"whole budget of {self.total / 2**20:.0f} MiB for images in flight")
        with self._cond:
            while self.free < amount:
                left = None if deadline is None else deadline - time.monotonic()
                if left is not None and left <= 0:
                    raise RequestTimeout(f"{what}: waited for other requests' images until the time limit")
                self._cond.wait(left)
            self.free -= amount

    def give(self, amount: int) -> None:
        with self._cond:
            self.free += amount
            self._cond.notify_all()


@dataclass
class _Request:
    deadline: float | None
    budget: Budget | None
    held: int = 0


_local = threading.local()


@contextmanager
def within(seconds: float | None, budget: Budget | None = None) -> Iterator[None]:
    """Run the block as one request: stopped at :func:`check` after ``seconds``; its image
    claims taken from ``budget`` and given back when the block ends."""
    outer = getattr(_local, "request", None)
    request = _Request(None if seconds is None else time.monotonic() + seconds, budget)
    _local.request = request
    try:
        yield
    finally:
        _local.request = outer
        if budget is not None and request.held:
            budget.give(request.held)


def check(what: str = "the request") -> None:
    """Raise :class:`RequestTimeout` if the current request is past its time limit."""
    request: _Request | None = getattr(_local, "request", None)
    if request is not None and request.deadline is not None and time.monotonic() > request.deadline:
        raise RequestTimeout(f"{what} took longer than the request's time limit and was stopped; nothing was applied")


def claim(amount: int, what: str) -> None:
    """Take ``amount`` bytes of the server's budget for the rest of the current request
    (waiting for other requests to give theirs back, up to the time limit)."""
    request: _Request | None = getattr(_local, "request", None)
    if request is None or request.budget is None or amount <= 0:
        return
    request.budget.take(amount, request.deadline, what)
    request.held += amount
