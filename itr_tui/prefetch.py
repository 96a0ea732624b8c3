"""Reading the scene while the app is still starting: started before Textual is imported.

``itr tui`` spends about a third of a second importing Textual and the engine, and about as
long reading the scene (importing numpy and OpenCV, the colour-name table, perception). The
two do not depend on each other, so :func:`start` reads the scene at once, and the app takes
the result (:func:`take`) instead of reading it again. As ``itr tui`` starts, the reading is
done by a helper process (a thread would share the interpreter's lock with the imports, so
the two would take turns): it sends the scene and the raw pixels, and draws the thumbnail's
cells while the app shows that scene (``picture.Picture``), so the app imports numpy and
OpenCV only after its first frame. Elsewhere (a process with threads already, as under
pytest) a daemon thread reads it. Nothing here imports Textual; an error is kept and raised
where the app would have met it.
"""

from __future__ import annotations

import argparse
import os
import struct
import sys
import threading
from concurrent.futures import Future
from typing import Any, NamedTuple

from .picture import Grid, Marks, Picture

__all__ = ["Reading", "done_within", "first_frame_shown", "peek", "read", "start", "start_from_argv", "take",
           "terminal"]

_lock = threading.Lock()
_pending: dict[tuple[str, str], Future[Reading]] = {}
_gc_paused = False


class Reading(NamedTuple):
    """A scene read: its picture and its objects."""

    picture: Picture
    scene: Any


def read(source: str | int, backend: str) -> Reading:
    """The picture and scene of ``source`` (a scene file, an image, a video, a camera index),
    as the app shows them: a scene file is drawn, anything else perceived."""
    from itr_engine import Scene, is_scene_file
    from itr_engine.perception import load_frame, perceive, render_scene

    if is_scene_file(source):
        scene = Scene.load(source)
        return Reading(Picture(render_scene(scene)), scene)
    image = load_frame(source)
    return Reading(Picture(image), perceive(image, backend=backend))


def start(source: str, backend: str) -> None:
    """Begin reading ``source`` (a file; cameras are read when the app asks): in a helper
    process when this one has no other thread yet (``itr tui`` as it starts: a fork is safe
    then), else in a daemon thread."""
    future: Future[Reading] = Future()
    with _lock:
        _pending[source, backend] = future
    child = _Child.fork(source, backend) if _may_fork() else None

    def run() -> None:
        try:
            found = child.receive() if child is not None else None
            future.set_result(found if found is not None else read(source, backend))
        except BaseException as exc:  # kept for the app, which reports it as it would its own
            future.set_exception(exc)

    threading.Thread(target=run, name="itr-prefetch", daemon=True).start()


def _may_fork() -> bool:
    """Whether a helper process may be forked: only while this process has no other thread (a
    fork copies no thread but the caller's, and any lock another thread held stays held)."""
    return hasattr(os, "fork") and threading.active_count() == 1


def _send(fd: int, payload: bytes) -> None:
    view = memoryview(struct.pack("<Q", len(payload)) + payload)
    while view:
        view = view[os.write(fd, view):]


def _recv(fd: int, timeout: float | None = None) -> bytes | None:
    """One message from ``fd``; None if the other end closed it before one began."""
    import select

    if timeout is not None and not select.select([fd], [], [], timeout)[0]:
        raise OSError(f"no reply within {timeout:g} s")
    head = _read_exactly(fd, 8)
    if head is None:
        return None
    data = _read_exactly(fd, struct.unpack("<Q", head)[0])
    if data is None:
        raise EOFError("the message was cut off")
    return data


def _read_exactly(fd: int, n: int) -> bytes | None:
    parts, left = [], n
    while left:
        part = os.read(fd, min(left, 1 << 20))
        if not part:
            return None
        parts.append(part)
        left -= len(part)
    return b"".join(parts)


class _Child:
    """The helper process: reads the scene, sends the scene and the raw pixels, then draws the
    thumbnail's cells on request until its request pipe closes (when this process lets it go,
    or ends). Nothing it does reaches the terminal. If it fails to read the scene it sends
    nothing, and this process reads the scene itself, meeting the error as the app would."""

    REPLY_WITHIN = 5.0  # seconds; a helper that takes longer is let go, and the cells drawn here

    def __init__(self, pid: int, requests: int, replies: int) -> None:
        self.pid, self.requests, self.replies = pid, requests, replies
        self._lock = threading.Lock()
        self._closed = False

    @classmethod
    def fork(cls, source: str, backend: str) -> _Child:
        req_r, req_w = os.pipe()
        rep_r, rep_w = os.pipe()
        pid = os.fork()
        if pid:
            os.close(req_r)
            os.close(rep_w)
            return cls(pid, req_w, rep_r)
        try:  # the child, which never returns from here
            os.close(req_w)
            os.close(rep_r)
            null = os.open(os.devnull, os.O_RDWR)
            for fd in (0, 1, 2):
                os.dup2(null, fd)
            _serve(source, backend, req_r, rep_w)
        finally:
            os._exit(0)

    def receive(self) -> Reading | None:
        """What the helper read; None if it could not, or ended before it had sent it all (it
        is let go then, and the scene read here)."""
        import pickle

        try:
            head = _recv(self.replies)
            raw = _recv(self.replies) if head is not None else None
            if head is not None and raw is not None:
                scene, shape = pickle.loads(head)
                return Reading(Picture(raw=raw, shape=shape, helper=self), scene)
        except (OSError, EOFError, ValueError, pickle.UnpicklingError):  # cut off, or not what it sends
            pass
        self.close()
        return None

    def cells(self, marks: Marks, cols: int, rows: int) -> Grid:
        import pickle

        with self._lock:
            if self._closed:
                raise EOFError("the helper process was let go")
            _send(self.requests, pickle.dumps((marks, cols, rows)))
            reply = _recv(self.replies, self.REPLY_WITHIN)
        if reply is None:
            raise EOFError("the helper process ended")
        try:
            grid: Grid = pickle.loads(reply)
        except pickle.UnpicklingError as exc:
            raise EOFError("the helper process sent something else than cells") from exc
        return grid

    def close(self) -> None:
        """Let the helper go: it is ended (it holds nothing of value) and reaped."""
        import signal

        with self._lock:
            if self._closed:
                return
            self._closed = True
        os.close(self.requests)
        os.close(self.replies)
        try:
            os.kill(self.pid, signal.SIGKILL)
            os.waitpid(self.pid, 0)
        except ChildProcessError:  # reaped already
            pass


def _serve(source: str, backend: str, requests: int, replies: int) -> None:
    """The helper's work (in the child process)."""
    import gc
    import pickle

    from .picture import cells

    try:
        picture, scene = read(source, backend)
    except BaseException:  # the parent reads it again and reports the error as its own
        return
    gc.enable()  # (paused in the parent as it forked; this process may live as long as the app)
    image = picture.array
    _send(replies, pickle.dumps((scene, image.shape), protocol=pickle.HIGHEST_PROTOCOL))
    _send(replies, image.tobytes())
    while (request := _recv(requests)) is not None:
        marks, cols, rows = pickle.loads(request)
        _send(replies, pickle.dumps(cells(image, scene, marks, cols, rows), protocol=pickle.HIGHEST_PROTOCOL))


def first_frame_shown() -> None:
    """The app's first frame is on screen: what was made to start it is kept for good (out of
    the collector's way), and the collector runs again if :func:`start_from_argv` paused it."""
    import gc

    global _gc_paused
    if _gc_paused:
        _gc_paused = False
        gc.freeze()
        gc.enable()


def peek(source: str | int, backend: str) -> Future[Reading] | None:
    """The reading started for ``source`` with ``backend``, if any, left for :func:`take`."""
    with _lock:
        return _pending.get((str(source), backend))


def done_within(source: str | int, backend: str, seconds: float) -> bool:
    """Whether a reading started for ``source`` is done, or is within ``seconds`` (the app then
    shows it in its first frame rather than paint the screen twice)."""
    from concurrent.futures import TimeoutError as NotYet

    started = peek(source, backend)
    if started is None:
        return False
    try:
        started.exception(timeout=seconds)
    except NotYet:
        return False
    return True


def take(source: str | int, backend: str) -> Future[Reading] | None:
    """The reading started for ``source`` with ``backend``, if any (each is taken once)."""
    with _lock:
        return _pending.pop((str(source), backend), None)


def terminal() -> bool:
    """Whether ``itr tui`` has a terminal to read keys from and draw on (standard input and output),
    or is the app of a page of ``itr web`` (textual-serve's web driver: its pipes are the page's)."""
    from .web import on_page

    if on_page():
        return True
    return all(stream is not None and stream.isatty() for stream in (sys.__stdin__, sys.__stdout__))


def start_from_argv(argv: list[str]) -> None:
    """What ``itr tui ARGS`` does first: start reading what it will open, if it is a file
    (parsed leniently here: the app's own parser reports any mistake), and pause the cyclic
    garbage collector until the first frame is on screen (:func:`first_frame_shown`): the
    imports of Textual and the engine make some 70,000 objects, and collecting them over and
    over took a sixth of the start-up."""
    import gc

    global _gc_paused
    if gc.isenabled():
        gc.disable()
        _gc_paused = True
    from itr_engine.defaults import DEFAULT_PERCEPTION

    p = argparse.ArgumentParser(add_help=False)
    p.add_argument("source", nargs="?")
    p.add_argument("--camera")
    p.add_argument("--backend", default=DEFAULT_PERCEPTION)
    p.add_argument("--dialog")  # (every option that takes a value, so that no value is taken for the source)
    p.add_argument("--locale")
    p.add_argument("--connect")  # (the scene is the server's: nothing to read here)
    for option in ("--session", "--token-file"):
        p.add_argument(option)
    try:
        args, _ = p.parse_known_args(argv)
    except SystemExit:
        return
    if args.camera is not None or args.connect is not None or any(a in ("-h", "--help") for a in argv):
        return
    if args.source is None:
        from importlib import resources

        args.source = str(resources.files("itr_engine").joinpath("data/figure26.jpg"))
    start(str(args.source), args.backend)
