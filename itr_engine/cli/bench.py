"""``itr bench NAME``: one subparser per benchmark, each with only the options it uses (an
option a benchmark does not use is a usage error, not silently ignored)."""

from __future__ import annotations

import argparse
import json
from typing import Any, TextIO

from ..defaults import DEFAULT_DIALOG

__all__ = ["add_commands"]

SEED_NOTE = "the tests use seeds below it"


def add_commands(sub: Any) -> None:
    from .metrics import cmd_bench_clutter, cmd_bench_dialogue
    from .perception import cmd_bench_perception

    bench = sub.add_parser("bench", help="benchmarks, printed as tables", description="Benchmarks, printed as "
                           "tables ('itr bench NAME --help' for each one's options).")
    which = bench.add_subparsers(dest="which", metavar="NAME", required=True)

    def add(name: str, help_text: str, func: Any) -> argparse.ArgumentParser:
        p: argparse.ArgumentParser = which.add_parser(name, help=help_text, description=help_text[0].upper() +
                                                      help_text[1:] + ".")
        p.add_argument("--json", action="store_true", help="one JSON document on stdout")
        p.set_defaults(func=lambda args, io: func(args, io.out))
        return p

    e = add("engine", "memory per live session and time per turn, a simulated person answering", cmd_bench_engine)
    e.add_argument("--sessions", type=int, default=10_000, help="live sessions (default 10000)")
    e.add_argument("--dialog", default="thesis", metavar="FLOW", help="the flow (default thesis)")

    p = add("perception", "every perception backend scored on generated scenes (and labelled photos)",
            cmd_bench_perception)
    p.add_argument("--scenes", type=int, default=100, help="scenes per set (default 100)")
    p.add_argument("--seed", type=int, default=10_000, help=f"first seed (default 10000; {SEED_NOTE})")
    p.add_argument("--backend", help="comma-separated backends (default: all installed)")
    p.add_argument("--draw", metavar="DIR", help="write pictures of the failures to DIR")
    p.add_argument("--photos", metavar="LABELS.yaml", help="also score hand-labelled photos "
                   "(e.g. tests/data/fc_reference/lego_labels.yaml)")

    c = add("clutter", "Feature Congestion time per image, against visual-clutter with --reference",
            cmd_bench_clutter)
    c.add_argument("--scenes", type=int, default=100, help="images per size (default 100)")
    c.add_argument("--seed", type=int, default=10_000, help=f"first seed (default 10000; {SEED_NOTE})")
    c.add_argument("--reference", metavar="PYTHON", help="also time visual-clutter 1.0.7 in this interpreter (a "
                   "separate virtual environment; never install it in the project's)")

    d = add("dialogue", "questions of the thesis order, information gain and the exact optimum", cmd_bench_dialogue)
    d.add_argument("--scenes", type=int, default=100, help="scenes (default 100)")
    d.add_argument("--seed", type=int, default=20_000, help=f"first seed (default 20000; {SEED_NOTE})")
    d.add_argument("--noise", type=float, default=0.0, help="chance that each simulated answer is wrong (default 0)")
    d.add_argument("--plot", metavar="OUT.png", help="draw mean questions against objects")

    u = add("startup", "the wall time of whole commands, each against a bare Python start-up in the same run",
            cmd_bench_startup)
    u.add_argument("--runs", type=int, default=10, help="launches of each command (default 10)")

    s = add("serve", "concurrent sessions over TCP against a real server", cmd_bench_serve)
    s.add_argument("--sessions", type=int, default=200, help="concurrent TCP sessions (default 200)")
    s.add_argument("--store", help="the server's store (default: a temporary SQLite file)")
    s.add_argument("--dialog", default=DEFAULT_DIALOG, metavar="FLOW", help=f"the flow (default {DEFAULT_DIALOG})")


def cmd_bench_serve(args: argparse.Namespace, out: TextIO) -> int:
    from ..bench.serve import bench_serve

    report = bench_serve(args.sessions, flow=args.dialog, store=args.store)
    if args.json:
        print(json.dumps(report), file=out)
        return 0
    lat = report["latency_ms"]
    print(f"{report['sessions']} concurrent sessions over TCP ({report['flow']}, {report['store']} store): "
          f"{report['requests']} requests ({report['turns']} answers) in {report['seconds']} s = "
          f"{report['requests_per_second']} requests/s; latency p50 {lat['p50']} ms, p99 {lat['p99']} ms, "
          f"max {lat['max']} ms; outcomes {report['outcomes']}", file=out)
    return 0


def cmd_bench_startup(args: argparse.Namespace, out: TextIO) -> int:
    from ..bench.startup import bench_startup

    report = bench_startup(runs=args.runs)
    if args.json:
        print(json.dumps(report), file=out)
        return 0
    print(f"whole processes, median of {report['runs']} launches each (Python {report['python']}):", file=out)
    width = max(len(k) for k in report["commands"])
    for name, row in report["commands"].items():
        print(f"  {name:<{width}}  {row['median_s'] * 1000:7.0f} ms  (min {row['min_s'] * 1000:.0f})  "
              f"{row['x_python']:5.2f} x python", file=out)
    return 0


def cmd_bench_engine(args: argparse.Namespace, out: TextIO) -> int:
    from ..bench.engine import bench_engine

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
