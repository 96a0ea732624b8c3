"""The store is the truth (issue 12 items 6-8): versioned writes, idempotent answers, server-made
ids, nothing half-applied, bounded live sessions. Two real server processes on a real Redis where
the fault needs two servers; the store contract on every store."""

from __future__ import annotations

import json
import sqlite3
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest

from itr_engine.serve.server import Server
from itr_engine.serve.store import MemoryStore, RedisStore, SessionStore, SQLiteStore, StoreConflict, open_store

from ..helpers import SCENES, RedisServer, TcpServer, stop_all

FIG6 = json.loads((SCENES / "figure6.json").read_text())


def _rec(n: int) -> dict[str, object]:
    """A record as the server writes one (its snapshot stands in for a session's)."""
    return {"flow": "thesis", "snapshot": {"n": n}, "turns": 0}


def _request(server: Server, **fields: object) -> dict:  # type: ignore[type-arg]
    reply: dict = json.loads(server.handle(json.dumps({"id": 1, **fields})))  # type: ignore[type-arg]
    return reply


@pytest.fixture(params=["memory", "sqlite", "redis"])
def store(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[SessionStore]:
    if request.param == "redis":
        yield RedisStore(request.getfixturevalue("redis_url"))
    elif request.param == "sqlite":
        s = SQLiteStore(tmp_path / "s.db")
        yield s
        s.close()
    else:
        yield MemoryStore()


def test_every_store_writes_by_compare_and_set(store: SessionStore) -> None:
    assert store.get("a") is None
    v1 = store.put("a", _rec(1), version=None)
    with pytest.raises(StoreConflict, match="exists already"):
        store.put("a", _rec(9), version=None)  # an id is never taken over
    v2 = store.put("a", _rec(2), version=v1)
    with pytest.raises(StoreConflict, match="changed by another server"):
        store.put("a", _rec(3), version=v1)  # a write over a version read before the last write
    assert store.get("a") == (_rec(2), v2) and v2 == v1 + 1
    store.delete("a")
    assert store.get("a") is None and store.ids() == []


def test_simultaneous_writes_keep_exactly_one(store: SessionStore) -> None:
    version = store.put("s", _rec(0), version=None)
    wins: list[int] = []

    def write(n: int) -> None:
        try:
            store.put("s", _rec(n), version=version)
            wins.append(n)
        except StoreConflict:
            pass

    threads = [threading.Thread(target=write, args=(n,)) for n in range(1, 9)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(wins) == 1 and store.get("s") == (_rec(wins[0]), version + 1)


def test_two_servers_on_one_redis_lose_no_answer(redis_url: str) -> None:
    a, b = TcpServer(redis_url).start(), TcpServer(redis_url).start()
    try:
        with a.client() as ca, b.client() as cb:
            sid = ca.request("start", scene=FIG6, flow="thesis")["session"]
            ca.request("answer", session=sid, text="square")
            cb.request("answer", session=sid, text="purple")
            reply = ca.request("answer", session=sid, text="yes")  # A must see B's answer first
            said = [t["text"] for t in ca.request("snapshot", session=sid)["snapshot"]["transcript"]
                    if t["role"] == "person"]
            assert said == ["square", "purple", "yes"] and reply["turn"] == 3
            ca.request("close", session=sid)
            assert cb.send_raw(json.dumps({"op": "answer", "id": 2, "session": sid, "text": "yes"}))[
                "error"]["code"] == "unknown_session"  # closed on A is closed on B
    finally:
        stop_all(a, b)


def test_a_turn_number_makes_an_answer_idempotent() -> None:
    server = Server(MemoryStore())
    sid = _request(server, op="start", scene=FIG6, flow="thesis")["session"]
    first = _request(server, op="answer", session=sid, text="square", turn=1)
    again = _request(server, op="answer", session=sid, text="square", turn=1)  # the reply was lost; resent
    assert again["repeated"] is True and again["prompt"] == first["prompt"] and again["turn"] == 1
    wrong = _request(server, op="answer", session=sid, text="purple", turn=5)
    assert wrong["error"]["code"] == "turn_mismatch" and "next is turn 2" in wrong["error"]["message"]
    _request(server, op="answer", session=sid, text="purple", turn=2)
    said = [t["text"] for t in _request(server, op="snapshot", session=sid)["snapshot"]["transcript"]
            if t["role"] == "person"]
    assert said == ["square", "purple"]


def test_a_failed_write_applies_nothing(tmp_path: Path) -> None:
    db = tmp_path / "s.db"
    server = Server(SQLiteStore(db, timeout=0.2))
    sid = _request(server, op="start", scene=FIG6, flow="thesis")["session"]
    blocker = sqlite3.connect(db, isolation_level=None)
    blocker.execute("BEGIN EXCLUSIVE")  # another process holds the file
    failed = _request(server, op="answer", session=sid, text="square", turn=1)
    assert failed["error"]["code"] == "store"
    blocker.execute("ROLLBACK")
    blocker.close()
    retried = _request(server, op="answer", session=sid, text="square", turn=1)  # the client retries
    assert "error" not in retried and retried["turn"] == 1 and "repeated" not in retried
    said = [t["text"] for t in _request(server, op="snapshot", session=sid)["snapshot"]["transcript"]
            if t["role"] == "person"]
    assert said == ["square"]  # applied once, not twice


def test_resume_never_overwrites_another_session() -> None:
    server = Server(MemoryStore())
    sid = _request(server, op="start", scene=FIG6, flow="thesis")["session"]
    other = _request(server, op="start", scene=FIG6, flow="thesis")["session"]
    _request(server, op="answer", session=other, text="square")
    snap = _request(server, op="snapshot", session=sid)["snapshot"]
    refused = _request(server, op="resume", snapshot=snap, flow="thesis", session=other)
    assert refused["error"]["code"] == "session_exists"
    assert _request(server, op="prompt", session=other)["turn"] == 1  # untouched
    made = _request(server, op="resume", snapshot=snap, flow="thesis")
    assert len(made["session"]) == 32 and made["session"] not in (sid, other)  # made by the server
    for bad in ("x" * 65, "../a", "", 7):
        assert _request(server, op="prompt", session=bad)["error"]["code"] == "bad_request"


def test_live_sessions_are_bounded_and_released() -> None:
    server = Server(MemoryStore())
    server.sessions.max_live = 5
    ids = [_request(server, op="start", scene=FIG6, flow="thesis")["session"] for _ in range(40)]
    machine = server.engine("thesis").flow
    assert machine.live_sessions == 5 and _request(server, op="ping")["sessions"] == 5
    assert _request(server, op="answer", session=ids[0], text="square")["prompt"]["kind"] == "color"  # revived
    for _ in range(200):  # failed starts leave nothing on the machine
        assert _request(server, op="start", scene=FIG6, flow="thesis", locale="xx")["error"]["code"] == "session"
    assert machine.live_sessions == 5


def test_finished_sessions_are_not_counted_live() -> None:
    server = Server(MemoryStore())
    empty = {"width": 100, "height": 100, "objects": []}
    reply = _request(server, op="start", scene=empty, flow="adaptive")
    assert reply["finished"] is True and _request(server, op="ping")["sessions"] == 0
    assert _request(server, op="prompt", session=reply["session"])["finished"] is True  # still in the store


def test_open_store_kinds(tmp_path: Path) -> None:
    assert isinstance(open_store("memory"), MemoryStore)
    assert isinstance(open_store(str(tmp_path / "x.db")), SQLiteStore)


def test_a_fleet_survives_servers_killed_mid_dialogue(redis_url: str) -> None:
    """3 real servers on one real Redis, 60 robots, a server stopped and restarted every 0.5 s
    (SIGKILL and SIGTERM in turn): every dialogue ends, no acknowledged answer is lost, none is
    applied twice."""
    from itr_engine.bench.fleet import bench_fleet

    report = bench_fleet(servers=3, robots=60, chaos=0.5, redis=redis_url, think=0.3)
    assert report["kills"] >= 1 and report["clean_stops"] >= 1, report
    assert report["dialogues_finished"] == 60 and report["identified"] == 60
    assert report["acknowledged_lost"] == 0 and report["applied_twice"] == 0


def test_one_connection_may_start_only_so_many_sessions() -> None:
    from itr_engine.serve.server import Connection

    server, connection = Server(MemoryStore()), Connection(limit=3)
    line = json.dumps({"op": "start", "id": 1, "scene": FIG6, "flow": "thesis"})
    replies = [json.loads(server.handle(line, connection)) for _ in range(4)]
    assert ["error" in r for r in replies] == [False, False, False, True]
    assert replies[-1]["error"]["code"] == "too_many"
    assert "error" not in json.loads(server.handle(line, Connection(limit=3)))  # another connection may


def test_a_prior_weight_is_bounded() -> None:
    server = Server(MemoryStore())
    for weight in (10**400, -1, 1e13):
        reply = _request(server, op="start", scene=FIG6, flow="adaptive", prior={"0": weight})
        assert reply["error"]["code"] == "session" and len(reply["error"]["message"]) < 200


def test_a_stopped_redis_is_an_error_reply_and_the_server_goes_on(redis_server: RedisServer) -> None:
    import signal

    redis = redis_server.proc
    server = TcpServer(redis_server.url).start()
    try:
        with server.client() as client:
            sid = client.request("start", scene=FIG6, flow="thesis")["session"]
            redis.send_signal(signal.SIGSTOP)  # Redis stops answering
            reply = client.send_raw(json.dumps({"op": "answer", "id": 1, "session": sid, "text": "square"}))
            assert reply["error"]["code"] == "store"
            assert client.request("ping")["pong"] is True
            redis.send_signal(signal.SIGCONT)
            assert client.request("answer", session=sid, text="square", turn=1)["turn"] == 1
    finally:
        redis.send_signal(signal.SIGCONT)
        server.stop()
