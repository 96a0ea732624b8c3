"""Session stores are plug-ins of ``itr_engine.stores``, chosen by the URL scheme: a store a
distribution registers by entry point serves sessions with no change to the engine."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path

import pytest

from itr_engine import PluginError
from itr_engine.errors import StoreError
from itr_engine.plugins import STORES, Registry
from itr_engine.serve.guarded_store import GuardedStore
from itr_engine.serve.store import MemoryStore, RedisStore, SQLiteStore, open_store, store_scheme
from itr_engine.testing import plugin_distribution

from ..conftest import SCENES
from ..helpers import run
from .conftest import TcpServer

FIG6 = json.loads((SCENES / "figure6.json").read_text())

#: A store of one JSON file (``jsonfile://PATH``), every write a compare-and-set, as a
#: third party would write one; ``broken://`` raises when opened, ``flaky://`` when read.
FIXTURE = '''
import json, threading
from pathlib import Path

from itr_engine.errors import StoreConflict
from itr_engine.serve import Stored


class JsonFileStore:
    def __init__(self, url, *, expire=None):
        self.path = Path(url.split("://", 1)[1])
        self.lock = threading.Lock()
        if not self.path.exists():
            self.path.write_text("{}")

    def _all(self):
        return json.loads(self.path.read_text())

    def get(self, session_id):
        found = self._all().get(session_id)
        return Stored(found["record"], found["version"]) if found else None

    def put(self, session_id, record, *, version):
        with self.lock:
            data = self._all()
            if (data[session_id]["version"] if session_id in data else None) != version:
                raise StoreConflict(f"session {session_id} changed since version {version}")
            data[session_id] = {"record": record, "version": (version or 0) + 1}
            self.path.write_text(json.dumps(data))
            return data[session_id]["version"]

    def delete(self, session_id):
        with self.lock:
            data = self._all()
            data.pop(session_id, None)
            self.path.write_text(json.dumps(data))

    def ids(self):
        return sorted(self._all())

    def purge(self):
        return 0

    def close(self):
        pass


class Flaky(JsonFileStore):
    def get(self, session_id):
        raise OSError("the disk is gone")


class Tuples(JsonFileStore):
    """Every method returns the wrong type (a plain tuple, text, None)."""

    def get(self, session_id):
        found = super().get(session_id)
        return tuple(found) if found else None

    def put(self, session_id, record, *, version):
        return str(super().put(session_id, record, version=version))

    def ids(self):
        return ",".join(super().ids())

    def purge(self):
        return None


class Taken(JsonFileStore):
    """Refuses every new session as if it existed (a store whose versions are off by one)."""

    def put(self, session_id, record, *, version):
        if version is None:
            raise StoreConflict(f"session {session_id} is taken")
        return super().put(session_id, record, version=version)


def broken(url, *, expire=None):
    raise ConnectionRefusedError("the database is down")
'''


@pytest.fixture
def store_plugin(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Registry]:
    """A distribution with two store plug-ins, installed for this test (and the servers it
    starts) only, and a registry that finds them."""
    plugin_distribution(tmp_path, "itr_store_fixture", FIXTURE, {STORES: {
        "jsonfile": "itr_store_fixture:JsonFileStore", "broken": "itr_store_fixture:broken",
        "flaky": "itr_store_fixture:Flaky", "tuples": "itr_store_fixture:Tuples",
        "taken": "itr_store_fixture:Taken"}})
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setenv("PYTHONPATH", str(tmp_path))
    yield Registry()


def test_a_store_registered_by_entry_point_is_chosen_by_its_scheme(store_plugin: Registry, tmp_path: Path) -> None:
    url = f"jsonfile://{tmp_path / 'sessions.json'}"
    store = open_store(url, registry=store_plugin)
    assert isinstance(store, GuardedStore) and type(store.store).__name__ == "JsonFileStore"
    server = TcpServer(url).start()  # the server process finds the plug-in the same way
    try:
        with server.client() as client:
            sid = client.request("start", scene=FIG6, flow="thesis")["session"]
            assert client.request("answer", session=sid, text="square")["prompt"]["kind"] == "color"
    finally:
        server.stop()
    kept = json.loads((tmp_path / "sessions.json").read_text())
    assert list(kept) == [sid] and kept[sid]["version"] == 2
    stored = store.get(sid)
    assert stored is not None and stored.version == 2


def test_a_store_plugin_that_raises_is_named(store_plugin: Registry) -> None:
    with pytest.raises(PluginError, match=r"'broken' \(itr_engine.stores\).*ConnectionRefusedError: the database"):
        open_store("broken://db", registry=store_plugin)
    assert isinstance(open_store("memory", registry=store_plugin), MemoryStore)  # the others keep working


def test_a_store_plugin_that_raises_at_work_is_named_and_the_server_goes_on(store_plugin: Registry,
                                                                          tmp_path: Path) -> None:
    server = TcpServer(f"flaky://{tmp_path / 'sessions.json'}").start()
    try:
        with server.client() as client:
            sid = client.request("start", scene=FIG6, flow="thesis")["session"]
            reply = client.send_raw(json.dumps({"op": "answer", "id": 2, "session": sid, "text": "square"}))
            assert reply["error"]["code"] == "plugin"
            assert "'flaky' (itr_engine.stores): get() raised OSError: the disk is gone" in reply["error"]["message"]
            assert client.request("ping")["pong"] is True
    finally:
        server.stop()


def test_a_store_plugin_returning_the_wrong_types_is_named(store_plugin: Registry, tmp_path: Path) -> None:
    """A get() returning a plain tuple once gave {"code": "internal", "message": "AttributeError: 'tuple'
    object has no attribute 'record'"}; each method's return is checked against the protocol."""
    store = open_store(f"tuples://{tmp_path / 'sessions.json'}", registry=store_plugin)
    with pytest.raises(PluginError, match=r"'tuples' \(itr_engine.stores\): put\(\) returned a str, not the new"):
        store.put("s1", {"a": 1}, version=None)
    with pytest.raises(PluginError, match=r"'tuples' .*get\(\) returned a tuple of 2, not None or a Stored"):
        store.get("s1")
    assert store.get("nobody") is None
    with pytest.raises(PluginError, match=r"'tuples' .*ids\(\) returned a str, not a list of session ids"):
        store.ids()
    with pytest.raises(PluginError, match=r"'tuples' .*purge\(\) returned None, not how many"):
        store.purge()


def test_a_conflict_on_a_new_sessions_first_write_does_not_blame_the_request(store_plugin: Registry,
                                                                             tmp_path: Path) -> None:
    """It once said "session_exists ... resume under a new id (leave 'session' out ...)" to a
    request that had left 'session' out."""
    server = TcpServer(f"taken://{tmp_path / 'sessions.json'}").start()
    try:
        with server.client() as client:
            reply = client.send_raw(json.dumps({"op": "start", "id": 1, "scene": FIG6, "flow": "thesis"}))
            assert reply["error"]["code"] == "conflict"
            message = reply["error"]["message"]
            assert "a new id this server made" in message and "leave 'session' out" not in message
            assert client.request("ping")["pong"] is True
    finally:
        server.stop()


def test_itr_store_purge_works_on_a_plugin_store_and_check_says_it_cannot(store_plugin: Registry,
                                                                          tmp_path: Path) -> None:
    url = f"jsonfile://{tmp_path / 'sessions.json'}"
    with store_plugin.active():  # the command opens the store through the current registry
        code, out, err = run("store", "purge", "--store", url)
        assert (code, err) == (0, "") and out.startswith("jsonfile: 0 sessions with no answer for")
        code, _, err = run("store", "check", "--store", url)
    assert code == 1 and "not a jsonfile store; use the tools of the store plug-in 'jsonfile'" in err


def test_an_unknown_scheme_lists_the_known_ones(tmp_path: Path) -> None:
    with pytest.raises(StoreError, match=r"'postgresql' \(known: memory, redis, rediss, sqlite, unix; a path is a "):
        open_store("postgresql://db.local/itr")
    assert "postgresql" not in Registry().names(STORES)


def test_the_built_in_stores_by_scheme(tmp_path: Path, redis_url: str) -> None:
    assert [store_scheme(s) for s in (None, "memory", "memory://", "x.db", "/a/b://c", "sqlite:///a.db",
                                      "Redis://h", "unix:///tmp/r.sock")] == [
        "memory", "memory", "memory", "sqlite", "sqlite", "sqlite", "redis", "unix"]
    for spec, kind in ((None, MemoryStore), ("memory://", MemoryStore), (str(tmp_path / "a.db"), SQLiteStore),
                       (f"sqlite://{tmp_path / 'b.db'}", SQLiteStore), (redis_url, RedisStore)):
        store = open_store(spec)
        assert isinstance(store, kind), spec
        store.close()
    assert (tmp_path / "b.db").is_file()
