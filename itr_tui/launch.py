"""``itr tui``: the command line of the app, and what happens when it fails."""

from __future__ import annotations

import argparse
import sys
import traceback
from collections.abc import Sequence
from pathlib import Path

from itr_engine import ItrError
from itr_engine.defaults import DEFAULT_DIALOG, DEFAULT_PERCEPTION, state_dir

from .app import ItrApp
from .prefetch import terminal
from .remote_cli import remote_app, remote_options
from .web import end_with_page, on_page

__all__ = ["main", "parser"]


def main(argv: Sequence[str] | None = None) -> int:
    p = parser()
    args = p.parse_args(argv)
    camera: str | int | None = int(args.camera) if args.camera and args.camera.isdigit() else args.camera
    source: str | int | None = args.source if args.source else camera
    options = {"dialog": args.dialog, "camera": camera, "backend": args.backend, "debug": args.debug,
               "mode": "ascii" if args.ascii else "auto", "locale": args.locale}
    try:
        app = remote_app(p, args, options) if args.connect else ItrApp(source, **options)
        if args.categories:
            app.engine.categories = args.categories  # read and checked here: a bad file stops before the app
    except ItrError as exc:
        print(f"itr tui: {exc}", file=sys.stderr)
        return 1
    if not terminal():  # (after the options are checked: Textual would wait for keys that never come, for ever)
        print("itr tui: the terminal app needs a terminal, and its standard input or output is not one (a pipe, a "
              "file, /dev/null); run it in a terminal, or use 'itr chat' for the dialogue over a pipe", file=sys.stderr)
        return 2
    if on_page():
        end_with_page(app)  # (the web driver alone would leave it running once the page is gone)
    app.run()
    if app.failure is not None:
        log = _crash_log(app.failure)
        where = f"; the traceback is in {log}" if log else ""
        print(f"itr tui: unexpected error: {type(app.failure).__name__}: {app.failure}{where} "
              "(itr tui --debug shows it)", file=sys.stderr)
    return app.return_code or (1 if app.failure is not None else 0)


def parser() -> argparse.ArgumentParser:
    """``itr tui``'s options (``itr web`` checks the ones it is given with it)."""
    p = argparse.ArgumentParser(prog="itr tui", description="Find an object by answering the robot's questions: "
                                "the scene drawn in the terminal, the candidates with their workload, a clutter "
                                "indicator and the dialogue. Press ? in the app for its keys.")
    p.add_argument("source", nargs="?", metavar="IMAGE|SCENE.json", help="default: the bundled scene (Figure 26)")
    p.add_argument("--dialog", default=DEFAULT_DIALOG, metavar="FLOW", help=f"flow file or packaged name (default "
                   f"{DEFAULT_DIALOG}: information gain; --dialog thesis gives the thesis method)")
    p.add_argument("--locale", metavar="LOCALE", help="the language of the dialogue, one the flow has (adaptive "
                   "and kitchen: en, fr, es; answers are understood in it); default the flow's own")
    p.add_argument("--camera", metavar="N|VIDEO", help="camera index or video file; c takes a frame")
    p.add_argument("--backend", default=DEFAULT_PERCEPTION, help=f"perception backend (default {DEFAULT_PERCEPTION})")
    p.add_argument("--ascii", action="store_true", help="draw the scene in plain ASCII")
    p.add_argument("--categories", metavar="FILE", help="a categories file (itr calibrate writes one) for the "
                   "workload badges and the indicator, instead of the thesis' tables")
    p.add_argument("--debug", action="store_true", help="show the traceback of an unexpected error")
    remote_options(p)
    return p


def _crash_log(error: BaseException) -> Path | None:
    """Write the traceback to the user's state directory; None if that cannot be written."""
    try:
        folder = state_dir()
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / "tui-error.log"
        path.write_text("".join(traceback.format_exception(error)), encoding="utf-8")
    except OSError:
        return None
    return path
