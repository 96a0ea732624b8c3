"""``itr validate`` and ``itr graph``: flow files checked, and drawn as Mermaid diagrams."""

from __future__ import annotations

import argparse
from typing import Any, TextIO

from ..errors import FlowError

__all__ = ["add_commands"]


def add_commands(sub: Any) -> None:
    val = sub.add_parser("validate", help="check flow files", description="Check flow files; print "
                         "file:line:col: message for every problem. Exit 0 if all are valid, 1 if not.")
    val.add_argument("flows", nargs="+", metavar="FLOW", help="a flow file, or a packaged flow's name (thesis)")
    val.set_defaults(func=lambda args, io: cmd_validate(args, io.out, io.err))

    graph = sub.add_parser("graph", help="a flow as a Mermaid state diagram", description=(
        "Print a flow's states and transitions as a Mermaid state diagram (paste it into a Markdown "
        "file, or into mermaid.live, to see it drawn)."))
    graph.add_argument("flow", metavar="FLOW", help="a flow file, or a packaged flow's name (thesis)")
    graph.add_argument("--exits", action="store_true", help="also draw the nomatch/quit/max_questions/empty exits")
    graph.set_defaults(func=lambda args, io: cmd_graph(args, io.out))



def cmd_validate(args: argparse.Namespace, out: TextIO, err: TextIO) -> int:
    from ..flow.load import load_flow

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


def cmd_graph(args: argparse.Namespace, out: TextIO) -> int:
    from ..flow.graph import mermaid
    from ..flow.load import load_flow

    print(mermaid(load_flow(args.flow), exits=args.exits), end="", file=out)
    return 0
