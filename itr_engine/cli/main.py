"""The ``itr`` command: its parser, made of each group's commands, and the dispatch. Errors are
one line on stderr (``--debug`` for a traceback)."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from importlib import import_module
from typing import Any, NamedTuple, TextIO

from .. import __version__
from ..errors import FlowError, ItrError

__all__ = ["main"]

EPILOG = """examples:
  itr tui                                        the terminal app on the bundled scene
  itr tui examples/scenes/figure23.jpg --dialog thesis   the thesis method (the default flow is adaptive)
  itr tui examples/scenes/kitchen_table.json --dialog kitchen --locale fr   a kitchen, in French
  itr tui --connect tcp://robot:8765 --session newest   the screen of a running robot
  itr web --connect tcp://robot:8765 --session newest   the same in a web browser
  itr chat examples/scenes/figure6.json          the same dialogue on a plain terminal (adaptive flow)
  itr chat examples/scenes/figure6.json --dialog thesis   the thesis method: shape, colour, halving
  itr chat examples/scenes/figure6.json --dialog menu --transcript talk.jsonl
  itr validate my_flow.yaml                      file:line:col: message for each problem
  itr graph thesis > thesis.mmd                  a flow (a file, or a packaged flow's name) as a Mermaid diagram
  itr test tests/conversations/*.yaml            run scripted conversations
  itr bench engine --sessions 10000              memory per session, time per turn
  itr perceive examples/scenes/figure23.jpg --draw found.png   the blocks in a photo
  itr chat examples/scenes/figure23.jpg          the dialogue on what perception found
  itr scenes out/ --count 20 --touching 0.3      render scenes with ground truth
  itr bench perception --scenes 100              blocks vs thesis backends, scored
  itr workload examples/scenes/figure26.jpg      how hard each object is to single out
  itr clutter photo.jpg                          Feature Congestion clutter
  itr clutter photos/ --csv fc.csv --jobs 2      a folder, in parallel
  itr reproduce                                  the thesis' tables recomputed
  itr survey examples/scenes --rater ann --out ratings.csv   rate scenes 1-5 for clutter
  itr calibrate ratings.csv --images examples/scenes   clutter categories from the ratings
  itr bench dialogue --scenes 200 --plot q.png   thesis order vs information gain vs optimum
  itr serve --tcp 8765 --store sessions.db       the JSON-lines protocol on 127.0.0.1:8765
  itr bench serve --sessions 200                 concurrent sessions over TCP
  itr store backup sessions-copy.db              a consistent copy of the session store
  itr ros --ros-args -p flow:=kitchen           the engine as a ROS 2 node under /itr (extra ros)
"""


#: Which group's module (in this package) makes each command's parser: a command line naming one
#: imports and builds only that group (all of them take 15-25 ms at every start, and ``itr tui``
#: needs none); anything else builds them all.
GROUPS = {"chat": "dialogue", "test": "dialogue", "validate": "flows", "graph": "flows", "serve": "serve",
          "store": "store", "perceive": "perception", "scenes": "perception", "workload": "metrics",
          "clutter": "metrics", "reproduce": "metrics", "bench": "bench", "calibrate": "calibration",
          "survey": "calibration", "ros": "ros"}


def _parser(command: str | None = None) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="itr", description="Interactive Text Response: the robot asks short questions "
                                "(shape? colour? is it on the left?) until it finds the object you mean.",
                                epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--debug", action="store_true", help="show a traceback on errors")
    p.add_argument("--version", action="version", version=f"itr {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", required=True)

    tui = sub.add_parser("tui", help="the terminal app (the main job): scene, candidates, workload, dialogue",
                         description="The Textual app: the scene drawn in the terminal, the candidates with their "
                         "workload, a clutter indicator and the dialogue. 'itr tui --help' shows its options.",
                         add_help=False)
    tui.add_argument("rest", nargs=argparse.REMAINDER, help="IMAGE|SCENE.json [--dialog FLOW] [--locale LOCALE] "
                     "[--camera N|VIDEO] [--backend NAME] [--ascii] [--categories FILE] [--debug] "
                     "[--connect URL --session ID|newest]")
    web = sub.add_parser("web", help="the terminal app in a web browser (textual-serve), e.g. beside a robot",
                         description="'itr web --help' shows its options.", add_help=False)
    web.add_argument("rest", nargs=argparse.REMAINDER, help="[--host H] [--port P] [TUI options]")
    for group in [GROUPS[command]] if command in GROUPS else dict.fromkeys(GROUPS.values()):
        import_module(f"{__package__}.{group}").add_commands(sub)
    _own_errors(sub)
    return p


def _own_errors(sub: Any) -> None:
    """Every (sub-)command reports its own usage errors ("itr bench engine: error: ...")."""
    for parser in sub.choices.values():
        parser.set_defaults(usage=parser.error)
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                _own_errors(action)


class Streams(NamedTuple):
    """Where a command reads and writes (tests pass their own)."""

    stdin: TextIO
    out: TextIO
    err: TextIO


def main(argv: Sequence[str] | None = None, *, stdin: TextIO | None = None, stdout: TextIO | None = None,
         stderr: TextIO | None = None) -> int:
    io = Streams(stdin or sys.stdin, stdout or sys.stdout, stderr or sys.stderr)
    args_list = list(sys.argv[1:] if argv is None else argv)
    debug = args_list[:1] == ["--debug"]
    if args_list[debug:debug + 1] == ["tui"]:
        try:
            return _tui(args_list[debug + 1:] + (["--debug"] if debug else []), io)
        except KeyboardInterrupt:  # Ctrl+C while the app is still starting (once it runs, Ctrl+C is a key)
            return _interrupted(io)
    if args_list[debug:debug + 1] == ["web"]:  # the app in a browser (tui/web.py): options as itr tui's
        from itr_tui.web import main as web_main

        served: int = web_main(args_list[debug + 1:] + (["--debug"] if debug else []))
        return served
    args, extra = _parser(args_list[debug] if len(args_list) > debug else None).parse_known_args(args_list)
    if extra:
        args.usage(f"unrecognized arguments: {' '.join(extra)}")
    try:
        code: int = args.func(args, io)
        return code
    except ItrError as exc:
        if args.debug:
            raise
        text = str(exc)
        print(text if isinstance(exc, FlowError) else f"itr {_command(args)}: {text}", file=io.err)
        return 1
    except KeyboardInterrupt:
        return _interrupted(io)
    except BrokenPipeError:  # the reader went away (itr workload ... | head): stop quietly, as cat does
        _silence(io.out)
        return 141


def _tui(argv: list[str], io: Streams) -> int:
    """``itr tui``: the Textual app (the package ``itr_tui``), imported only for this command."""
    try:
        from itr_tui.prefetch import start_from_argv, terminal

        if terminal():  # (without one the app does not start, and says so)
            start_from_argv(argv)  # read the scene while Textual is imported
        from itr_tui import main as tui_main
    except ModuleNotFoundError as exc:
        if exc.name not in ("textual", "rich", "itr_tui"):
            raise
        print("itr tui: the terminal app needs Textual, which is not installed here: "
              "pip install 'itr_engine[tui]' (make setup installs everything)", file=io.err)
        return 1
    status: int = tui_main(argv)
    return status


def _interrupted(io: Streams) -> int:
    print("interrupted", file=io.err)
    return 130


def _silence(stream: Any) -> None:
    """Point the process's stdout at /dev/null when ``stream`` is it, so the interpreter's final
    flush does not fail again (another stream, such as a caller's StringIO, is left alone)."""
    if stream is sys.stdout:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())


def _command(args: argparse.Namespace) -> str:
    return f"{args.command} {args.which}" if args.command in ("bench", "store") else str(args.command)


if __name__ == "__main__":
    sys.exit(main())
