"""Reading the scene while the app is still starting: started before Textual is imported.

``itr tui`` spends about a third of a second importing Textual and the engine, and about as
long reading the scene (importing OpenCV, the colour-name table, perception). The two do not
depend on each other, so :func:`start` reads the scene in a thread at once, and the app's
loading worker takes the result (:func:`take`) instead of reading it again. Nothing here
imports Textual; an error is kept and raised where the app would have met it.
"""

from __future__ import annotations

import argparse
import threading
from concurrent.futures import Future
from typing import Any

__all__ = ["done_within", "peek", "read", "start", "start_from_argv", "take"]

_lock = threading.Lock()
_pending: dict[tuple[str, str], Future[tuple[Any, Any]]] = {}


def read(source: str | int, backend: str) -> tuple[Any, Any]:
    """(image, scene) of ``source`` (a scene file, an image, a video, a camera index), as the
    app shows them: a scene file is drawn, anything else perceived."""
    from itr_engine.perception import load_frame, perceive, render_scene
    from itr_engine.scene import Scene
    from itr_engine.sources import is_scene_file

    if is_scene_file(source):
        scene = Scene.load(source)
        return render_scene(scene), scene
    image = load_frame(source)
    return image, perceive(image, backend=backend)


def start(source: str, backend: str) -> None:
    """Begin reading ``source`` in a daemon thread (a file; cameras are read when the app asks)."""
    future: Future[tuple[Any, Any]] = Future()

    def run() -> None:
        try:
            future.set_result(read(source, backend))
        except BaseException as exc:  # kept for the app, which reports it as it would its own
            future.set_exception(exc)

    with _lock:
        _pending[source, backend] = future
    threading.Thread(target=run, name="itr-prefetch", daemon=True).start()


def peek(source: str | int, backend: str) -> Future[tuple[Any, Any]] | None:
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


def take(source: str | int, backend: str) -> Future[tuple[Any, Any]] | None:
    """The reading started for ``source`` with ``backend``, if any (each is taken once)."""
    with _lock:
        return _pending.pop((str(source), backend), None)


def start_from_argv(argv: list[str]) -> None:
    """Start reading what ``itr tui ARGS`` will open, if it is a file (parsed leniently here: the
    app's own parser reports any mistake)."""
    from itr_engine.defaults import DEFAULT_PERCEPTION

    p = argparse.ArgumentParser(add_help=False)
    p.add_argument("source", nargs="?")
    p.add_argument("--camera")
    p.add_argument("--backend", default=DEFAULT_PERCEPTION)
    try:
        args, _ = p.parse_known_args(argv)
    except SystemExit:
        return
    if args.camera is not None or any(a in ("-h", "--help") for a in argv):
        return
    if args.source is None:
        from importlib import resources

        args.source = str(resources.files("itr_engine").joinpath("data/figure26.jpg"))
    start(str(args.source), args.backend)
