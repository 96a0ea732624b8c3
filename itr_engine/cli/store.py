"""``itr store check``, ``backup`` and ``purge``: the session store of ``itr serve``, looked after.
``purge`` works on every store (it is in the store protocol); ``check`` and ``backup`` are
SQLite's own."""

from __future__ import annotations

import argparse
import json
from typing import Any, TextIO

from ..defaults import DEFAULT_EXPIRE, default_store
from ..errors import ItrError

__all__ = ["add_commands"]


def add_commands(sub: Any) -> None:
    store = sub.add_parser("store", help="check, back up or purge the session store of 'itr serve'",
                           description="Look after the session store of 'itr serve' (default: the SQLite file in "
                           "the XDG state directory). 'check' and 'backup' take a SQLite store, 'purge' any store "
                           "'itr serve --store' opens. A server stopped cleanly folds its write-ahead log into the "
                           ".db file; 'backup' makes a consistent copy even while servers run.")
    which = store.add_subparsers(dest="which", metavar="ACTION", required=True)
    check = which.add_parser("check", help="integrity check, sessions stored and readable",
                             description="SQLite's integrity check, then every record read in full and resumed as "
                             "'itr serve' would (its flow served, its snapshot and scene checked): 'readable' means "
                             "a server can continue it. The others are counted by the error a server would give. "
                             "Exit 1 if any is not readable.")
    check.add_argument("--store", help="the SQLite file (default: the state directory's)")
    check.add_argument("--flows", action="append", metavar="DIR", help="the flow folders the servers serve, as "
                       "'itr serve --flows' (default: the packaged flows)")
    check.add_argument("--json", action="store_true", help="one JSON document on stdout")
    check.set_defaults(func=lambda args, io: cmd_check(args, io.out))
    backup = which.add_parser("backup", help="a consistent copy into a new SQLite file")
    backup.add_argument("dest", metavar="DEST.db", help="the new file (it must not exist)")
    backup.add_argument("--store", help="the SQLite file (default: the state directory's)")
    backup.set_defaults(func=lambda args, io: cmd_backup(args, io.out))
    purge = which.add_parser("purge", help="remove the sessions that have had no answer for --expire seconds")
    purge.add_argument("--store", metavar="URL", help="the store, as 'itr serve --store' names it (default: the state "
                       "directory's SQLite file)")
    purge.add_argument("--expire", type=float, default=DEFAULT_EXPIRE, metavar="SECONDS", help="idle time after "
                       f"which a session is removed (default {DEFAULT_EXPIRE:g}, as 'itr serve'; Redis expires "
                       "sessions itself)")
    purge.set_defaults(func=lambda args, io: cmd_purge(args, io.out))


#: What to do instead of ``check``/``backup`` on a store of another scheme than SQLite.
_ELSEWHERE = {"redis": "use Redis's own BGSAVE / redis-check-rdb", "rediss": "use Redis's own BGSAVE / redis-check-rdb",
              "unix": "use Redis's own BGSAVE / redis-check-rdb",
              "memory": "a memory store lives only inside its server's process: there is nothing on disk to "
                        "check or copy"}


_DONE = {"check": "checked", "backup": "backed up"}


def _open(spec: str | None, expire: float | None = None, *, doing: str) -> Any:

    from ..serve import SQLiteStore, sqlite_path, store_scheme

    scheme = store_scheme(spec) if spec is not None else "sqlite"
    if scheme != "sqlite":
        raise ItrError(f"only a SQLite store is {_DONE.get(doing, doing)} here, not a {scheme} store; "
                       f"{_ELSEWHERE.get(scheme, 'use the tools of the store plug-in ' + repr(scheme))} "
                       "('itr store purge' works on every store)")
    path = sqlite_path(spec) if spec else default_store()
    if not path.is_file():
        raise ItrError(f"{path}: no session store there (give --store FILE)")
    return SQLiteStore(path, expire=expire)


def _given(args: argparse.Namespace) -> None:
    """A usage error for ``--store ''``: it names no store (it once opened a file named ``memory``)."""
    if args.store is not None and not args.store.strip():
        args.usage("--store names a SQLite file, a store URL or 'memory', not nothing")


def cmd_check(args: argparse.Namespace, out: TextIO) -> int:
    _given(args)
    from ..serve import Server
    from .serve import _folders

    server = Server(flow_dirs=_folders("--flows", args.flows) or None)  # its flows, to resume each session with
    store = _open(args.store, doing="check")
    try:
        report = store.check(lambda sid, record: server.sessions.revive(record, 1, sid))
    finally:
        store.close()
    if args.json:
        print(json.dumps(report), file=out)
    else:
        print(f"{report['store']}: integrity {report['integrity']}; {report['sessions']} sessions, "
              f"{report['readable']} readable", file=out)
        for code, n in sorted(report["problems"].items()):
            print(f"  {n} {code}: first {report['first'][code]}", file=out)
    return 0 if report["integrity"] == "ok" and report["readable"] == report["sessions"] else 1


def cmd_backup(args: argparse.Namespace, out: TextIO) -> int:
    _given(args)
    store = _open(args.store, doing="backup")
    try:
        n = store.backup(args.dest)
    finally:
        store.close()
    print(f"{args.dest}: {n} sessions backed up from {store.path} (restore: stop the servers, put the file in "
          "place of the store, start them)", file=out)
    return 0


def cmd_purge(args: argparse.Namespace, out: TextIO) -> int:
    _given(args)
    if not 0 < args.expire <= 10**9:
        args.usage("--expire is a number of seconds above 0 and at most 10^9")
    from ..serve import open_store, store_scheme

    if args.store is None or store_scheme(args.store) == "sqlite":
        store = _open(args.store, args.expire, doing="purge")  # a missing file is said, not made
        where = str(store.path)
    else:
        # named by its scheme, not its URL: a URL may hold a password
        store, where = open_store(args.store, expire=args.expire), store_scheme(args.store)
    try:
        gone = store.purge()
    finally:
        store.close()
    print(f"{where}: {gone} sessions with no answer for {args.expire:g} s removed", file=out)
    return 0
