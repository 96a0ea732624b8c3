"""One stuck request does not hold up other clients; limits, a Unix socket and a token (issue 12
items 4, 11, 12). Real server processes."""

from __future__ import annotations

import json
import os
import signal
import socket
import sqlite3
import stat
import subprocess
import time
from pathlib import Path

import pytest

from itr_engine.serve.client import Client, ProtocolError

from ..helpers import SCENES, SERVE, TcpServer, big_picture, replied, wait_for

FIG6 = json.loads((SCENES / "figure6.json").read_text())


def test_a_slow_request_does_not_hold_up_other_clients(tmp_path: Path) -> None:
    big = big_picture(tmp_path)
    server = TcpServer(str(tmp_path / "s.db"), "--images", str(tmp_path)).start()
    try:
        with socket.create_connection(("127.0.0.1", server.port)) as slow, server.client() as other:
            sid = other.request("start", scene=FIG6, flow="thesis")["session"]
            slow.sendall(json.dumps({"op": "perceive", "id": 1, "image": str(big)}).encode() + b"\n")
            served, deadline = 0, time.monotonic() + 120
            answers = iter(("square", "purple"))
            while not replied(slow):  # another session's answers, prompts and pings, meanwhile
                assert time.monotonic() < deadline, "the slow request was not answered within 120 s"
                text = next(answers, None)
                if text is None:
                    other.request("prompt", session=sid)
                else:
                    other.request("answer", session=sid, text=text)
                other.request("ping")
                served += 1
            # a server that serves one request at a time answers at most the first of them (sent
            # before it read the slow one) while the slow one runs
            assert served >= 3, f"{served} requests served while the slow one ran (held up, or the image too fast)"
            with slow.makefile() as replies:
                assert "scene" in json.loads(replies.readline())  # and it is answered in the end
    finally:
        server.stop()


def test_a_request_over_the_time_limit_gets_a_timeout_reply(tmp_path: Path) -> None:
    big = big_picture(tmp_path)
    server = TcpServer(str(tmp_path / "s.db"), "--images", str(tmp_path), "--timeout", "0.2").start()
    try:
        with server.client() as client:
            reply = client.send_raw(json.dumps({"op": "perceive", "id": 7, "image": str(big)}))
            assert reply == {"id": 7, "error": reply["error"]} and reply["error"]["code"] == "timeout"
            assert client.request("ping")["pong"] is True  # the connection and the server go on
    finally:
        server.stop()


def test_a_locked_store_is_an_error_reply_and_others_are_served(tmp_path: Path) -> None:
    db = tmp_path / "s.db"
    server = TcpServer(str(db)).start()
    try:
        with socket.create_connection(("127.0.0.1", server.port)) as a, server.client() as b:
            sid = b.request("start", scene=FIG6, flow="thesis")["session"]
            blocker = sqlite3.connect(db, isolation_level=None)
            blocker.execute("BEGIN EXCLUSIVE")
            a.sendall(json.dumps({"op": "answer", "id": 2, "session": sid, "text": "square", "turn": 1}).encode()
                      + b"\n")
            served, deadline = 0, time.monotonic() + 60
            while not replied(a):  # while a's answer waits for the file (the store's 2 s), b is served
                assert time.monotonic() < deadline, "a's answer got no reply within 60 s: the server waits for good"
                assert b.request("ping")["pong"] is True and "thesis" in b.request("flows")["flows"]
                served += 1
            assert served >= 3, f"{served} of b's requests served while a's answer waited for the store"
            with a.makefile() as replies:
                assert json.loads(replies.readline())["error"]["code"] == "store"
            blocker.execute("ROLLBACK")
            blocker.close()
            assert b.request("answer", session=sid, text="square", turn=1)["turn"] == 1  # the retry applies it
    finally:
        server.stop()


def test_a_unix_socket_is_for_its_owner_only(tmp_path: Path) -> None:
    path = tmp_path / "itr.sock"
    proc = subprocess.Popen([*SERVE, "--unix", str(path), "--store", "memory"], stderr=subprocess.PIPE, text=True)
    try:
        assert proc.stderr is not None and "listening on" in proc.stderr.readline()
        assert stat.S_IMODE(path.stat().st_mode) == 0o600
        with Client.connect_unix(str(path)) as client:
            assert client.request("start", scene=FIG6, flow="thesis")["prompt"]["kind"] == "shape"
    finally:
        proc.terminate()
        proc.wait(timeout=10)
        if proc.stderr is not None:
            proc.stderr.close()
    assert not path.exists()  # removed on a clean stop


def test_a_token_is_required_when_the_server_has_one(tmp_path: Path) -> None:
    secret = tmp_path / "token"
    secret.write_text("s3cret-token\n")
    server = TcpServer("memory", "--token-file", str(secret)).start()
    try:
        with Client.connect(server.port, token="s3cret-token") as good:
            assert good.request("ping")["pong"] is True
        with pytest.raises(ProtocolError, match="unauthorized"):
            Client.connect(server.port, token="guess")
        with Client.connect(server.port) as none:
            assert none.send_raw(json.dumps({"op": "ping", "id": 1}))["error"]["code"] == "unauthorized"
        assert server.proc is not None and server.proc.stderr is not None
        os.set_blocking(server.proc.stderr.fileno(), False)
        stderr, logged = server.proc.stderr, ""

        def both_logged() -> bool:
            nonlocal logged
            logged += stderr.read() or ""
            return logged.count("refused a connection") >= 2

        wait_for(both_logged, "the two refused connections in the server's log")
        assert logged.count("refused a connection") == 2 and "s3cret" not in logged and "guess" not in logged
    finally:
        server.stop()


def test_a_clean_stop_leaves_the_sessions_in_the_db_file_alone(tmp_path: Path) -> None:
    db = tmp_path / "s.db"
    server = TcpServer(str(db)).start()
    with server.client() as client:
        sid = client.request("start", scene=FIG6, flow="thesis")["session"]
        client.request("answer", session=sid, text="square")
    assert server.proc is not None
    server.proc.send_signal(signal.SIGTERM)
    assert server.proc.wait(timeout=10) == 0
    server._close()
    copy = tmp_path / "copy.db"
    copy.write_bytes(db.read_bytes())  # the .db alone, as a careless backup takes it
    rows = sqlite3.connect(copy).execute("SELECT id FROM sessions").fetchall()
    assert rows == [(sid,)]
