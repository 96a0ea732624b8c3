"""``itr web``: the app in a web browser, with textual-serve (the ``web`` extra).

Each page that connects gets its own ``itr tui`` process (textual-serve's web driver), run
with the options ``itr web`` was given (``--connect tcp://ROBOT:PORT --session newest``: the
screen of a running robot). The page is this module's own template (``page/``): it loads the
script, the style sheet and the font from this server only (textual-serve's template links a
web font from a public CDN), and picks a font size that gives at least 48 cells across.

Loopback (127.0.0.1) by default. Listening beyond loopback needs a token: ``--token-file``,
else ``ITR_WEB_TOKEN``, else one is made and printed in the page's URL; a page opened without
it asks for it, and the websocket is refused without it. ``--no-token`` serves without one,
with a warning.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import hmac
import os
import secrets
import shlex
import signal
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

__all__ = ["FILES", "end_with_page", "main", "on_page"]

LOOPBACK = ("127.0.0.1", "localhost", "::1")
ANY = ("0.0.0.0", "::", "")  # every address of the machine: any Host, but the page's Origin must be it
COLUMNS = 48  # cells across the page at least (the app's compact layout works from 40)
PAGE = Path(__file__).parent / "page"
#: The environment variable that tells a page's app the folder it may open files of ("": none).
FILES = "ITR_WEB_FILES"


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="itr web", description="The terminal app in a web browser (textual-serve): "
                                "each page runs its own 'itr tui' with the TUI options given here, e.g. "
                                "--connect tcp://ROBOT:8765 --session newest. Loopback unless --host says otherwise.",
                                epilog="Any other option is passed to itr tui (itr tui --help lists them).")
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1: this machine only)")
    p.add_argument("--port", type=int, default=8000, help="port (default 8000; 0 picks a free one)")
    p.add_argument("--web-token-file", metavar="FILE", help="the page's token: the file's first line (default "
                   "ITR_WEB_TOKEN; beyond loopback without either, one is made and printed in the URL)")
    p.add_argument("--no-token", action="store_true", help="serve beyond loopback without a token (a warning)")
    p.add_argument("--files", metavar="DIR", help="the folder whose files a page may open (o, Ctrl+O); "
                   "by default none: a visitor must not read the files of this machine")
    p.add_argument("--font-size", type=int, default=16, metavar="PX", help="the largest font size (default 16)")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    p = _parser()
    args, tui_args = p.parse_known_args(list(sys.argv[1:] if argv is None else argv))
    if not 0 <= args.port <= 65535:
        p.error("--port is 0-65535")
    try:
        from textual_serve.server import Server as _Check  # noqa: F401
    except ModuleNotFoundError:
        print("itr web: needs textual-serve: pip install 'itr_engine[web]' (make setup installs it)", file=sys.stderr)
        return 1
    _check(tui_args)
    if args.files is not None and not Path(args.files).is_dir():
        p.error(f"--files {args.files}: not a folder")
    os.environ[FILES] = str(Path(args.files).resolve()) if args.files else ""  # (each page's app reads it)
    token = _token(args, p)
    if args.host not in LOOPBACK and token is None:
        print(f"itr web: listening on {args.host}, not only this machine, without a token: anyone who reaches the "
              "port can use the app (leave out --no-token)", file=sys.stderr)
    command = shlex.join([sys.executable, "-m", "itr_engine.cli", "tui", *tui_args])
    server = _server_class()(command, host=args.host, port=args.port, token=token, font_size=args.font_size)
    asyncio.run(server.run())
    return 0


def on_page() -> bool:
    """Whether this ``itr tui`` is the app of a page (textual-serve's web driver)."""
    return os.environ.get("TEXTUAL_DRIVER", "").endswith(":WebDriver")


def end_with_page(app: Any) -> None:
    """End ``app`` when its page goes: textual-serve's web driver stops reading when its standard
    input ends (the websocket closed, ``itr web`` stopped or killed) but leaves the app running,
    for ever. A daemon thread waits for the pipe's hang-up (without reading from it) and exits
    the app."""
    import select
    import threading

    def watch() -> None:
        poll = select.poll()
        poll.register(sys.__stdin__.fileno() if sys.__stdin__ else 0, select.POLLHUP)
        while not poll.poll(1000):  # (POLLHUP, POLLERR and POLLNVAL are always reported)
            pass
        with contextlib.suppress(RuntimeError):  # ("App is not running": it has ended already)
            app.call_from_thread(app.exit)

    threading.Thread(target=watch, name="itr-web-page", daemon=True).start()


def _check(tui_args: list[str]) -> None:
    """The TUI options, checked now (each page's app would only end with the error)."""
    from itr_engine import ItrError

    from .launch import parser
    from .remote import parse_url

    tui = parser()
    tui.prog = "itr web"
    checked = tui.parse_args(tui_args)
    if checked.connect:
        try:
            parse_url(checked.connect)
        except ItrError as exc:
            tui.error(str(exc))


def _token(args: argparse.Namespace, p: argparse.ArgumentParser) -> str | None:
    if args.web_token_file:
        try:
            lines = Path(args.web_token_file).read_text("utf-8").strip().splitlines()
        except (OSError, UnicodeDecodeError) as exc:
            p.error(f"--web-token-file {args.web_token_file}: cannot read it ({exc})")
        if not lines or not lines[0].strip():
            p.error(f"--web-token-file {args.web_token_file}: its first line is empty")
        return lines[0].strip()
    if os.environ.get("ITR_WEB_TOKEN", "").strip():
        return os.environ["ITR_WEB_TOKEN"].strip()
    if args.host in LOOPBACK or args.no_token:
        return None
    return secrets.token_urlsafe(18)


def _server_class() -> Any:
    """textual-serve's server with this module's page, a token, and the port it bound said
    (imported here: aiohttp and jinja2 only for ``itr web``)."""
    import aiohttp_jinja2
    import jinja2
    from aiohttp import web
    from textual_serve.server import Server

    class WebServer(Server):
        def __init__(self, command: str, *, host: str, port: int, token: str | None, font_size: int) -> None:
            import textual_serve

            super().__init__(command, host=host, port=port, title="itr: which one do you mean?",
                             statics_path=Path(textual_serve.__file__).parent / "static", templates_path=PAGE)
            self.token = token
            self.font_size = font_size
            self.bound = port  # the port bound (known once it listens, with --port 0)
            self.pages: set[asyncio.Task[Any]] = set()  # the websockets open, each running a page's app

        def _foreign(self, request: web.Request) -> str | None:
            """Why a request is not from this server's own page (None: it is): its Host is not
            the address listened on (a name another site resolves here, DNS rebinding), or the
            browser says (Origin) that another site's page sent it."""
            host = request.host
            own = {f"{self.host}:{self.bound}", f"[{self.host}]:{self.bound}"}
            if self.host in LOOPBACK:
                own |= {f"{h}:{self.bound}" for h in ("127.0.0.1", "localhost", "[::1]")}
            if self.host not in ANY and host not in own:
                return f"Host {host!r} is not this server's address"
            origin = request.headers.get("Origin")
            if origin is not None and origin not in (f"http://{host}", f"https://{host}"):
                return f"a page of {origin} is not this server's"
            return None

        def _refuse(self, request: web.Request, why: str) -> web.HTTPForbidden:
            print(f"itr web: refused {request.path} from {request.remote}: {why}", file=sys.stderr, flush=True)
            return web.HTTPForbidden(text=f"itr web: {why}")

        def _allowed(self, given: str | None) -> bool:
            if self.token is None:
                return True
            return given is not None and hmac.compare_digest(given.encode(), self.token.encode())

        async def _make_app(self) -> web.Application:
            app = web.Application()
            aiohttp_jinja2.setup(app, loader=jinja2.FileSystemLoader(self.templates_path))
            app.add_routes([web.get("/", self.handle_index), web.get("/ws/{token}", self.handle_socket),
                            web.static("/static", self.statics_path)])
            return app

        async def handle_index(self, request: web.Request) -> web.StreamResponse:
            from urllib.parse import quote

            if (why := self._foreign(request)) is not None:
                raise self._refuse(request, why)
            given = request.query.get("token")
            ask = not self._allowed(given)
            size = request.query.get("fontsize", "")
            context = {"title": self.title, "ask": ask, "wrong": ask and given is not None,
                       "font_size": int(size) if size.isdigit() and 6 <= int(size) <= 64 else self.font_size,
                       "columns": COLUMNS,
                       "host": request.host, "websocket_path": "/ws/" + quote(given or "-", safe="")}
            response = aiohttp_jinja2.render_template("app_index.html", request, context, status=401 if ask else 200)
            response.headers["Cache-Control"] = "no-store"
            response.headers["Referrer-Policy"] = "no-referrer"
            return response

        async def handle_socket(self, request: web.Request) -> web.StreamResponse:
            if (why := self._foreign(request)) is not None:
                raise self._refuse(request, why)
            if not self._allowed(request.match_info["token"]):
                print(f"itr web: refused a page from {request.remote}: no valid token", file=sys.stderr, flush=True)
                raise web.HTTPForbidden(text="no valid token")
            task = asyncio.current_task()
            assert task is not None
            self.pages.add(task)
            try:
                response: web.StreamResponse = await self.handle_websocket(request)
            finally:
                self.pages.discard(task)
            return response

        async def run(self) -> None:
            self.initialize_logging()
            runner = web.AppRunner(await self._make_app(), handle_signals=False)
            await runner.setup()
            site = web.TCPSite(runner, self.host, self.port)
            await site.start()
            port = self.bound = runner.addresses[0][1]
            query = f"/?token={self.token}" if self.token else "/"
            print(f"itr web: serving itr tui on http://{self.host}:{port}{query} (Ctrl+C stops)", file=sys.stderr,
                  flush=True)
            stop = asyncio.Event()
            loop = asyncio.get_running_loop()
            for sig in (signal.SIGTERM, signal.SIGINT):
                loop.add_signal_handler(sig, stop.set)
            try:
                await stop.wait()
            finally:
                # each page's app told to quit (textual-serve's handler, cancelled, closes its
                # websocket and waits for its app to end), rather than waiting for the pages to go
                for task in list(self.pages):
                    task.cancel()
                await asyncio.gather(*self.pages, return_exceptions=True)
                await runner.cleanup()

    return WebServer
