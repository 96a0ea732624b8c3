"""``itr store check`` and ``itr store backup``: the session store of ``itr serve``, looked after."""

from __future__ import annotations

import argparse
import json
from typing import Any, TextIO

from ..defaults import DEFAULT_EXPIRE, default_store
from ..errors import ItrError

__all__ = ["add_commands"]


def add_commands(sub: Any) -> None:
    store = sub.add_parser("store", help="check, back up or purge the session store of 'itr serve'",
                           description="Look after the SQLite session store of 'itr serve' (default: the one in "
                           "the XDG state directory). A server stopped cleanly folds its write-ahead log into the "
                           ".db file; 'backup' makes a consistent copy even while servers run.")
    which = store.add_subparsers(dest="which", metavar="ACTION", required=True)
    check = which.add_parser("check", help="integrity check, sessions stored and readable")
    check.add_argument("--store", help="the SQLite file (default: the state directory's)")
    check.add_argument("--json", action="store_true", help="one JSON document on stdout")
    check.set_defaults(func=lambda args, io: cmd_check(args, io.out))
    backup = which.add_parser("backup", help="a consistent copy into a new SQLite file")
    backup.add_argument("dest", metavar="DEST.db", help="the new file (it must not exist)")
    backup.add_argument("--store", help="the SQLite file (default: the state directory's)")
    backup.set_defaults(func=lambda args, io: cmd_backup(args, io.out))
    purge = which.add_parser("purge", help="remove the sessions that have had no answer for --expire seconds")
    purge.add_argument("--store", help="the SQLite file (default: the state directory's)")
    purge.add_argument("--expire", type=float, default=DEFAULT_EXPIRE, metavar="SECONDS", help="idle time after "
                       f"which a session is removed (default {DEFAULT_EXPIRE:g}, as 'itr serve'; Redis expires "
                       "sessions itself)")
    purge.set_defaults(func=lambda args, io: cmd_purge(args, io.out))


def _open(spec: str | None, expire: float | None = None) -> Any:
    from pathlib import Path

    from ..serve import SQLiteStore, store_scheme

    if spec is not None and store_scheme(spec) != "sqlite":
        raise ItrError(f"only a SQLite store is checked or backed up here, not a {store_scheme(spec)} store; for Redis "
                       "use its own BGSAVE / redis-check-rdb")
    path = Path(spec.removeprefix("sqlite://")) if spec else default_store()
    if not path.is_file():
        raise ItrError(f"{path}: no session store there (give --store FILE)")
    return SQLiteStore(path, expire=expire)


def cmd_check(args: argparse.Namespace, out: TextIO) -> int:
    store = _open(args.store)
    try:
        report = store.check()
    finally:
        store.close()
    if args.json:
        print(json.dumps(report), file=out)
    else:
        print(f"{report['store']}: integrity {report['integrity']}; {report['sessions']} sessions, "
              f"{report['readable']} readable", file=out)
    return 0 if report["integrity"] == "ok" and report["readable"] == report["sessions"] else 1


def cmd_backup(args: argparse.Namespace, out: TextIO) -> int:
    store = _open(args.store)
    try:
        n = store.backup(args.dest)
    finally:
        store.close()
    print(f"{args.dest}: {n} sessions backed up from {store.path} (restore: stop the servers, put the file in "
          "place of the store, start them)", file=out)
    return 0


def cmd_purge(args: argparse.Namespace, out: TextIO) -> int:
    if not 0 < args.expire <= 10**9:
        args.usage("--expire is a number of seconds above 0 and at most 10^9")
    store = _open(args.store, args.expire)
    try:
        gone = store.purge()
    finally:
        store.close()
    print(f"{store.path}: {gone} sessions with no answer for {args.expire:g} s removed", file=out)
    return 0
