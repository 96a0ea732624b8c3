"""The ``itr`` command. Errors are one line on stderr (``--debug`` for a traceback)."""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, TextIO

from .cli_metrics import add_commands as add_metric_commands
from .cli_metrics import cmd_bench_clutter, cmd_bench_dialogue, cmd_clutter, cmd_reproduce, cmd_workload
from .cli_perception import add_commands as add_perception_commands
from .cli_perception import cmd_bench_perception, cmd_perceive, cmd_scenes
from .engine import Engine
from .errors import FlowError, ItrError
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
                     "[--backend NAME] [--ascii]")
    chat = sub.add_parser("chat", help="the dialogue on a plain terminal", description="Find an object by answering "
                          "the engine's questions on stdin/stdout. Type 'quit' to stop, 'repeat' to hear a question "
                          "again.")
    chat.add_argument("scene", metavar="IMAGE|SCENE.json", help="a scene JSON file (or an image, with a perception "
                      "backend installed)")
    chat.add_argument("--dialog", default="thesis", metavar="FLOW", help="flow file or packaged flow name "
                      "(default: thesis)")
    chat.add_argument("--locale", help="prompt language, if the flow has it (e.g. fr)")
    chat.add_argument("--transcript", metavar="FILE", help="append every turn to FILE as JSON lines")

    val = sub.add_parser("validate", help="check flow files", description="Check flow files; print "
                         "file:line:col: message for every problem. Exit 0 if all are valid, 1 if not.")
    val.add_argument("flows", nargs="+", metavar="FLOW.yaml")

    graph = sub.add_parser("graph", help="a flow as a Mermaid state diagram")
    graph.add_argument("flow", metavar="FLOW.yaml")
    graph.add_argument("--exits", action="store_true", help="also draw the nomatch/quit/max_questions exits")

    test = sub.add_parser("test", help="run scripted conversations", description="Run scripted conversation "
                          "files (the flow format's test syntax); exit 1 if any fails.")
    test.add_argument("scripts", nargs="+", metavar="SCRIPT.yaml")

    bench = sub.add_parser("bench", help="benchmarks, printed as tables")
    bench.add_argument("which", choices=["engine", "perception", "clutter", "dialogue", "serve"], help="engine: "
                       "memory per session and time per turn; perception: every backend scored on generated scenes; "
                       "clutter: Feature Congestion time per image; dialogue: questions of the thesis order, "
                       "information gain and the exact optimum; serve: concurrent sessions over TCP")
    bench.add_argument("--sessions", type=int, help="engine: live sessions (default 10000); serve: "
                       "concurrent TCP sessions (default 200)")
    bench.add_argument("--store", help="serve: the server's store (default: a temporary SQLite file)")
    bench.add_argument("--scenes", type=int, default=100, help="perception: scenes per set; clutter: images per "
                       "size (default 100)")
    bench.add_argument("--seed", type=int, help="first seed (default 10000 for perception and clutter, 20000 for "
                       "dialogue; the tests use seeds below them)")
    bench.add_argument("--backend", help="perception: comma-separated backends (default: all installed)")
    bench.add_argument("--draw", metavar="DIR", help="perception: write pictures of the failures to DIR")
    bench.add_argument("--noise", type=float, default=0.0, help="dialogue: chance that each simulated answer is "
                       "wrong (default 0)")
    bench.add_argument("--plot", metavar="OUT.png", help="dialogue: draw mean questions against objects")
    bench.add_argument("--reference", metavar="PYTHON", help="clutter: also time visual-clutter 1.0.7 in this "
                       "interpreter (a separate virtual environment; never install it in the project's)")
    bench.add_argument("--photos", metavar="LABELS.yaml", help="perception: also score hand-labelled photos "
                       "(e.g. tests/data/fc_reference/lego_labels.yaml)")
    bench.add_argument("--dialog", metavar="FLOW", help="engine: the flow (default thesis); serve: the flow "
                       "(default adaptive)")
    bench.add_argument("--json", action="store_true", help="one JSON document on stdout")
    serve = sub.add_parser("serve", help="the JSON-lines protocol for other robot stacks", description="Serve the "
                           "JSON-lines protocol (docs/protocol.md) on stdin/stdout or on a TCP port. Sessions are "
                           "kept in a store after every turn, so a restarted server continues them.")
    where = serve.add_mutually_exclusive_group(required=True)
    where.add_argument("--stdio", action="store_true", help="one request per line on stdin, replies on stdout")
    where.add_argument("--tcp", metavar="[HOST:]PORT", help="listen on HOST:PORT (HOST defaults to 127.0.0.1)")
    serve.add_argument("--store", default="itr-sessions.db", help="SQLite file (default itr-sessions.db), "
                       "redis://HOST:PORT/DB for a shared Redis, or 'memory'")
    serve.add_argument("--flow", default="thesis", help="flow for 'start' requests that name none (default thesis)")
    add_perception_commands(sub)
    add_metric_commands(sub)
    return p


def _load_scene(engine: Engine, ref: str) -> Scene:
    if ref.lower().endswith(".json"):
        return Scene.load(ref)
    return engine.perceive(ref)


def _show(prompt: Prompt, out: TextIO) -> None:
    for message in prompt.messages:
        print(message, file=out)
    print(prompt.text, file=out)


def cmd_chat(args: argparse.Namespace, stdin: TextIO, out: TextIO) -> int:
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
    record("result", json.dumps(result.to_dict()))
    print(f"[{result.outcome}, {result.questions} questions]", file=out)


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
    from .flow.script import run_script

    failed = 0
    for f in args.scripts:
        try:
            report = run_script(f)
        except ItrError as exc:
            failed += 1
            print(f"FAIL {exc}", file=err)
        else:
            print(f"ok   {f}: {report.name} ({report.turns} turns)", file=out)
    print(f"{len(args.scripts) - failed} passed, {failed} failed", file=out)
    return 1 if failed else 0


#: Each benchmark's defaults for the options it shares with the others.
BENCH_DEFAULTS: dict[str, dict[str, Any]] = {
    "engine": {"dialog": "thesis", "sessions": 10_000},
    "perception": {"seed": 10_000},
    "clutter": {"seed": 10_000},
    "dialogue": {"seed": 20_000},
    "serve": {"dialog": "adaptive", "sessions": 200},
}


def cmd_bench(args: argparse.Namespace, out: TextIO) -> int:
    from .bench import bench_engine

    for name, value in BENCH_DEFAULTS[args.which].items():
        if getattr(args, name) is None:
            setattr(args, name, value)
    if args.which == "perception":
        return cmd_bench_perception(args, out)
    if args.which == "clutter":
        return cmd_bench_clutter(args, out)
    if args.which == "dialogue":
        return cmd_bench_dialogue(args, out)
    if args.which == "serve":
        from .serve_bench import bench_serve

        report = bench_serve(args.sessions, flow=args.dialog, store=args.store)
        if args.json:
            print(json.dumps(report), file=out)
        else:
            lat = report["latency_ms"]
            print(f"{report['sessions']} concurrent sessions over TCP ({report['flow']}, {report['store']} store): "
                  f"{report['requests']} requests ({report['turns']} answers) in {report['seconds']} s = "
                  f"{report['requests_per_second']} requests/s; latency p50 {lat['p50']} ms, p99 {lat['p99']} ms, "
                  f"max {lat['max']} ms; outcomes {report['outcomes']}", file=out)
        return 0
    result = bench_engine(args.dialog, sessions=args.sessions)
    if args.json:
        print(json.dumps(result), file=out)
        return 0
    rows = [("flow", result["flow"]), ("live sessions", result["live_sessions"]),
            ("memory per session", f"{result['bytes_per_session'] / 1024:.1f} KiB"),
            ("turns", result["turns"]), ("time per turn (mean)", f"{result['us_per_turn_mean']} us"),
            ("time per turn (p50 / p99)", f"{result['us_per_turn_p50']} / {result['us_per_turn_p99']} us"),
            ("turns per second", result["turns_per_second"]), ("outcomes", result["outcomes"])]
    width = max(len(k) for k, _ in rows)
    for k, v in rows:
        print(f"{k:<{width}}  {v}", file=out)
    return 0


def cmd_serve(args: argparse.Namespace, err: TextIO) -> int:
    import asyncio

    from .server import Server, serve_stdio, serve_tcp
    from .store import open_store

    server = Server(open_store(args.store), default_flow=args.flow)
    if args.stdio:
        serve_stdio(server)
        return 0
    host, _, port_text = args.tcp.rpartition(":")
    host = host or "127.0.0.1"
    if not port_text.isdigit():
        raise ItrError(f"itr serve: --tcp wants [HOST:]PORT, got {args.tcp!r}")
    if host not in ("127.0.0.1", "localhost", "::1"):
        print(f"itr serve: listening on {host}, not only this machine; the protocol has no authentication",
              file=err)

    def ready(port: int) -> None:
        print(f"itr serve: listening on {host}:{port} (store {args.store})", file=err, flush=True)

    try:
        asyncio.run(serve_tcp(server, host, int(port_text), ready=ready))
    except OSError as exc:
        raise ItrError(f"itr serve: cannot listen on {host}:{port_text}: {exc.strerror or exc}") from exc
    return 0


def main(argv: Sequence[str] | None = None, *, stdin: TextIO | None = None, stdout: TextIO | None = None,
         stderr: TextIO | None = None) -> int:
    stdin, out, err = stdin or sys.stdin, stdout or sys.stdout, stderr or sys.stderr
    args_list = list(sys.argv[1:] if argv is None else argv)
    if args_list[:1] == ["tui"]:
        import importlib

        tui_main: Callable[[list[str]], int] = importlib.import_module("itr_tui").main  # the app lives in tui/
        return tui_main(args_list[1:])
    args = _parser().parse_args(argv)
    try:
        if args.command == "chat":
            return cmd_chat(args, stdin, out)
        if args.command == "validate":
            return cmd_validate(args, out, err)
        if args.command == "graph":
            from .flow.load import load_flow
            from .graph import mermaid

            print(mermaid(load_flow(args.flow), exits=args.exits), end="", file=out)
            return 0
        if args.command == "test":
            return cmd_test(args, out, err)
        if args.command == "perceive":
            return cmd_perceive(args, out)
        if args.command == "scenes":
            return cmd_scenes(args, out)
        if args.command == "serve":
            return cmd_serve(args, err)
        if args.command == "workload":
            return cmd_workload(args, out)
        if args.command == "clutter":
            return cmd_clutter(args, out, err)
        if args.command == "reproduce":
            return cmd_reproduce(args, out)
        return cmd_bench(args, out)
    except ItrError as exc:
        if args.debug:
            raise
        text = str(exc)
        print(text if isinstance(exc, FlowError) else f"itr {args.command}: {text}", file=err)
        return 1
    except KeyboardInterrupt:
        print("interrupted", file=err)
        return 130


if __name__ == "__main__":
    sys.exit(main())
