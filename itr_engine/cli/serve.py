"""``itr serve``: the JSON-lines protocol on stdin/stdout or TCP."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any, TextIO

from ..defaults import DEFAULT_DIALOG, default_store
from ..errors import ItrError

__all__ = ["add_commands"]


def add_commands(sub: Any) -> None:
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


def cmd_serve(args: argparse.Namespace, err: TextIO) -> int:
    import asyncio

    from ..serve.server import Server, serve_stdio, serve_tcp
    from ..serve.store import open_store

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
