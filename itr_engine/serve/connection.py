"""What one client connection has open (to bound it), and the request it has in progress."""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any

from ..errors import RequestError

__all__ = ["MAX_PER_CONNECTION", "Connection"]


#: Sessions one connection may start or resume (a client that needs more opens another).
MAX_PER_CONNECTION = 10_000


class Connection:
    """What one client connection has open, to bound it: the sessions it started or resumed
    and has not closed (one closed elsewhere, or ended by expiry, is let go when the limit is
    reached)."""

    def __init__(self, limit: int = MAX_PER_CONNECTION) -> None:
        self.limit = limit
        self.open: set[str] = set()
        #: the ``id`` of the request in progress, once it is read (a reply the transport makes
        #: itself, at the time limit, names it without reading the line again on the event loop)
        self.request_id: Any = None
        self._lock = threading.Lock()

    @property
    def sessions(self) -> int:
        return len(self.open)

    def new_session(self, alive: Callable[[str], bool]) -> None:
        with self._lock:
            if len(self.open) >= self.limit:
                self.open = {sid for sid in self.open if alive(sid)}
            if len(self.open) >= self.limit:
                raise RequestError("too_many", f"this connection has {len(self.open)} sessions open, the most "
                                   "one connection may; close some, or open another connection")

    def opened(self, sid: str) -> None:
        with self._lock:
            self.open.add(sid)

    def closed(self, sid: str) -> None:
        with self._lock:
            self.open.discard(sid)
