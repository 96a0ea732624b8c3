"""What clients may hold of a real ``itr serve``: connections, idle time, buffered bytes; and a
failing accept (no file descriptors left) logged once, not as a traceback per retry."""

from __future__ import annotations

import json
import re
import resource
import socket
import subprocess
import time
from pathlib import Path

from itr_engine.serve.client import Client

from ..helpers import SERVE, TcpServer, wait_for


def _rss(pid: int) -> int:
    text = Path(f"/proc/{pid}/status").read_text()
    found = re.search(r"VmRSS:\s+(\d+) kB", text)
    assert found
    return int(found.group(1)) * 1024


def _reply(sock: socket.socket) -> dict[str, object]:
    with sock.makefile() as lines:
        line = lines.readline()
    assert line, "the server closed the connection without a reply"
    reply: dict[str, object] = json.loads(line)
    return reply


def _pong(port: int) -> bool:
    """Whether a new connection is taken and its ping answered (not refused as one too many)."""
    with socket.create_connection(("127.0.0.1", port), timeout=10) as sock:
        sock.sendall(b'{"op": "ping", "id": 0}\n')
        return _reply(sock).get("pong") is True


def test_one_connection_past_the_limit_is_told_too_many_and_an_idle_one_is_closed() -> None:
    server = TcpServer("memory", "--max-connections", "8", "--idle", "1").start()
    try:
        held = [socket.create_connection(("127.0.0.1", server.port), timeout=10) for _ in range(8)]
        for sock in held[1:]:  # answered: the server holds them, and held[0] (accepted first, silent)
            sock.sendall(b'{"op": "ping", "id": 0}\n')
            assert _reply(sock)["pong"] is True
        with socket.create_connection(("127.0.0.1", server.port), timeout=10) as extra:
            reply = _reply(extra)
        assert reply["error"]["code"] == "too_many"  # type: ignore[index]
        reply = _reply(held[0])  # sent nothing: closed after a second
        assert reply["error"]["code"] == "idle"  # type: ignore[index]
        for sock in held:
            sock.close()
        wait_for(lambda: _pong(server.port), "the server to take a new connection once the others closed")
    finally:
        server.kill()


def test_many_clients_holding_unfinished_long_lines_hold_a_bounded_share_of_memory() -> None:
    server = TcpServer("memory").start()
    assert server.proc is not None
    try:
        base = _rss(server.proc.pid)
        chunk = b'{"op": "ping", "pad": "' + b"x" * ((1 << 20) - 64)
        socks = []
        for _ in range(200):
            sock = socket.create_connection(("127.0.0.1", server.port), timeout=30)
            sock.sendall(chunk)
            socks.append(sock)
        time.sleep(1.0)
        grown = _rss(server.proc.pid) - base
        assert grown < 120 * 2**20, f"200 unfinished lines of 1 MiB grew the server by {grown / 2**20:.0f} MiB"
        with server.client() as c:
            assert c.request("ping")["pong"] is True
        for sock in socks:
            sock.close()
    finally:
        server.kill()


def test_accept_failing_for_want_of_file_descriptors_is_logged_once(tmp_path: Path) -> None:
    def few_files() -> None:
        resource.setrlimit(resource.RLIMIT_NOFILE, (64, 64))

    log = (tmp_path / "stderr").open("w+")
    proc = subprocess.Popen([*SERVE, "--tcp", "127.0.0.1:0", "--store", "memory"], stderr=log,
                            preexec_fn=few_files)
    try:
        port = 0
        for _ in range(300):
            found = re.search(r"listening on 127\.0\.0\.1:(\d+)", (tmp_path / "stderr").read_text())
            if found:
                port = int(found.group(1))
                break
            time.sleep(0.05)
        assert port
        socks = [socket.create_connection(("127.0.0.1", port), timeout=10) for _ in range(100)]
        time.sleep(3.0)  # asyncio retries accept every second
        text = (tmp_path / "stderr").read_text()
        assert "Traceback" not in text, text[:2000]
        assert text.count("cannot accept connections") == 1, text[:2000]
        for sock in socks:
            sock.close()
        time.sleep(0.5)
        with Client.connect(port) as c:
            assert c.request("ping")["pong"] is True
    finally:
        proc.kill()
        proc.wait(timeout=10)
        log.close()


def test_a_client_that_goes_in_the_middle_of_an_oversized_line_leaves_no_traceback() -> None:
    server = TcpServer("memory").start()
    assert server.proc is not None and server.proc.stderr is not None
    try:
        holders = [socket.create_connection(("127.0.0.1", server.port), timeout=10) for _ in range(20)]
        for sock in holders:  # 20 unfinished lines of 900 KB hold the whole budget of long lines
            sock.sendall(b'{"op": "ping", "pad": "' + b"x" * 900_000)
        time.sleep(0.5)
        for size in ((1 << 20) + 5000, 200_000):  # over the line limit; long, while others hold the budget
            for _ in range(5):
                with socket.create_connection(("127.0.0.1", server.port), timeout=10) as sock:
                    sock.sendall(b'{"op": "ping", "pad": "' + b"x" * size)
        for sock in holders:
            sock.close()
        time.sleep(0.5)
        with server.client() as c:
            assert c.request("ping")["pong"] is True
        server.proc.terminate()
        text = server.proc.stderr.read()  # (to its end: the server has stopped)
        assert "Traceback" not in text, text[-2000:]  # before: IncompleteReadError, a traceback per client
    finally:
        server.kill()
