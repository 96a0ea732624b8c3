"""The ``itr`` command. Errors are one line on stderr (``--debug`` for a traceback)."""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple, TextIO

from .cli_bench import add_commands as add_bench_commands
from .cli_metrics import add_commands as add_metric_commands
from .cli_perception import add_commands as add_perception_commands
from .defaults import DEFAULT_DIALOG, default_store
from .errors import FlowError, ItrError

if TYPE_CHECKING:  # imported where used: 'itr --help' loads none of them
    from .engine import Engine
    from .prompts import Prompt
    from .scene import Scene
    from .session import Session

__all__ = ["main"]

EPILOG = """examples:
  itr tui                                        the terminal app on the bundled scene
  itr tui examples/scenes/figure23.jpg --dialog thesis
  itr chat examples/scenes/figure6.json          talk through the thesis dialogue
  itr chat examples/scenes/figure6.json --dialog menu --transcript talk.jsonl
  itr validate my_flow.yaml                      file:line:col: message for each problem
  itr graph dialogs/thesis.yaml > thesis.mmd     Mermaid state diagram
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
  itr bench dialogue --scenes 200 --plot q.png   thesis order vs information gain vs optimum
  itr serve --tcp 8765 --store sessions.db       the JSON-lines protocol on 127.0.0.1:8765
  itr bench serve --sessions 200                 concurrent sessions over TCP
"""


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="itr", description="Interactive Text Response: the robot asks short questions "
                                "(shape? colour? is it on the left?) until it finds the object you mean.",
                                epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--debug", action="store_true", help="show a traceback on errors")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", required=True)

    tui = sub.add_parser("tui", help="the terminal app (the main job): scene, candidates, workload, dialogue",
                         description="The Textual app: the scene drawn in the terminal, the candidates with their "
                         "workload, a clutter indicator and the dialogue. 'itr tui --help' shows its options.",
                         add_help=False)
    tui.add_argument("rest", nargs=argparse.REMAINDER, help="IMAGE|SCENE.json [--dialog FLOW] [--camera N|VIDEO] "
                     "[--backend NAME] [--ascii] [--debug]")
    chat = sub.add_parser("chat", help="the dialogue on a plain terminal", description="Find an object by answering "
                          "the engine's questions on stdin/stdout. Type 'quit' to stop, 'repeat' to hear a question "
                          "again.")
    chat.add_argument("scene", metavar="IMAGE|SCENE.json", help="a scene JSON file (or an image, with a perception "
                      "backend installed)")
    chat.add_argument("--dialog", default=DEFAULT_DIALOG, metavar="FLOW", help="flow file or packaged flow name "
                      f"(default: {DEFAULT_DIALOG}; --dialog thesis gives the thesis method)")
    chat.add_argument("--locale", help="prompt language, one the flow has (e.g. fr)")
    chat.add_argument("--transcript", metavar="FILE", help="append every turn to FILE as JSON lines")
    chat.set_defaults(func=lambda args, io: cmd_chat(args, io.stdin, io.out))

    val = sub.add_parser("validate", help="check flow files", description="Check flow files; print "
                         "file:line:col: message for every problem. Exit 0 if all are valid, 1 if not.")
    val.add_argument("flows", nargs="+", metavar="FLOW.yaml")
    val.set_defaults(func=lambda args, io: cmd_validate(args, io.out, io.err))

    graph = sub.add_parser("graph", help="a flow as a Mermaid state diagram")
    graph.add_argument("flow", metavar="FLOW.yaml")
    graph.add_argument("--exits", action="store_true", help="also draw the nomatch/quit/max_questions/empty exits")
    graph.set_defaults(func=lambda args, io: cmd_graph(args, io.out))

    test = sub.add_parser("test", help="run scripted conversations", description="Run scripted conversation "
                          "files (the flow format's test syntax; a file may hold several conversations, as a list "
                          "or as YAML documents separated by ---); exit 1 if any fails.")
    test.add_argument("scripts", nargs="+", metavar="SCRIPT.yaml")
    test.set_defaults(func=lambda args, io: cmd_test(args, io.out, io.err))

    serve = sub.add_parser("serve", help="the JSON-lines protocol for other robot stacks", description="Serve the "
                           "JSON-lines protocol (docs/protocol.md) on stdin/stdout or on a TCP port. Sessions are "
                           "kept in a store after every turn, so a restarted server continues them.")
    where = serve.add_mutually_exclusive_group(required=True)
    where.add_argument("--stdio", action="store_true", help="one request per line on stdin, replies on stdout")
    where.add_argument("--tcp", metavar="[HOST:]PORT", help="listen on HOST:PORT (HOST defaults to 127.0.0.1)")
    serve.add_argument("--store", help=f"SQLite file (default {_home(default_store())}, in the XDG state "
                       "directory), redis://HOST:PORT/DB for a shared Redis, or 'memory'")
    serve.add_argument("--flow", default=DEFAULT_DIALOG, help=f"flow for 'start' requests that name none (default "
                       f"{DEFAULT_DIALOG})")
    serve.add_argument("--flows", action="append", metavar="DIR", help="a folder of flows (NAME.yaml) clients may "
                       "name; repeat for several (default: the packaged flows). Clients name flows, never paths")
    serve.add_argument("--images", action="append", metavar="DIR", help="a folder clients may read images and "
                       "videos from by path; repeat for several (default: none; clients can send 'image_data' inline)")
    serve.set_defaults(func=lambda args, io: cmd_serve(args, io.err))
    add_perception_commands(sub)
    add_metric_commands(sub)
    add_bench_commands(sub)
    _own_errors(sub)
    return p


def _own_errors(sub: Any) -> None:
    """Every (sub-)command reports its own usage errors ("itr bench engine: error: ...")."""
    for parser in sub.choices.values():
        parser.set_defaults(usage=parser.error)
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                _own_errors(action)


def _folders(option: str, values: list[str] | None) -> list[Path]:
    """The folders given with a repeatable option, each checked to be one."""
    out = [Path(v) for v in values or ()]
    for folder in out:
        if not folder.is_dir():
            raise ItrError(f"{option} {folder}: not a folder")
    return out


def _home(path: Path) -> str:
    """``path`` with the home directory written as ``~``."""
    try:
        return "~/" + str(path.relative_to(Path.home()))
    except ValueError:
        return str(path)


def cmd_graph(args: argparse.Namespace, out: TextIO) -> int:
    from .flow.load import load_flow
    from .graph import mermaid

    print(mermaid(load_flow(args.flow), exits=args.exits), end="", file=out)
    return 0


def _load_scene(engine: Engine, ref: str) -> Scene:
    from .scene import Scene

    if ref.lower().endswith(".json"):
        return Scene.load(ref)
    return engine.perceive(ref)


def _show(prompt: Prompt, out: TextIO) -> None:
    for message in prompt.messages:
        print(message, file=out)
    print(prompt.text, file=out)


def cmd_chat(args: argparse.Namespace, stdin: TextIO, out: TextIO) -> int:
    from .engine import Engine

    engine = Engine.from_yaml(args.dialog)
    scene = _load_scene(engine, args.scene)
    session = engine.start(scene, locale=args.locale)
    with contextlib.ExitStack() as stack:
        log = stack.enter_context(Path(args.transcript).open("a", encoding="utf-8")) if args.transcript else None
        stack.callback(session.close)
        _converse(session, stdin, out, log)
    return 0


def _converse(session: Session, stdin: TextIO, out: TextIO, log: TextIO | None) -> None:
    def record(role: str, text: str, prompt: Prompt | None = None) -> None:
        if log is None:
            return
        entry: dict[str, Any] = {"time": time.time(), "role": role, "text": text}
        if prompt is not None:
            entry.update(kind=prompt.kind, state=prompt.state, candidates=prompt.candidates)
        log.write(json.dumps(entry) + "\n")
        log.flush()

    while True:
        prompt = session.prompt
        _show(prompt, out)
        record("engine", prompt.text, prompt)
        if session.finished:
            break
        print("> ", end="", file=out, flush=True)
        line = stdin.readline()
        if not line:  # end of input: the person left
            print(file=out)
            line = "quit"
        record("person", line.rstrip("\n"))
        session.answer(line.rstrip("\n"))
    result = session.result
    assert result is not None
    from .phrases import count_of

    record("result", json.dumps(result.to_dict()))
    print(f"[{result.outcome}, {count_of(result.questions, 'question', session.locale)}]", file=out)


def cmd_validate(args: argparse.Namespace, out: TextIO, err: TextIO) -> int:
    from .flow.load import load_flow

    status = 0
    for f in args.flows:
        try:
            spec = load_flow(f)
        except FlowError as exc:
            for problem in exc.problems:
                print(problem, file=err)
            status = 1
        else:
            print(f"{f}: ok (flow {spec.name!r}, {len(spec.states)} states)", file=out)
    return status


def cmd_test(args: argparse.Namespace, out: TextIO, err: TextIO) -> int:
    from .flow.script import conversations

    passed = failed = 0
    for f in args.scripts:
        try:
            todo = conversations(f)
        except ItrError as exc:
            failed += 1
            print(f"FAIL {exc}", file=err)
            continue
        for conversation in todo:
            try:
                report = conversation.run()
            except ItrError as exc:
                failed += 1
                print(f"FAIL {exc}", file=err)
            else:
                passed += 1
                print(f"ok   {f}: {report.name} ({report.turns} turns)", file=out)
    print(f"{passed} passed, {failed} failed", file=out)
    return 1 if failed else 0


def cmd_serve(args: argparse.Namespace, err: TextIO) -> int:
    import asyncio

    from .server import Server, serve_stdio, serve_tcp
    from .store import open_store

    if args.store is None:
        default_store().parent.mkdir(parents=True, exist_ok=True)
        args.store = str(default_store())
    server = Server(open_store(args.store), default_flow=args.flow, flow_dirs=_folders("--flows", args.flows) or None,
                    image_dirs=_folders("--images", args.images))
    if args.flow not in server.flow_names():
        raise ItrError(f"--flow {args.flow!r} is not among the flows served (known: {', '.join(server.flow_names())})")
    server.engine(args.flow)  # the default flow must load before any client comes
    if args.stdio:
        serve_stdio(server)
        return 0
    host, _, port_text = args.tcp.rpartition(":")
    host = host or "127.0.0.1"
    if not port_text.isdigit():
        raise ItrError(f"--tcp wants [HOST:]PORT, got {args.tcp!r}")
    if host not in ("127.0.0.1", "localhost", "::1"):
        print(f"itr serve: listening on {host}, not only this machine; the protocol has no authentication",
              file=err)

    def ready(port: int) -> None:
        print(f"itr serve: listening on {host}:{port} (store {args.store})", file=err, flush=True)

    try:
        asyncio.run(serve_tcp(server, host, int(port_text), ready=ready))
    except OSError as exc:
        raise ItrError(f"cannot listen on {host}:{port_text}: {exc.strerror or exc}") from exc
    return 0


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
        # the Textual app (tui/, installed as itr_tui), imported only for this command; mypy checks
        # tui/ on its own, but cannot map the package name onto that folder
        from itr_tui import main as tui_main  # type: ignore[import-not-found]

        status: int = tui_main(args_list[debug + 1:] + (["--debug"] if debug else []))
        return status
    args, extra = _parser().parse_known_args(args_list)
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
        print("interrupted", file=io.err)
        return 130


def _command(args: argparse.Namespace) -> str:
    return f"{args.command} {args.which}" if args.command == "bench" else str(args.command)


if __name__ == "__main__":
    sys.exit(main())
