"""``itr serve``: the JSON-lines protocol on stdin/stdout or TCP."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import Any, TextIO

from ..defaults import DEFAULT_DIALOG, DEFAULT_EXPIRE, IDLE, MAX_CONNECTIONS, REQUEST_TIMEOUT, STOP_GRACE, default_store
from ..errors import ItrError

__all__ = ["add_commands"]


def add_commands(sub: Any) -> None:
    serve = sub.add_parser("serve", help="the JSON-lines protocol for other robot stacks", description="Serve the "
                           "JSON-lines protocol (docs/protocol.md) on stdin/stdout or on a TCP port. Sessions are "
                           "kept in a store after every turn, so a restarted server continues them.")
    where = serve.add_mutually_exclusive_group(required=True)
    where.add_argument("--stdio", action="store_true", help="one request per line on stdin, replies on stdout")
    where.add_argument("--tcp", metavar="[HOST:]PORT", help="listen on HOST:PORT (HOST defaults to 127.0.0.1)")
    where.add_argument("--unix", metavar="PATH", help="listen on a Unix-domain socket at PATH (mode 0600: only "
                       "this user's processes can connect)")
    serve.add_argument("--store", help=f"SQLite file (default {_home(default_store())}, in the XDG state "
                       "directory), redis://HOST:PORT/DB for a shared Redis, or 'memory'")
    serve.add_argument("--flow", default=DEFAULT_DIALOG, help=f"flow for 'start' requests that name none (default "
                       f"{DEFAULT_DIALOG})")
    serve.add_argument("--flows", action="append", metavar="DIR", help="a folder of flows (NAME.yaml) clients may "
                       "name; repeat for several (default: the packaged flows). Clients name flows, never paths")
    serve.add_argument("--images", action="append", metavar="DIR", help="a folder clients may read images and "
                       "videos from by path; repeat for several (default: none; clients can send 'image_data' inline)")
    serve.add_argument("--token-file", metavar="FILE", help="require every TCP or Unix-socket connection to begin "
                       "with {\"op\": \"auth\", \"token\": ...} holding FILE's first line (default: the ITR_TOKEN "
                       "environment variable, if set; else no token)")
    serve.add_argument("--timeout", type=float, default=REQUEST_TIMEOUT, metavar="SECONDS", help="time limit of "
                       f"one request (default {REQUEST_TIMEOUT:g}); a slower one gets a 'timeout' reply and the "
                       "server goes on")
    serve.add_argument("--grace", type=float, default=STOP_GRACE, metavar="SECONDS", help="on SIGTERM or Ctrl+C, "
                       "the requests in progress get this long to finish and be answered (default "
                       f"{STOP_GRACE:g}); requests sent meanwhile get 'stopping'; a second signal stops at once")
    serve.add_argument("--max-connections", type=int, default=MAX_CONNECTIONS, metavar="N", help="TCP or Unix-socket "
                       f"connections kept at once (default {MAX_CONNECTIONS}); one more is told 'too_many' and closed")
    serve.add_argument("--idle", type=float, default=IDLE, metavar="SECONDS", help="close a connection that sends "
                       f"no whole request for this long (default {IDLE:g})")
    serve.add_argument("--expire", type=float, default=DEFAULT_EXPIRE, metavar="SECONDS", help="forget a stored "
                       f"session that has had no answer for this long (default {DEFAULT_EXPIRE:g}, a day; 0: never)")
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

    from ..serve import Limits, Server, open_store, read_token, serve_stdio, serve_tcp, serve_unix

    if not 0 < args.timeout <= 3600:
        args.usage("--timeout is a number of seconds above 0 and at most 3600")
    if not 0 <= args.grace <= 3600:
        args.usage("--grace is a number of seconds from 0 to 3600")
    if not 1 <= args.max_connections <= 100_000:
        args.usage("--max-connections is a whole number from 1 to 100000")
    if not 0 < args.idle <= 86_400:
        args.usage("--idle is a number of seconds above 0 and at most 86400")
    if not 0 <= args.expire <= 10**9:
        args.usage("--expire is a number of seconds from 0 (never) to 10^9")
    if args.store is not None and not args.store.strip():  # (it once made a file named 'memory' here)
        args.usage("--store names a SQLite file, a store URL or 'memory', not nothing")
    if args.store is None:
        default_store().parent.mkdir(parents=True, exist_ok=True)
        args.store = str(default_store())
    try:
        token = read_token(args.token_file)
    except (OSError, UnicodeDecodeError) as exc:
        raise ItrError(f"--token-file {args.token_file}: cannot read it ({exc})") from exc
    store = open_store(args.store, expire=args.expire)
    server = Server(store, default_flow=args.flow, flow_dirs=_folders("--flows", args.flows) or None,
                    image_dirs=_folders("--images", args.images))
    if args.flow not in server.flow_names():
        raise ItrError(f"--flow {args.flow!r} is not among the flows served (known: {', '.join(server.flow_names())})")
    server.engine(args.flow)  # the default flow must load before any client comes
    limits = Limits(max_connections=args.max_connections, idle=args.idle)
    try:
        if args.stdio:
            import signal

            serve_stdio(server, timeout=args.timeout, stop_signals=(signal.SIGTERM, signal.SIGINT))
        elif args.unix:
            _listen(lambda: serve_unix(server, args.unix, ready=lambda p: _ready(err, p, args, token),
                                       timeout=args.timeout, token=token, log=err, grace=args.grace,
                                       limits=limits), args.unix)
        else:
            host, port = _address(args.tcp)
            if host not in ("127.0.0.1", "localhost", "::1") and token is None:
                print(f"itr serve: listening on {host}, not only this machine, without a token: any host that "
                      "reaches the port can use it (give --token-file)", file=err)
            _listen(lambda: serve_tcp(server, host, port, ready=lambda p: _ready(err, f"{host}:{p}", args, token),
                                      timeout=args.timeout, token=token, log=err, grace=args.grace,
                                      limits=limits),
                    f"{host}:{port}")
    finally:
        from ..serve.workers import Workers

        still = Workers.wait(args.grace)  # requests answered at their time limit may still be at work
        store.close()  # SQLite: the log folded into the .db, so the file alone is a backup
    if still:  # in a native call (OpenCV) that cannot be stopped: end without the interpreter's
        print(f"itr serve: {still} request(s) still at work after the grace; ending now", file=err, flush=True)
        sys.stdout.flush()  # clean-up, which would abort ("terminate called without an active exception")
        os._exit(0)
    return 0


def _address(text: str) -> tuple[str, int]:
    host, _, port_text = text.rpartition(":")
    if not port_text.isdigit() or int(port_text) > 65535:
        raise ItrError(f"--tcp wants [HOST:]PORT, got {text!r}")
    return host or "127.0.0.1", int(port_text)


def _ready(err: TextIO, where: str, args: argparse.Namespace, token: str | None) -> None:
    auth = ", token required" if token else ""
    print(f"itr serve: listening on {where} (store {args.store}{auth})", file=err, flush=True)


def _listen(serve: Any, where: str) -> None:
    """Run ``serve()`` until SIGTERM or Ctrl+C, which cancel it: a clean stop (the requests in
    progress get their grace, then the store is closed and checkpointed); a second one stops at
    once. The signals go through the event loop (its wakeup fd), never as an exception raised
    wherever the main thread happens to be: that could break off a task half-way, and the
    loop then waited for that task for ever, and a signal the kernel handed to another thread
    was not seen until the loop next woke."""
    import asyncio
    import signal

    async def until_stopped() -> None:
        loop, task = asyncio.get_running_loop(), asyncio.current_task()
        assert task is not None
        for sig in (signal.SIGTERM, signal.SIGINT):
            loop.add_signal_handler(sig, task.cancel)
        try:
            await serve()
        except asyncio.CancelledError:
            return  # stopped by SIGTERM or Ctrl+C: only our handlers cancel this task

    try:
        asyncio.run(until_stopped())
    except OSError as exc:
        raise ItrError(f"cannot listen on {where}: {exc.strerror or exc}") from exc
