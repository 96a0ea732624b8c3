"""What the stores promise about damaged records and the URLs that name them (review 27: M4,
L1-L4): a damaged record is left out of a listing and counted, ``itr store check`` resumes each
record as a server would and counts the rest by kind, a scheme is one in any case and never a
file in the current directory, a prior is checked in the snapshot, a bookmark is not a session,
a version is bounded, a padded scene is refused."""

from __future__ import annotations

import base64
import hashlib
import json
import sqlite3
import zlib
from pathlib import Path
from typing import Any

import pytest

from itr_engine.errors import StoreError
from itr_engine.serve import MemoryStore, RedisStore, Server, SQLiteStore, open_store, store_scheme
from itr_engine.serve.records import DamagedRecord, pack_scene, unpack_scene, version

from ..helpers import TcpServer, run

SCENE = {"width": 64, "height": 48, "objects": [
    {"id": 0, "shape": "square", "color": "red", "bbox": [1, 1, 5, 5]},
    {"id": 1, "shape": "circle", "color": "red", "bbox": [20, 1, 5, 5]},
    {"id": 2, "shape": "circle", "color": "blue", "bbox": [40, 1, 5, 5]}]}


def _ask(server: Server, **request: Any) -> dict[str, Any]:
    reply: dict[str, Any] = json.loads(server.handle(json.dumps(request)))
    return reply


def _start(server: Server, flow: str = "thesis") -> str:
    reply = _ask(server, op="start", flow=flow, scene=SCENE)
    assert reply.get("ok"), reply
    return str(reply["session"])


# -- M4: one damaged record does not break the listing ---------------------------------------------
def test_a_damaged_record_is_left_out_of_a_real_servers_listing_and_counted(tmp_path: Path) -> None:
    db = tmp_path / "s.db"
    server = TcpServer(str(db)).start()
    try:
        with server.client() as client:
            sids = [client.request("start", flow="thesis", scene=SCENE)["session"] for _ in range(3)]
        with sqlite3.connect(db) as raw:  # as the review did: a version by hand, a record not JSON
            raw.execute("UPDATE sessions SET version = '2.5' WHERE id = ?", (sids[0],))
            raw.execute("UPDATE sessions SET data = 'not json' WHERE id = ?", (sids[1],))
        with server.client() as client:
            first = client.request("sessions", limit=100)
            answer = client.send_raw(json.dumps({"op": "answer", "session": sids[0], "text": "red"}))
    finally:
        server.stop()
    assert [s["session"] for s in first["sessions"]] == [sids[2]] and first["skipped"] == 2
    assert answer["error"]["code"] == "store" and "version '2.5'" in answer["error"]["message"]


def test_the_listing_logs_each_damaged_record_once(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    store = SQLiteStore(tmp_path / "s.db")
    server = Server(store)
    good, bad = _start(server), _start(server)
    store._db.execute("UPDATE sessions SET data = '[1]' WHERE id = ?", (bad,))
    for _ in range(3):
        reply = _ask(server, op="sessions")
        assert [s["session"] for s in reply["sessions"]] == [good] and reply["skipped"] == 1
    assert capsys.readouterr().err.count(f"session {bad}: the stored record is not a JSON object") == 1
    store.close()


def test_a_redis_key_of_another_type_is_left_out_of_the_listing(redis_url: str) -> None:
    import redis

    store = RedisStore(redis_url)
    server = Server(store)
    good = _start(server)
    raw = redis.Redis.from_url(redis_url)
    raw.rpush(RedisStore.PREFIX + "listed", "a")  # a list under the sessions' prefix
    raw.sadd(RedisStore.PREFIX + "aset", "a")
    try:
        reply = _ask(server, op="sessions")
        assert [s["session"] for s in reply["sessions"]] == [good] and reply["skipped"] == 2
        answer = _ask(server, op="answer", session="listed", text="red")
        assert answer["error"]["code"] == "store" and "a Redis list" in answer["error"]["message"]
        assert _ask(server, op="close", session="listed")["closed"]  # a damaged record can be removed
        assert _ask(server, op="sessions")["skipped"] == 1
    finally:
        raw.flushdb()
        store.close()


def test_a_store_that_fails_is_still_an_error_not_an_empty_listing(tmp_path: Path) -> None:
    store = SQLiteStore(tmp_path / "s.db")
    server = Server(store)
    _start(server)
    store._db.execute("DROP TABLE sessions")
    assert _ask(server, op="sessions")["error"]["code"] == "store"
    store.close()


# -- L1: itr store check resumes every record as a server would -----------------------------------
def test_store_check_never_crashes_and_counts_only_what_a_server_resumes(tmp_path: Path) -> None:
    db = tmp_path / "s.db"
    store = SQLiteStore(db)
    server = Server(store)
    good = [_start(server), _start(server, "adaptive")]
    forged = _start(server)
    record = store.get(forged)
    assert record is not None
    put = store._db.execute
    put("INSERT INTO sessions VALUES ('mark', ?, 1e12, 1)", (json.dumps({"bookmark": good[0], "format": 2}),))
    put("INSERT INTO sessions VALUES ('pass', ?, 1e12, 1)", (json.dumps({**record.record, "flow": "../../etc/pw"}),))
    put("INSERT INTO sessions VALUES ('kinds', ?, 1e12, 1)",
        (json.dumps({**record.record, "snapshot": {**record.record["snapshot"], "kinds": "x"}}),))
    put("INSERT INTO sessions VALUES ('old', ?, 1e12, 1)",  # format 1, its snapshot without its scene
        (json.dumps({"flow": "thesis", "snapshot": record.record["snapshot"], "turns": 0}),))
    put("INSERT INTO sessions VALUES ('prior', ?, 1e12, 1)",
        (json.dumps({**record.record, "snapshot": {**record.record["snapshot"], "prior": [[99999, 1]]}}),))
    store.close()
    code, out, err = run("store", "check", "--store", str(db))
    assert (code, err) == (1, "")
    assert "8 sessions, 4 readable" in out  # the three started and the bookmark
    assert "1 unknown_flow: first" in out and "3 bad_snapshot: first" in out
    code, out, _ = run("store", "check", "--store", str(db), "--json")
    report = json.loads(out)
    assert report["problems"] == {"unknown_flow": 1, "bad_snapshot": 3}
    assert report["readable"] == 4 and "etc/pw" in json.dumps(report["first"])


# -- L2: store URLs ---------------------------------------------------------------------------------
@pytest.mark.parametrize("spec", ["SQLITE://{}", "Sqlite://{}", "sqlite://{}", "{}"])
def test_the_sqlite_scheme_in_any_case_opens_the_file_named(tmp_path: Path, spec: str) -> None:
    path = tmp_path / "x.db"
    store = open_store(spec.format(path))
    assert isinstance(store, SQLiteStore) and Path(store.path) == path
    store.close()
    assert path.is_file()


@pytest.mark.parametrize("spec", ["memory", "MEMORY", "Memory", "memory:", "memory://"])
def test_memory_in_any_spelling_is_the_memory_store(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                      spec: str) -> None:
    monkeypatch.chdir(tmp_path)
    assert isinstance(open_store(spec), MemoryStore) and store_scheme(spec) == "memory"
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("spec", ["", " ", "sqlite://", "SQLITE://", "sqlite:", ":memory:", "sqlite://:memory:"])
def test_a_spec_naming_no_file_is_refused_and_makes_none(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                          spec: str) -> None:
    monkeypatch.chdir(tmp_path)
    with pytest.raises(StoreError):
        open_store(spec)
    assert list(tmp_path.iterdir()) == []


def test_serve_with_an_empty_store_is_a_usage_error(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.chdir(tmp_path)
    for argv in (("serve", "--stdio", "--store", ""), ("store", "purge", "--store", ""),
                 ("store", "check", "--store", " ")):
        with pytest.raises(SystemExit) as stop:
            run(*argv)
        assert stop.value.code == 2 and "not nothing" in capsys.readouterr().err, argv
    assert list(tmp_path.iterdir()) == []  # (it made a SQLite file named 'memory' here)


def test_a_tilde_is_the_home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("HOME", str(tmp_path))
    store = open_store("sqlite://~/x.db")
    assert isinstance(store, SQLiteStore) and Path(store.path) == tmp_path / "x.db"
    store.close()


# -- L3: the prior in a snapshot -------------------------------------------------------------------
@pytest.mark.parametrize("prior", [[[True, 3]], [[0, "3"]], [[99999, 1]], [[0, -1]], [[0, 1e13]], [[0, 1], [0, 2]],
                                   "x", [[0]], [0]])
def test_a_bad_prior_in_a_snapshot_is_bad_snapshot(prior: Any) -> None:
    server = Server()
    snapshot = _ask(server, op="snapshot", session=_start(server))["snapshot"]
    reply = _ask(server, op="resume", snapshot={**snapshot, "prior": prior})
    assert reply["error"]["code"] == "bad_snapshot" and "prior" in reply["error"]["message"]
    assert _ask(server, op="resume", snapshot={**snapshot, "prior": [[1, 2], [0, 0.5]]}).get("ok")


# -- L4: a bookmark, a version, a scene bomb -------------------------------------------------------
def test_a_bookmark_read_as_a_session_is_a_store_error() -> None:
    store = MemoryStore()
    server = Server(store)
    sid = _start(server)
    store.put("mark", {"bookmark": sid}, version=None)
    reply = _ask(server, op="answer", session="mark", text="red")
    assert reply["error"]["code"] == "store" and f"bookmark of session {sid!r}" in reply["error"]["message"]
    assert _ask(server, op="answer", session=sid, text="red").get("ok")


def test_a_redis_version_past_two_to_the_53_is_damaged(redis_url: str) -> None:
    import redis

    store = RedisStore(redis_url)
    server = Server(store)
    sid = _start(server)
    raw = redis.Redis.from_url(redis_url)
    raw.hset(RedisStore.PREFIX + sid, "v", str(10**40))
    try:
        reply = _ask(server, op="answer", session=sid, text="red")
        assert reply["error"]["code"] == "store" and "not a whole number from 1 to 2^53" in reply["error"]["message"]
        assert raw.hget(RedisStore.PREFIX + sid, "v") == str(10**40).encode()  # nothing written over it
    finally:
        raw.flushdb()
        store.close()
    assert version("s", 2**53) == 2**53
    for bad in (2**53 + 1, "9" * 30, "1e3", "2.0", 0, True):
        with pytest.raises(DamagedRecord):
            version("s", bad)


def _packed(text: bytes) -> dict[str, str]:
    return {"digest": hashlib.sha256(text).hexdigest(), "zlib": base64.b64encode(zlib.compress(text, 9)).decode()}


def test_a_padded_scene_with_a_good_digest_is_refused(monkeypatch: pytest.MonkeyPatch) -> None:
    from itr_engine import Scene
    from itr_engine.serve import records

    packed = pack_scene(Scene.from_dict(SCENE))
    text = zlib.decompress(base64.b64decode(packed["zlib"]))
    assert unpack_scene("s", _packed(text)).to_dict() == Scene.from_dict(SCENE).to_dict()
    with pytest.raises(DamagedRecord, match="padded"):
        unpack_scene("s", _packed(text[:-1] + b" " * 1000 + b"}"))
    with monkeypatch.context() as patch, pytest.raises(DamagedRecord, match="malformed"):
        patch.setattr(records, "MAX_PACKING", 10**6)  # (else refused as a bomb first)
        unpack_scene("s", _packed(b"[" * 100_000 + b"]" * 100_000))  # nested past Python's stack
    bomb = _packed(text[:-1] + b" " * (60 * 2**20) + b"}")  # 60 MiB of whitespace: about 60 KB packed
    with pytest.raises(DamagedRecord, match="unpacks to over"):
        unpack_scene("s", bomb)


# -- the re-check of review 27 -------------------------------------------------------------------
def test_a_record_nested_past_the_parsers_depth_is_skipped_not_internal(tmp_path: Path) -> None:
    """Before: 3,000 bytes of nested arrays made every ``sessions`` listing ``internal``
    (RecursionError) and ``itr store check`` a traceback."""
    store = SQLiteStore(tmp_path / "s.db")
    server = Server(store)
    good, bad = _start(server), _start(server)
    store._db.execute("UPDATE sessions SET data = ? WHERE id = ?", ("[" * 100_000 + "]" * 100_000, bad))
    reply = _ask(server, op="sessions")
    assert [s["session"] for s in reply["sessions"]] == [good] and reply["skipped"] == 1
    server2 = Server(store)  # (one that has not cached it)
    assert _ask(server2, op="prompt", session=bad)["error"]["code"] == "store"
    store.close()


def test_a_record_naming_another_scenes_digest_is_not_taken_for_that_scene(tmp_path: Path) -> None:
    """Before: a server that kept scene A took a record edited to name A's digest (its own packed
    scene B kept) for A, unread, and wrote A back into it at the next answer, as sound."""
    store = SQLiteStore(tmp_path / "s.db")
    first = Server(store)
    blue = {**SCENE, "objects": [{**o, "color": "blue", "shape": "circle"} for o in SCENE["objects"]]}
    a = _start(first)
    b = str(_ask(first, op="start", flow="thesis", scene=blue)["session"])
    second = Server(store)
    assert _ask(second, op="prompt", session=a).get("ok")  # the second server keeps A's scene now
    stored = store.get(b)
    assert stored is not None
    record = json.loads(json.dumps(stored.record))
    record["scene"]["digest"] = json.loads(json.dumps(store.get(a).record))["scene"]["digest"]  # type: ignore[union-attr]
    store.put(b, record, version=stored.version)
    reply = _ask(second, op="snapshot", session=b)
    assert reply["error"]["code"] == "store" and "digest" in reply["error"]["message"]
    store.close()
