"""How a server stops (SIGTERM, Ctrl+C): at once when idle, however the signal arrives; the
requests in progress get the grace and are answered; one stuck for good does not keep the
process alive. Real server processes, with a hook on ``Server.handle`` that makes a request
slow or stuck on purpose."""

from __future__ import annotations

import json
import select
import signal
import socket
import sqlite3
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from itr_engine.serve.client import Client

from ..helpers import SCENES

FIG6 = json.loads((SCENES / "figure6.json").read_text())

#: ``itr serve`` in a process whose requests with id "slow" take a second and with id "stuck"
#: never end; each says on stderr when it begins. With "--signal-from-a-thread", the process
#: sends itself SIGTERM from a thread of its own once it listens (the kernel may hand a signal
#: to any thread; the server must see it all the same).
HOOKED = """
import os, signal, sys, threading, time
from itr_engine.serve import server
handle = server.Server.handle
def hooked(self, line, connection):
    for rid, wait in ((b'"slow"', 1.0), (b'"stuck"', None)):
        if rid in line:
            print("begun " + rid.decode(), file=sys.stderr, flush=True)
            threading.Event().wait(wait)
    return handle(self, line, connection)
server.Server.handle = hooked
argv = sys.argv[1:]
if argv[0] == "--signal-from-a-thread":
    argv = argv[1:]
    def kill():
        while signal.getsignal(signal.SIGTERM) is signal.SIG_DFL:
            time.sleep(0.01)
        time.sleep(0.3)
        signal.pthread_kill(threading.get_ident(), signal.SIGTERM)
    threading.Thread(target=kill, daemon=True).start()
from itr_engine.cli.main import main
sys.exit(main(["serve", *argv]))
"""


class Hooked:
    started: list[Hooked] = []  # noqa: RUF012 (every one started, for the clean-up)

    def __init__(self, *args: str, serve: tuple[str, ...] = ("--tcp", "127.0.0.1:0", "--store", "memory")) -> None:
        self.proc = subprocess.Popen([sys.executable, "-c", HOOKED, *args, *serve], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        Hooked.started.append(self)
        if "--tcp" in serve:
            self.port = int(self.wait_for("listening on").rsplit(":", 1)[1].split()[0])

    def wait_for(self, text: str, timeout: float = 30.0) -> str:
        """The next stderr line holding ``text`` (failing after ``timeout`` seconds)."""
        assert self.proc.stderr is not None
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if select.select([self.proc.stderr], [], [], 0.1)[0]:
                line = self.proc.stderr.readline()
                assert line, f"the server ended before saying {text!r}"
                if text in line:
                    return line
        raise AssertionError(f"the server did not say {text!r} within {timeout:g} s")

    def ended(self, timeout: float = 20.0) -> int:
        try:
            return self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait(timeout=10)
            raise AssertionError(f"the server did not stop within {timeout:g} s of SIGTERM") from None
        finally:
            for pipe in (self.proc.stdin, self.proc.stdout, self.proc.stderr):
                if pipe is not None:
                    pipe.close()


@pytest.fixture(autouse=True)
def _no_server_left() -> Iterator[None]:
    """A test that fails half-way leaves no process behind."""
    yield
    while Hooked.started:
        proc = Hooked.started.pop().proc
        if proc.poll() is None:
            proc.kill()
            proc.wait(timeout=10)
        for pipe in (proc.stdin, proc.stdout, proc.stderr):
            if pipe is not None:
                pipe.close()


def test_a_signal_delivered_to_another_thread_stops_the_server() -> None:
    server = Hooked("--signal-from-a-thread")
    assert server.ended() == 0  # before: not seen until the event loop next woke (never, when idle)


def test_a_request_in_progress_is_answered_and_new_ones_are_told_to_go_elsewhere() -> None:
    server = Hooked("--grace", "20")
    with socket.create_connection(("127.0.0.1", server.port)) as slow, Client.connect(server.port) as other:
        slow.sendall(b'{"op": "flows", "id": "slow"}\n')  # (a ping is answered on the event loop)
        server.wait_for("begun")
        server.proc.send_signal(signal.SIGTERM)
        assert "1 request(s) in progress" in server.wait_for("stopping")
        refused = other.send_raw(json.dumps({"op": "ping", "id": 3}))
        assert refused["id"] == 3 and refused["error"]["code"] == "stopping"
        with slow.makefile() as replies:
            reply = json.loads(replies.readline())
        assert reply["id"] == "slow" and "adaptive" in reply["flows"]  # answered, within the grace
    assert server.ended() == 0


def test_a_request_stuck_for_good_does_not_keep_a_stopped_server_alive() -> None:
    server = Hooked("--grace", "0.5")
    with socket.create_connection(("127.0.0.1", server.port)) as stuck:
        stuck.sendall(b'{"op": "flows", "id": "stuck"}\n')
        server.wait_for("begun")
        server.proc.send_signal(signal.SIGTERM)
        assert "1 request(s) still in progress after 0.5 s" in server.wait_for("stopped with")
        assert server.ended() == 0


def test_on_stdio_the_request_in_progress_is_answered_and_the_store_closed(tmp_path: Path) -> None:
    db = tmp_path / "s.db"
    server = Hooked(serve=("--stdio", "--store", str(db)))
    assert server.proc.stdin is not None and server.proc.stdout is not None
    server.proc.stdin.write('{"op": "start", "id": 1, "scene": ' + json.dumps(FIG6) + ', "flow": "thesis"}\n')
    server.proc.stdin.flush()
    sid = json.loads(server.proc.stdout.readline())["session"]
    server.proc.stdin.write('{"op": "ping", "id": "slow"}\n')
    server.proc.stdin.flush()
    server.wait_for("begun")
    server.proc.send_signal(signal.SIGTERM)
    assert json.loads(server.proc.stdout.readline())["pong"] is True  # answered before it stopped
    assert server.ended() == 0
    assert not (tmp_path / "s.db-wal").exists()  # the store closed: its log folded into the .db
    assert sqlite3.connect(db).execute("SELECT id FROM sessions").fetchall() == [(sid,)]


def test_the_request_threads_hand_back_results_and_errors_and_never_hold_up_an_exit() -> None:
    from itr_engine.serve.workers import Workers

    workers = Workers(2)
    futures = [workers.submit(pow, n, 2) for n in range(20)]
    assert [f.result(timeout=10) for f in futures] == [n * n for n in range(20)]
    failed = workers.submit(int, "not a number")
    with pytest.raises(ValueError, match="not a number"):
        failed.result(timeout=10)
    names = {t.name for t in threading.enumerate() if t.name.startswith("itr-request-")}
    assert 1 <= len(names) <= 2
    assert all(t.daemon for t in threading.enumerate() if t.name in names)


@pytest.mark.parametrize("token", [None, "s3cret"])
def test_a_stop_with_connections_open_closes_them_quietly(tmp_path: Path, token: str | None) -> None:
    """Idle connections, one with half a line sent (on a server with a token: not yet the
    token): the stop closes them; the log holds no traceback (Python 3.11's streams logged one
    per connection whose task was cancelled) and no refusal (the server hung up, it refused
    nobody)."""
    (tmp_path / "token").write_text(f"{token}\n")
    server = Hooked(*(["--token-file", str(tmp_path / "token")] if token else []))
    with socket.create_connection(("127.0.0.1", server.port)) as idle, \
            socket.create_connection(("127.0.0.1", server.port)) as half, \
            Client.connect(server.port, token=token) as client:
        half.sendall(b'{"op": "pi')
        assert client.request("ping")["pong"] is True  # the server is up
        server.proc.send_signal(signal.SIGTERM)
        assert server.proc.wait(timeout=20) == 0
        assert idle.recv(1) == b""  # closed by the server
        assert server.proc.stderr is not None
        logged = server.proc.stderr.read()
    assert "stopping" in logged and "Traceback" not in logged and "Exception" not in logged, logged
    assert "refused" not in logged, logged
