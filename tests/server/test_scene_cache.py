"""The server's scenes, kept once per digest (``itr_engine.serve.sessions``): the accounting is a
running total, O(1) per start or revival, bounded in objects and in scenes; every cached
session of one scene shares one Scene; the cached sessions' scenes are within the budget (a
session whose scene is let go is detached, and comes back from the store); a revival with the
scene kept reads nothing of it and takes the policy's choice its older copy made."""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from itr_engine.bench.serve import large_scene
from itr_engine.policies.builtin import InformationGainPolicy
from itr_engine.scene import Scene
from itr_engine.serve import Server, SQLiteStore
from itr_engine.serve import records as records_module
from itr_engine.serve import sessions as sessions_module
from itr_engine.serve.client import Client

from ..helpers import TcpServer


def _ask(server: Server, **request: Any) -> dict[str, Any]:
    reply: dict[str, Any] = json.loads(server.handle(json.dumps(request)))
    assert "error" not in reply, reply
    return reply


def _scene(seed: int, objects: int = 1) -> dict[str, Any]:
    return large_scene(seed, objects).to_dict()


def _tiny(i: int) -> dict[str, Any]:
    return {"width": 640, "height": 480, "objects": [
        {"id": 0, "shape": "square", "color": "red", "bbox": [i % 600, i // 600, 5, 5]},
        {"id": 1, "shape": "circle", "color": "blue", "bbox": [100, 100, 5, 5]}]}


def _rss(pid: int) -> int:
    found = re.search(r"VmRSS:\s+(\d+) kB", Path(f"/proc/{pid}/status").read_text())
    assert found
    return int(found.group(1)) * 1024


def _totals(server: Server) -> tuple[int, int]:
    s = server.sessions
    return (sum(len(k.scene.objects) for k in s._scenes.values()),
            sum(len(live.session.scene.objects) for live in s._live.values()))


@pytest.fixture
def two(tmp_path: Path) -> Iterator[tuple[Server, Server]]:
    db = tmp_path / "s.db"
    a, b = SQLiteStore(db), SQLiteStore(db)
    yield Server(a), Server(b)
    a.close()
    b.close()


class _Counted(list):  # type: ignore[type-arg]
    """A scene's objects that count how often their length is asked."""

    asked = 0

    def __len__(self) -> int:
        _Counted.asked += 1
        return super().__len__()


def test_keeping_a_scene_does_not_walk_the_other_scenes_kept(two: tuple[Server, Server]) -> None:
    server, _ = two
    for i in range(20):
        _ask(server, op="start", scene=_tiny(i))
    for kept in server.sessions._scenes.values():  # every scene kept so far now counts its length
        object.__setattr__(kept.scene, "objects", _Counted(kept.scene.objects))
    _Counted.asked = 0
    for i in range(20, 30):
        _ask(server, op="start", scene=_tiny(i))
    assert _Counted.asked == 0  # (before: every start summed the objects of every scene kept, under the lock)
    assert (server.sessions._scene_objects, server.sessions._live_objects) == _totals(server)


def test_the_scenes_kept_are_bounded_in_number_and_objects_and_the_totals_hold(
        two: tuple[Server, Server], monkeypatch: pytest.MonkeyPatch) -> None:
    server, other = two
    monkeypatch.setattr(sessions_module, "MAX_SCENES", 25)
    sids = [_ask(server, op="start", scene=_tiny(i))["session"] for i in range(60)]
    assert len(server.sessions._scenes) == 25  # (before: 60 two-object scenes, within the 200,000 objects)
    assert len(server.sessions._live) == 25  # the sessions on the scenes let go are detached
    for sid in sids[:5] + sids[-5:]:  # answered here and on the other server: every one comes back
        _ask(other, op="answer", session=sid, text="help")
        _ask(server, op="answer", session=sid, text="red")
    _ask(server, op="close", session=sids[-1])
    assert (server.sessions._scene_objects, server.sessions._live_objects) == _totals(server)
    assert server.sessions.live_count() == len(server.sessions._live) <= 25
    monkeypatch.setattr(sessions_module, "MAX_SCENE_OBJECTS", 20)
    _ask(server, op="start", scene=_tiny(999))
    assert server.sessions._scene_objects <= 20
    assert (server.sessions._scene_objects, server.sessions._live_objects) == _totals(server)


def test_sessions_of_one_scene_share_one_scene(two: tuple[Server, Server]) -> None:
    server, other = two
    scene = _scene(1, 300)
    sids = [_ask(server, op="start", scene=scene)["session"] for _ in range(5)]
    cached = [server.sessions._live[sid].session.scene for sid in sids]
    assert all(s is cached[0] for s in cached)  # (before: five Scenes of 300 objects each)
    assert server.sessions._scene_objects == 300 and server.sessions._live_objects == 1500
    for sid in sids:  # revived on the other server: one Scene there too
        _ask(other, op="answer", session=sid, text="help")
    revived = [other.sessions._live[sid].session.scene for sid in sids]
    assert all(s is revived[0] for s in revived)


def test_the_cached_sessions_are_bounded_by_their_objects(two: tuple[Server, Server],
                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    server, _ = two
    monkeypatch.setattr(sessions_module, "MAX_LIVE_OBJECTS", 1000)
    sids = [_ask(server, op="start", scene=_scene(1, 300))["session"] for _ in range(5)]
    assert list(server.sessions._live) == sids[-3:]  # 900 objects: the two oldest detached
    assert server.sessions._live_objects == 900
    reply = _ask(server, op="answer", session=sids[0], text="help")  # comes back from the store
    assert not reply["finished"] and list(server.sessions._live) == [*sids[-2:], sids[0]]


def test_a_revival_with_the_scene_kept_reads_nothing_of_it_and_does_not_choose_again(
        two: tuple[Server, Server], monkeypatch: pytest.MonkeyPatch) -> None:
    a, b = two
    unpacked: list[str] = []
    chosen: list[int] = []
    unpack, choose = records_module.unpack_scene, InformationGainPolicy.choose

    def counting_unpack(sid: str, packed: dict[str, str]) -> Scene:
        unpacked.append(sid)
        return unpack(sid, packed)

    def counting_choose(self: InformationGainPolicy, candidates: Any, **kw: Any) -> Any:
        chosen.append(len(candidates))
        return choose(self, candidates, **kw)

    monkeypatch.setattr(sessions_module, "unpack_scene", counting_unpack)
    monkeypatch.setattr(InformationGainPolicy, "choose", counting_choose)
    sid = _ask(a, op="start", scene=_scene(3, 400))["session"]
    assert (len(unpacked), len(chosen)) == (0, 1)
    chosen.clear()
    first = _ask(b, op="answer", session=sid, text="help")  # b reads the scene once, chooses once
    assert (len(unpacked), len(chosen)) == (1, 1)
    unpacked.clear()
    chosen.clear()
    for server, text in ((a, "help"), (b, "blah"), (a, "help"), (b, "what")):  # each answer revives the session
        reply = _ask(server, op="answer", session=sid, text=text)
        assert reply["prompt"]["candidates"] == first["prompt"]["candidates"]
    assert unpacked == []  # (kept by digest: never unpacked again)
    assert chosen == []  # (before: each revival chose the question again, 10,000 objects: tens of ms)
    narrowed = _ask(a, op="answer", session=sid, text="red")  # an answer that narrows: a new choice
    assert len(narrowed["prompt"]["candidates"]) < 400 and len(chosen) == 1


def test_a_real_server_holds_one_scene_for_many_starts_of_it(tmp_path: Path) -> None:
    """Ten more starts of one 10,000-object scene on a real server: its memory grows by what the
    sessions hold of their own (under half a megabyte each), not by ten scenes (about 10 MB
    each: 97 MB before, each start kept a Scene of its own)."""
    server = TcpServer(str(tmp_path / "s.db")).start()
    try:
        assert server.proc is not None
        scene = large_scene(5, 10_000)
        compact = {"width": scene.width, "height": scene.height, "objects": [
            {"id": o.id, "bbox": list(o.bbox), "shape": o.shape, "color": o.color} for o in scene.objects]}
        with Client.connect(server.port, timeout=120) as client:
            for _ in range(2):  # (the first start's parsing and the allocator's arenas are not counted)
                client.request("start", scene=compact)
            before = _rss(server.proc.pid)
            sids = [client.request("start", scene=compact)["session"] for _ in range(10)]
            grown = _rss(server.proc.pid) - before
            assert client.request("ping")["sessions"] == 12
            assert client.request("answer", session=sids[0], text="red")["prompt"]["candidates"]
        assert grown < 40 * 2**20, f"{grown / 2**20:.0f} MB for ten starts of one scene"
    finally:
        server.stop()


def test_sessions_resumed_from_snapshots_of_one_scene_share_it(two: tuple[Server, Server]) -> None:
    server, _ = two
    sid = _ask(server, op="start", scene=_scene(2, 200))["session"]
    snapshot = _ask(server, op="snapshot", session=sid)["snapshot"]
    resumed = [_ask(server, op="resume", snapshot=snapshot)["session"] for _ in range(4)]
    scenes = {id(server.sessions._live[s].session.scene) for s in [sid, *resumed]}
    assert len(scenes) == 1  # (before: each resume read a Scene of its own, outside the budget)
    assert server.sessions._scene_objects == 200
    bad = {**snapshot, "scene": {"width": 0, "height": 1, "objects": []}}
    reply = json.loads(server.handle(json.dumps({"op": "resume", "snapshot": bad})))
    assert reply["error"]["code"] == "bad_snapshot" and "width" in reply["error"]["message"]


def test_the_bench_reports_answers_that_narrow_nothing_apart_and_refuses_an_empty_scene() -> None:
    from itr_engine.bench.serve import STILL, bench_serve_objects
    from itr_engine.errors import SceneError

    report = bench_serve_objects(40, dialogues=1, turns=2)
    for prefix in ("", "baseline_"):
        for mode in ("cached", "uncached"):
            still, every = report[f"{prefix}{mode}_still_ms"], report[f"{prefix}{mode}_ms"]
            assert still["answers"] >= len(STILL) and every["answers"] > still["answers"]
            assert every["max"] >= still["max"] >= still["p50"] > 0
    with pytest.raises(SceneError, match="at least 1 object"):
        bench_serve_objects(0)
