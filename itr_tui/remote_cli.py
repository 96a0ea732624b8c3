"""``itr tui --connect``: the options that make the app the screen of a running robot."""

from __future__ import annotations

import argparse
from typing import Any

from itr_engine import ItrError

__all__ = ["remote_app", "remote_options"]


def remote_options(p: argparse.ArgumentParser) -> None:
    group = p.add_argument_group("a running robot's server (itr serve; docs/remote.md)")
    group.add_argument("--connect", metavar="URL", help="tcp://HOST:PORT or unix:PATH of an itr serve: the dialogue "
                       "runs there (the store is the truth); with IMAGE|SCENE.json, a session is started there")
    group.add_argument("--session", metavar="ID|newest", help="with --connect: attach to this session of the "
                       "server's (newest: the open one written last), and answer it from here")
    group.add_argument("--token-file", metavar="FILE", help="with --connect: the server's token (the file's first "
                       "line; default the ITR_TOKEN environment variable)")


def remote_app(p: argparse.ArgumentParser, args: argparse.Namespace, options: dict[str, Any]) -> Any:
    """The app on the server ``args.connect`` names (usage errors through ``p``)."""
    from itr_engine.serve import read_token

    from .remote import ATTACH, Link, Remote
    from .remote_app import RemoteApp

    if args.session and args.source:
        p.error("give --session ID|newest to attach, or an IMAGE|SCENE.json to start a session, not both")
    if args.camera is not None:
        p.error("--camera is the robot's with --connect: the server reads its own cameras")
    try:
        token = read_token(args.token_file)
    except (OSError, UnicodeDecodeError) as exc:
        raise ItrError(f"--token-file {args.token_file}: cannot read it ({exc})") from exc
    flow = args.dialog if "--dialog" in _given(p, args) else None
    remote = Remote(Link(args.connect, token), attach=args.session, flow=flow, locale=args.locale)
    return RemoteApp(ATTACH if args.session else args.source, remote, **options)


def _given(p: argparse.ArgumentParser, args: argparse.Namespace) -> set[str]:
    """The options whose value differs from their default (given on the command line)."""
    return {a.option_strings[0] for a in p._actions if a.option_strings and a.dest != "help"
            and getattr(args, a.dest, None) != a.default}
