"""The threads requests run in, and how many are in progress (for a clean stop).

Not a ``ThreadPoolExecutor``: its threads are joined when the interpreter exits, so one
request stuck for good (a plug-in in an endless loop, an image decoder that never returns)
would keep a stopped server alive for ever. These threads are daemon threads: a stop waits
for the requests in progress for its grace period (the transport counts them), and then the
process ends whatever a stuck thread is doing. An error in a request is set on its future,
never lost.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Callable
from concurrent.futures import Future
from typing import Any, TypeVar

__all__ = ["Workers"]

T = TypeVar("T")


class Workers:
    """``size`` daemon threads, named ``itr-request-N``, all started at once: a thread started
    when a request comes waits for the GIL to begin, behind every busy one, and the event loop
    that starts it waits too."""

    #: jobs running in every pool of the process (a stop waits for them; see :meth:`wait`)
    _running = 0
    _done = threading.Condition()

    def __init__(self, size: int) -> None:
        self.size = size
        self._jobs: queue.SimpleQueue[tuple[Future[Any], Callable[..., Any], tuple[Any, ...]]] = queue.SimpleQueue()
        self._threads = [threading.Thread(target=self._work, name=f"itr-request-{n}", daemon=True) for n in range(size)]
        for thread in self._threads:
            thread.start()

    def submit(self, fn: Callable[..., T], *args: Any) -> Future[T]:
        future: Future[T] = Future()
        self._jobs.put((future, fn, args))
        return future

    def _work(self) -> None:
        while True:
            future, fn, args = self._jobs.get()
            if future.set_running_or_notify_cancel():
                with Workers._done:
                    Workers._running += 1
                try:
                    result = fn(*args)
                except BaseException as exc:  # handed to whoever waits on the future
                    future.set_exception(exc)
                else:
                    future.set_result(result)
                finally:
                    with Workers._done:
                        Workers._running -= 1
                        Workers._done.notify_all()
            del future, fn, args

    @classmethod
    def wait(cls, seconds: float) -> int:
        """Wait up to ``seconds`` for every job of the process to end (a request whose client
        was answered at its time limit may still be at work); how many are still running."""
        with cls._done:
            cls._done.wait_for(lambda: cls._running == 0, timeout=max(0.0, seconds))
            return cls._running
