"""How requests reach the server: stdio, TCP or a Unix socket; never on the event loop.

Every request runs in a worker thread with a time limit (``timeout``): a slow image, a
locked store or a stuck plug-in costs its own client an error reply (``timeout``), while
every other client is served meanwhile. Cancelling ``serve_tcp``/``serve_unix`` (``itr serve``
does on SIGTERM or Ctrl+C) is a clean stop: no new connection or request is taken (a request
on an open connection gets ``stopping``), the requests in progress get ``grace`` seconds to
finish and be answered, then the server ends. A connection over TCP or a Unix socket may have to
begin with ``{"op": "auth", "token": "..."}`` (``--token-file``); the token is compared in
constant time, and a refused connection is logged and closed.
"""

from __future__ import annotations

import asyncio
import contextlib
import hmac
import json
import os
import signal
import socket
import stat
import sys
import time
from collections.abc import Callable, Sequence
from concurrent.futures import TimeoutError as FutureTimeout
from pathlib import Path
from typing import Any, BinaryIO, TextIO

from ..defaults import REQUEST_TIMEOUT, STOP_GRACE
from ..errors import ItrError
from ..limits import BIG, Budget, within
from .lines import SHORT_LINE, Limits, LineBudget, TooLong, quiet_accept_errors, read_line
from .server import Connection, Server, error_line, request_id
from .workers import Workers

__all__ = ["IMAGE_BUDGET", "REQUEST_TIMEOUT", "RESERVED", "STOP_GRACE", "WORKERS", "heavy", "serve_stdio",
           "serve_tcp", "serve_unix"]

WORKERS = 16  # requests in progress at once (each in a worker thread)
#: Workers only light requests may use: heavy ones (an image to perceive, a long line to read:
#: :func:`heavy`) hold at most WORKERS - RESERVED at once and wait for one another, so
#: however many of them one client sends, another client's start or answer finds a worker.
RESERVED = 4
#: A request line longer than this is heavy (a large scene or snapshot to read); a shorter
#: one is read on the event loop to tell whether it is (:func:`heavy`).
LIGHT_LINE = 16 * 1024
#: A request naming any of these is heavy whatever its length: an image, a video or a camera
#: frame is read and perceived.
HEAVY_KEYS = ("image", "image_data", "video", "camera")
#: Seconds a thread runs before it must let another take Python's lock (the GIL): the event
#: loop, which reads every client's lines, waits for it after each read, behind every busy
#: worker; at Python's default (5 ms) 16 busy workers held a ping up for seconds.
SWITCH_INTERVAL = 0.0005
#: Bytes of images (decoded, and a backend's working memory) all requests in flight hold at
#: most together; a request waits for its share (up to its time limit).
IMAGE_BUDGET = 512 * 2**20


def heavy(line: bytes, costly: Callable[[dict[str, Any]], bool] | None = None) -> bool:
    """Whether a request line may take long (only WORKERS - RESERVED of them run at once): one
    longer than :data:`LIGHT_LINE`, one that names an image, a video or a camera, or one that
    ``costly`` (the server's :meth:`~.server.Server.costly`) judges so by what it names (a view
    of a big session). The rest cost what their short line or their session's own state costs
    (an answer, a start on a small scene). Called on the event loop: a line is parsed here only
    when it is short."""
    if len(line) > LIGHT_LINE:
        return True
    try:
        request = json.loads(line)
    except (ValueError, RecursionError):  # not JSON: answered bad_json at once
        return False
    return isinstance(request, dict) and (any(key in request for key in HEAVY_KEYS) or
                                          (costly is not None and costly(request)))


class _Runner:
    """Runs ``server.handle`` in worker threads, each request within the time limit, and
    counts the requests in progress (received, not yet answered) for a clean stop."""

    def __init__(self, server: Server, timeout: float, limits: Limits | None = None) -> None:
        self.server = server
        self.timeout = timeout
        self.limits = limits or Limits()
        self.lines = LineBudget(self.limits.buffered)
        self.budget = Budget(IMAGE_BUDGET)
        sys.setswitchinterval(SWITCH_INTERVAL)
        self.pool = Workers(WORKERS)
        self.heavy_slots = asyncio.Semaphore(WORKERS - RESERVED)
        self.busy = 0
        self.stopping = False
        self._idle = asyncio.Event()
        self.connections: dict[asyncio.Task[None], asyncio.StreamWriter] = {}  # (TCP and Unix sockets)

    def _late(self, line: bytes, connection: Connection) -> str:
        rid = connection.request_id if connection.request_id is not None or len(line) > BIG else request_id(line)
        return error_line(rid, "timeout", f"the request took more than {self.timeout:g} s; "
                          "the server goes on (an answer still running is applied or not as a whole)")

    def _handle(self, line: bytes, connection: Connection, deadline: float | None = None) -> str:
        """One request in a worker thread, stopped at its time limit (:mod:`itr_engine.limits`):
        ``deadline`` (``time.monotonic``), if the request was received before it began, else
        the full time limit from now."""
        seconds = self.timeout if deadline is None else max(0.0, deadline - time.monotonic())
        with within(seconds, self.budget):
            return self.server.handle(line, connection)

    def run(self, line: bytes, connection: Connection) -> str:
        connection.request_id = None
        future = self.pool.submit(self._handle, line, connection)
        try:
            return future.result(timeout=self.timeout)
        except FutureTimeout:
            return self._late(line, connection)

    async def arun(self, line: bytes, connection: Connection) -> str:
        if self.stopping:
            return error_line(request_id(line), "stopping", "the server is stopping; nothing was applied: "
                              "send it again to another server, or to this one once it is back")
        connection.request_id = None
        quick = self.server.quick(line, connection)
        if quick is not None:  # a ping is answered at once, however busy the workers are
            return quick
        slow = heavy(line, self.server.costly)
        self.busy += 1
        self._idle.clear()
        deadline, slot = time.monotonic() + self.timeout, False
        try:
            async with asyncio.timeout(self.timeout):  # no task per request (wait_for would make one)
                if slow:  # (waiting for a slot counts in the time limit)
                    await self.heavy_slots.acquire()
                    slot = True
                job = self.pool.submit(self._handle, line, connection, deadline)
                if slot:  # the slot is given back when the work ends, not when its client is answered
                    slot = False
                    job.add_done_callback(self._give_slot(asyncio.get_running_loop()))
                return await asyncio.shield(asyncio.wrap_future(job))
        except TimeoutError:
            return self._late(line, connection)
        finally:
            if slot:
                self.heavy_slots.release()
            self.busy -= 1
            if not self.busy:
                self._idle.set()

    def _give_slot(self, loop: asyncio.AbstractEventLoop) -> Callable[[Any], None]:
        """A callback (in the worker thread) that gives a heavy request's slot back on the loop."""
        def give(_: Any) -> None:
            with contextlib.suppress(RuntimeError):  # the loop has ended (a stop): no one waits for a slot
                loop.call_soon_threadsafe(self.heavy_slots.release)

        return give

    async def stop(self, grace: float, log: TextIO) -> None:
        """Take no more requests; give those in progress ``grace`` seconds to be answered."""
        self.stopping = True
        print(f"itr serve: stopping; {self.busy} request(s) in progress get {grace:g} s to finish", file=log,
              flush=True)
        if not self.busy:
            return
        try:
            async with asyncio.timeout(grace):
                await self._idle.wait()
        except TimeoutError:
            print(f"itr serve: stopped with {self.busy} request(s) still in progress after {grace:g} s; "
                  "their clients get no reply", file=log, flush=True)

    async def hang_up(self) -> None:
        """Close every connection, and let each one's task end as when its client goes: a task
        cancelled instead (as ``asyncio.run`` does to what is left) made Python 3.11's streams
        log a traceback per open connection."""
        for writer in self.connections.values():
            writer.close()
        if self.connections:
            await asyncio.wait(list(self.connections), timeout=1.0)


def _too_large(server: Server) -> str:
    return error_line(None, "too_large", f"a request line is at most {server.max_line} bytes")


class _Stop(Exception):
    """A stop signal that came while ``serve_stdio`` waited for a line."""


def serve_stdio(server: Server, stdin: BinaryIO | None = None, stdout: Any = None, *,
                timeout: float = REQUEST_TIMEOUT, stop_signals: Sequence[int] = ()) -> None:
    """Answer request lines from ``stdin`` until it closes (one reply line each, in order), or
    until one of ``stop_signals`` comes (``itr serve --stdio``: SIGTERM, SIGINT): at once while
    it waits for a line, after answering the request in progress otherwise."""
    src = stdin or sys.stdin.buffer
    out = stdout or sys.stdout
    runner = _Runner(server, timeout)
    connection = Connection()
    busy = stop = False

    def on_signal(*_: object) -> None:
        nonlocal stop
        if not busy:
            raise _Stop
        stop = True

    previous = [(sig, signal.signal(sig, on_signal)) for sig in stop_signals]
    try:
        while not stop:
            line = src.readline(server.max_line + 2)
            if not line:
                return
            if len(line) > server.max_line and not line.endswith(b"\n"):
                while line and not line.endswith(b"\n"):  # drop the rest of an oversized line
                    line = src.readline(server.max_line)
                out.write(_too_large(server) + "\n")
                out.flush()
                continue
            if not line.strip():
                continue
            busy = True
            out.write(runner.run(line.rstrip(b"\r\n"), connection) + "\n")
            out.flush()
            busy = False
    except _Stop:
        return
    finally:
        for sig, handler in previous:
            signal.signal(sig, handler)


def read_token(path: str | None) -> str | None:
    """The shared token: the file's first line, or ``ITR_TOKEN`` from the environment (none
    when neither is given). A file or variable that is given but holds no token is an error,
    never a server without authentication; a UTF-8 byte-order mark is not part of the token."""
    if path is not None:
        text, where = Path(path).read_text("utf-8"), f"--token-file {path}"
    elif "ITR_TOKEN" in os.environ:
        text, where = os.environ["ITR_TOKEN"], "ITR_TOKEN"
    else:
        return None
    lines = text.lstrip("\ufeff").strip().splitlines()
    token = lines[0].strip() if lines else ""
    if not token:
        raise ItrError(f"{where} holds no token (it is empty or blank); give a token, or neither the file nor the "
                       "variable to serve without one")
    return token


async def _authorised(reader: asyncio.StreamReader, writer: asyncio.StreamWriter, token: str,
                      log: TextIO) -> bool:
    peer = writer.get_extra_info("peername") or "a Unix socket client"
    try:
        line = await asyncio.wait_for(reader.readline(), 10)
        data = json.loads(line)
        given = data.get("token") if isinstance(data, dict) and data.get("op") == "auth" else None
    except (TimeoutError, ValueError, asyncio.LimitOverrunError):
        given, data = None, None
    try:
        ok = isinstance(given, str) and hmac.compare_digest(given.encode(), token.encode())
    except UnicodeEncodeError:  # a lone surrogate ("\\ud800") is no token
        ok = False
    rid = data.get("id") if isinstance(data, dict) else None
    if ok:
        writer.write((json.dumps({"id": rid, "ok": True, "auth": True}) + "\n").encode())
    elif not writer.is_closing():  # (closing: the server hung up on it as it stopped; nothing was refused)
        print(f"itr serve: refused a connection from {peer}: no valid token", file=log, flush=True)
        writer.write((error_line(None, "unauthorized", "the first request must be "
                                 '{"op": "auth", "token": "..."} with the server\'s token') + "\n").encode())
    await writer.drain()
    return ok


async def _client(runner: _Runner, reader: asyncio.StreamReader, writer: asyncio.StreamWriter,
                  token: str | None, log: TextIO) -> None:
    server, limits = runner.server, runner.limits
    connection = Connection()
    task = asyncio.current_task()
    assert task is not None
    if len(runner.connections) >= limits.max_connections:
        writer.write((error_line(None, "too_many", f"the server has {len(runner.connections)} connections, the "
                                 "most it keeps; try again later") + "\n").encode())
        writer.close()
        return
    runner.connections[task] = writer
    if hasattr(writer.transport, "max_size"):  # asyncio reads 256 KiB at a time: more than a reader holds
        writer.transport.max_size = SHORT_LINE
    try:
        if token is not None and not await _authorised(reader, writer, token, log):
            return
        while True:
            held = 0
            try:
                async with asyncio.timeout(limits.idle):
                    line, held = await read_line(reader, runner.lines, server.max_line)
            except TimeoutError:
                writer.write((error_line(None, "idle", f"no request for {limits.idle:g} s; the connection is "
                                         "closed") + "\n").encode())
                await writer.drain()
                return
            except TooLong as dropped:
                writer.write(((_too_large(server) if dropped.code == "too_large" else error_line(
                    None, "busy", "the server holds too many long lines at once; send it again")) + "\n").encode())
                await writer.drain()
                continue
            try:
                if not line.strip() and not line.endswith(b"\n"):
                    return  # the end of the stream
                if line.strip():
                    writer.write((await runner.arun(line.rstrip(b"\r\n"), connection)).encode() + b"\n")
                    await writer.drain()
            finally:
                runner.lines.give(held)
            if reader.at_eof():
                return
    except (ConnectionResetError, BrokenPipeError):
        return
    except asyncio.CancelledError:  # only a stop cancels it (a request still running after the grace):
        return  # it ends as when its client goes (cancelled, Python 3.11's streams logged a traceback)
    finally:
        del runner.connections[task]
        writer.close()


async def _serve(srv: asyncio.AbstractServer, runner: _Runner, grace: float, log: TextIO) -> None:
    """Serve until cancelled; then stop listening and give the requests in progress ``grace``
    seconds (cancelled again meanwhile, it stops at once)."""
    async with srv:
        try:
            await srv.serve_forever()
        finally:
            srv.close()
            await runner.stop(grace, log)
            await runner.hang_up()


async def serve_tcp(server: Server, host: str = "127.0.0.1", port: int = 8765,
                    ready: Callable[[int], None] | None = None, *, timeout: float = REQUEST_TIMEOUT,
                    token: str | None = None, log: TextIO | None = None, grace: float = STOP_GRACE,
                    limits: Limits | None = None) -> None:
    """Serve clients on ``host:port`` (loopback by default) until cancelled."""
    runner, out = _Runner(server, timeout, limits), log or sys.stderr
    quiet_accept_errors(asyncio.get_running_loop(), out)
    srv = await asyncio.start_server(lambda r, w: _client(runner, r, w, token, out), host, port, limit=SHORT_LINE)
    bound = srv.sockets[0].getsockname()[1]
    if ready is not None:
        ready(bound)
    await _serve(srv, runner, grace, out)


async def serve_unix(server: Server, path: str, ready: Callable[[str], None] | None = None, *,
                     timeout: float = REQUEST_TIMEOUT, token: str | None = None, log: TextIO | None = None,
                     grace: float = STOP_GRACE, limits: Limits | None = None) -> None:
    """Serve clients on a Unix-domain socket at ``path``, readable and writable by its owner only."""
    runner, out = _Runner(server, timeout, limits), log or sys.stderr
    quiet_accept_errors(asyncio.get_running_loop(), out)
    _not_taken(path)
    old = os.umask(0o177)  # the socket is made 0600, with no moment at which others may connect
    try:
        srv = await asyncio.start_unix_server(lambda r, w: _client(runner, r, w, token, out), path,
                                              limit=SHORT_LINE)
    finally:
        os.umask(old)
    os.chmod(path, 0o600)
    ours = os.stat(path)
    if ready is not None:
        ready(path)
    try:
        await _serve(srv, runner, grace, out)
    finally:
        with contextlib.suppress(FileNotFoundError):  # only our own socket: another server may have bound it since
            now = os.stat(path)
            if (now.st_dev, now.st_ino) == (ours.st_dev, ours.st_ino):
                os.unlink(path)


def _not_taken(path: str) -> None:
    """Refuse a socket path where a server listens (asyncio would remove its socket and bind
    anew); a socket nobody listens on (left by a server that was killed) is taken over."""
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        return
    if not stat.S_ISSOCK(mode):
        raise ItrError(f"--unix {path}: exists and is not a socket; give a new path")
    probe = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        probe.settimeout(2.0)
        probe.connect(path)
    except (ConnectionRefusedError, FileNotFoundError):
        return  # stale
    except OSError as exc:
        raise ItrError(f"--unix {path}: cannot tell whether a server listens there ({exc})") from exc
    finally:
        probe.close()
    raise ItrError(f"--unix {path}: another server is listening there; stop it, or give another path")
