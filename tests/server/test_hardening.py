"""Issue 27's smaller items, each a probe that failed before: a bound that outlived closed
sessions, tokens that turned authentication off, a Unix socket taken over, a restart that
lost the locale and prior, limits that disagreed, forged snapshots and stored records in
impossible states, an id with a newline, sessions that never expired."""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from itr_engine.errors import ItrError, ProtocolError
from itr_engine.serve.client import Client
from itr_engine.serve.connection import Connection
from itr_engine.serve.records import RecordTooLarge, encode
from itr_engine.serve.server import Server
from itr_engine.serve.store import MemoryStore, RedisStore, SQLiteStore
from itr_engine.serve.transport import read_token

from ..helpers import SERVE, TcpServer

FIG = {"width": 200, "height": 100, "objects": [
    {"id": 1, "shape": "square", "color": "red", "bbox": [10, 10, 30, 30]},
    {"id": 2, "shape": "circle", "color": "blue", "bbox": [100, 10, 30, 30]},
    {"id": 3, "shape": "circle", "color": "red", "bbox": [150, 50, 30, 30]}]}


def _req(server: Server, connection: Connection | None = None, **fields: object) -> dict:  # type: ignore[type-arg]
    reply: dict = json.loads(server.handle(json.dumps({"id": 1, **fields}), connection))  # type: ignore[type-arg]
    return reply


# -- 6: the per-connection bound counts open sessions, not every one ever started ----------------
def test_a_connection_that_closes_its_sessions_may_go_on_starting_new_ones() -> None:
    server, connection = Server(MemoryStore()), Connection(limit=3)
    for _ in range(4):  # before: the fourth round was too_many, though every session was closed
        sids = [_req(server, connection, op="start", scene=FIG, flow="thesis")["session"] for _ in range(3)]
        assert _req(server, connection, op="start", scene=FIG, flow="thesis")["error"]["code"] == "too_many"
        for sid in sids:
            assert _req(server, connection, op="close", session=sid)["closed"] is True


# -- 7: a token given must be a token --------------------------------------------------------------
@pytest.mark.parametrize("text", ["", "   \n", "\ufeff \n"])
def test_an_empty_or_blank_token_file_is_an_error_not_a_server_without_authentication(
        tmp_path: Path, text: str) -> None:
    path = tmp_path / "token"
    path.write_text(text)
    with pytest.raises(ItrError, match="holds no token"):
        read_token(str(path))


def test_a_blank_itr_token_is_an_error_and_a_byte_order_mark_is_not_part_of_the_token(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("ITR_TOKEN", "  ")
    with pytest.raises(ItrError, match="ITR_TOKEN holds no token"):
        read_token(None)
    monkeypatch.delenv("ITR_TOKEN")
    assert read_token(None) is None
    path = tmp_path / "token"
    path.write_bytes("\ufeffsecret\n".encode())
    assert read_token(str(path)) == "secret"


def test_itr_serve_refuses_to_start_with_an_empty_token_file(tmp_path: Path) -> None:
    (tmp_path / "token").write_text(" \n")
    done = subprocess.run([*SERVE, "--tcp", "127.0.0.1:0", "--store", "memory", "--token-file",
                           str(tmp_path / "token")], capture_output=True, text=True, timeout=60)
    assert done.returncode != 0 and "holds no token" in done.stderr


# -- 15: a token that is not text ------------------------------------------------------------------
def test_a_token_with_a_lone_surrogate_is_refused_with_a_reply_and_a_log_line(tmp_path: Path) -> None:
    (tmp_path / "token").write_text("secret\n")
    server = TcpServer("memory", "--token-file", str(tmp_path / "token")).start()
    try:
        with Client.connect(server.port) as c:
            reply = c.send_raw('{"op": "auth", "token": "\\ud800"}')  # before: no reply, no log line
        assert reply["error"]["code"] == "unauthorized"
        with Client.connect(server.port, token="secret") as c:
            assert c.request("ping")["pong"] is True
    finally:
        server.stop()


# -- 8: a Unix socket of a live server is never taken over, nor deleted by another --------------
class Unix:
    """``itr serve --unix PATH`` processes, each one's stderr read and closed at the end."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.procs: list[subprocess.Popen[str]] = []

    def start(self) -> subprocess.Popen[str]:
        proc = subprocess.Popen([*SERVE, "--unix", str(self.path), "--store", "memory"], stderr=subprocess.PIPE,
                                text=True)
        self.procs.append(proc)
        return proc

    def listening(self) -> subprocess.Popen[str]:
        proc = self.start()
        assert proc.stderr is not None and "listening" in proc.stderr.readline()
        return proc

    def end(self, proc: subprocess.Popen[str], sig: int = signal.SIGTERM) -> None:
        proc.send_signal(sig)
        proc.communicate(timeout=60)

    def close(self) -> None:
        for proc in self.procs:
            if proc.poll() is None:
                proc.kill()
            proc.communicate(timeout=60)


def test_a_unix_socket_in_use_is_refused_and_a_stopping_server_removes_only_its_own(tmp_path: Path) -> None:
    path = tmp_path / "itr.sock"
    unix = Unix(path)
    try:
        first = unix.listening()
        second = unix.start()
        _, err = second.communicate(timeout=60)
        assert second.returncode != 0 and "another server is listening" in err  # before: it took the path over
        with Client.connect_unix(str(path)) as c:
            assert c.request("ping")["pong"] is True  # the first is still reached there
        path.unlink()  # (someone removed it by hand) ...
        third = unix.listening()
        unix.end(first)
        assert path.exists()  # before: the first server's stop deleted the third's socket
        with Client.connect_unix(str(path)) as c:
            assert c.request("ping")["pong"] is True
        unix.end(third, signal.SIGKILL)
        fourth = unix.listening()  # a socket left by a killed server is taken over
        unix.end(fourth)
        assert not path.exists()
    finally:
        unix.close()


# -- 9: a restart after a flow change keeps the locale and the prior -----------------------------
def test_a_restarted_session_keeps_its_locale_and_prior_and_a_bare_snapshot_is_refused() -> None:
    server = Server(MemoryStore())
    sid = _req(server, op="start", scene=FIG, flow="adaptive", locale="es", prior={"2": 5.0})["session"]
    snapshot = _req(server, op="snapshot", session=sid)["snapshot"]
    snapshot["digest"] = "x"  # the flow has changed since (adaptive says on_flow_change: restart)
    reply = _req(server, op="resume", snapshot=snapshot)
    again = _req(server, op="snapshot", session=reply["session"])["snapshot"]
    assert again["locale"] == "es" and again["prior"] == [[2, 5.0]]  # before: English, no prior
    assert any("diálogo ha cambiado" in m for m in reply["prompt"]["messages"]), reply["prompt"]
    bare = _req(server, op="resume", snapshot={"format": 1, "flow": "adaptive", "digest": "x"})
    assert bare["error"]["code"] == "bad_snapshot"  # before: internal: KeyError: 'scene'


# -- 10: limits agree; what cannot succeed says so ------------------------------------------------
def test_a_scene_within_the_documented_limits_is_stored() -> None:
    side = 100
    scene = {"width": 2000, "height": 2000, "objects": [
        {"id": i, "bbox": [(i % side) * 20, (i // side) * 20, 10, 10], "category": ("box", "tin")[i % 2],
         "color": ("red", "blue", "green")[i % 3]} for i in range(side * side)]}
    line = json.dumps({"op": "start", "scene": scene, "flow": "kitchen"})
    assert len(line) < 1 << 20
    reply = json.loads(Server(MemoryStore()).handle(line))
    assert "error" not in reply, reply["error"]  # before: store "record would be 2302684 bytes" (retryable)


def test_a_record_that_can_never_be_stored_is_too_large_not_a_retryable_store_error() -> None:
    with pytest.raises(RecordTooLarge) as err:
        encode("s", {"flow": "thesis", "snapshot": {"pad": "x" * (40 * 2**20)}, "turns": 0})
    assert err.value.code == "too_large"


# -- 11: a forged snapshot in an impossible state is refused at the door ---------------------------
@pytest.mark.parametrize("forged", [
    {"candidates": [1, 1, 1]},  # "I see 3 squares" of one object
    {"state": "confirm", "candidates": [1, 2]},  # then stuck: refused
    {"state": "confirm", "candidates": []},  # "Is this it: ?"
    {"state": "ask", "candidates": []},  # internal: AssertionError
    {"state": "identified", "result": {"outcome": "identified", "object": None, "questions": 1}},
    {"state": "ask", "result": {"outcome": "identified", "object": {"id": 1}, "questions": 1}},
    {"history": [[1, 2, 2]]},
])
def test_a_forged_snapshot_in_an_impossible_state_is_refused(forged: dict[str, object]) -> None:
    server = Server(MemoryStore())
    sid = _req(server, op="start", scene=FIG, flow="adaptive")["session"]
    snapshot = {**_req(server, op="snapshot", session=sid)["snapshot"], **forged}
    reply = _req(server, op="resume", snapshot=snapshot)
    assert reply.get("error", {}).get("code") == "bad_snapshot", reply


# -- 16: an id is the whole of the text -----------------------------------------------------------
def test_a_session_id_ending_in_a_newline_is_refused() -> None:
    server = Server(MemoryStore())
    sid = _req(server, op="start", scene=FIG, flow="adaptive")["session"]
    snapshot = _req(server, op="snapshot", session=sid)["snapshot"]
    reply = _req(server, op="resume", snapshot=snapshot, session=sid + "\n")  # before: a second, look-alike session
    assert reply["error"]["code"] == "bad_request"
    assert _req(server, op="prompt", session=sid + "\n")["error"]["code"] == "bad_request"
    assert _req(server, op="start", scene=FIG, flow="adaptive\n")["error"]["code"] == "unknown_flow"


# -- 17: stored records are checked in full ---------------------------------------------------------
def test_malformed_stored_records_are_store_errors_and_not_counted_readable(tmp_path: Path) -> None:
    db = tmp_path / "s.db"
    store = SQLiteStore(db)
    server = Server(store)
    sids = [_req(server, op="start", scene=FIG, flow="thesis")["session"] for _ in range(4)]
    with sqlite3.connect(db) as raw:
        raw.execute("UPDATE sessions SET version = 'x' WHERE id = ?", (sids[0],))
        for sid, turns in ((sids[1], '"abc"'), (sids[2], "-5")):
            data = json.loads(raw.execute("SELECT data FROM sessions WHERE id = ?", (sid,)).fetchone()[0])
            data["turns"] = json.loads(turns)
            raw.execute("UPDATE sessions SET data = ? WHERE id = ?", (json.dumps(data), sid))
    for sid in sids[:3]:  # before: internal (ValueError), internal, and -5 accepted
        assert _req(server, op="prompt", session=sid)["error"]["code"] == "store", sid
    assert _req(server, op="prompt", session=sids[3])["turn"] == 0
    report = store.check()
    assert report["sessions"] == 4 and report["readable"] == 1
    store.close()


# -- 18: sessions expire in every store, and itr store purges ---------------------------------------
def test_an_idle_session_expires_in_memory_and_sqlite(tmp_path: Path) -> None:
    for store in (MemoryStore(expire=0.3), SQLiteStore(tmp_path / "e.db", expire=0.3)):
        rec = {"flow": "thesis", "snapshot": {}, "turns": 0}
        store.put("old", rec, version=None)
        time.sleep(0.4)
        store.put("new", rec, version=None)
        assert store.get("old") is None and store.get("new") is not None and store.ids() == ["new"]
        store.put("old", rec, version=None)  # an expired id is free again
        assert store.purge() == 0


def test_itr_store_purge_removes_the_expired_sessions(tmp_path: Path) -> None:
    db = tmp_path / "p.db"
    store = SQLiteStore(db, expire=None)
    for n in range(3):
        store.put(f"s{n}", {"flow": "thesis", "snapshot": {}, "turns": 0}, version=None)
    store.close()
    time.sleep(1.1)
    done = subprocess.run([sys.executable, "-m", "itr_engine.cli", "store", "purge", "--store", str(db),
                           "--expire", "1"], capture_output=True, text=True, timeout=60,
                          env={**os.environ})
    assert done.returncode == 0 and "3 sessions" in done.stdout, done.stderr
    assert SQLiteStore(db, expire=None).ids() == []


def test_a_redis_session_has_an_expiry(redis_url: str) -> None:
    import redis

    store = RedisStore(redis_url, expire=600)
    store.put("ttl", {"flow": "thesis", "snapshot": {}, "turns": 0}, version=None)
    ttl = redis.Redis.from_url(redis_url).ttl(RedisStore.PREFIX + "ttl")
    assert 0 < ttl <= 600  # before: -1 (kept for ever)


def test_itr_serve_takes_an_expiry(tmp_path: Path) -> None:
    server = TcpServer(str(tmp_path / "x.db"), "--expire", "1").start()
    try:
        with server.client() as c:
            sid = c.request("start", scene=FIG, flow="thesis")["session"]
            time.sleep(1.2)
            with pytest.raises(ProtocolError) as err:
                c.request("prompt", session=sid)
            assert err.value.code == "unknown_session"
    finally:
        server.stop()


# -- 1 (cost): a session revived from its record does not read its scene again --------------------
def test_a_session_answered_on_two_servers_in_turn_reads_its_scene_once_per_server(tmp_path: Path) -> None:
    a, b = Server(SQLiteStore(tmp_path / "s.db")), Server(SQLiteStore(tmp_path / "s.db"))
    sid = _req(a, op="start", scene=FIG, flow="thesis")["session"]
    scene = a.sessions.current(sid)[0].session.scene
    _req(b, op="answer", session=sid, text="circle")  # b reads the scene from the record, once
    seen_by_b = b.sessions.current(sid)[0].session.scene
    reply = _req(a, op="answer", session=sid, text="red")  # a's copy is stale: revived, with its scene kept
    assert reply["turn"] == 2 and a.sessions.current(sid)[0].session.scene is scene
    _req(b, op="answer", session=sid, text="yes")
    assert b.sessions.current(sid)[0].session.scene is seen_by_b
