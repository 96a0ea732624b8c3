"""Stored records of format 2 (``itr_engine.serve.records``): the scene is packed once per
session and carried as it is, so an answer neither writes the scene out again nor reads it
back (a server reads a scene once and keeps it by digest); records of format 1 (the scene in
the snapshot) are still read; a damaged packed scene is a ``store`` error and ``itr store
check`` finds it."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from itr_engine.bench.serve import large_scene
from itr_engine.prompts import Prompt
from itr_engine.scene import Scene, SceneObject
from itr_engine.serve import Server, SQLiteStore
from itr_engine.serve.records import RECORD_FORMAT, pack_scene
from itr_engine.simulate import truthful_answer

OBJECTS = 2000


def _ask(server: Server, **request: Any) -> dict[str, Any]:
    reply: dict[str, Any] = json.loads(server.handle(json.dumps(request)))
    return reply


@pytest.fixture
def two(tmp_path: Path) -> Iterator[tuple[Server, Server, SQLiteStore]]:
    db = tmp_path / "s.db"
    a, b, raw = SQLiteStore(db), SQLiteStore(db), SQLiteStore(db)
    yield Server(a), Server(b), raw
    for store in (a, b, raw):
        store.close()


def _counting(monkeypatch: pytest.MonkeyPatch) -> dict[str, int]:
    """How often a scene is written out (``Scene.to_dict``) or read (``Scene.from_dict``) from now on."""
    calls = {"to_dict": 0, "from_dict": 0}
    to_dict, from_dict = Scene.to_dict, Scene.from_dict.__func__  # type: ignore[attr-defined]

    def counted_to_dict(self: Scene) -> dict[str, Any]:
        calls["to_dict"] += 1
        return to_dict(self)

    def counted_from_dict(cls: type[Scene], data: Any, *, source: str | None = None) -> Scene:
        calls["from_dict"] += 1
        return from_dict(cls, data, source=source)  # type: ignore[no-any-return]

    monkeypatch.setattr(Scene, "to_dict", counted_to_dict)
    monkeypatch.setattr(Scene, "from_dict", classmethod(counted_from_dict))
    return calls


def test_an_answer_neither_writes_the_scene_out_nor_reads_it_again(two: tuple[Server, Server, SQLiteStore],
                                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    a, b, raw = two
    scene = large_scene(3, OBJECTS)
    target = scene.objects[1234]
    reply = _ask(a, op="start", scene=scene.to_dict(), flow="adaptive")
    sid = reply["session"]
    calls = _counting(monkeypatch)

    def answer(server: Server) -> dict[str, Any]:
        text = truthful_answer(Prompt.from_dict(reply["prompt"]), target, scene)
        out = _ask(server, op="answer", session=sid, text=text)
        assert out.get("ok"), out
        return out

    reply = answer(a)  # cached: the session is in a's memory
    assert calls == {"to_dict": 0, "from_dict": 0}
    reply = answer(b)  # b has never seen the scene: it reads it, once
    assert calls == {"to_dict": 0, "from_dict": 1}
    reply = answer(a)  # uncached (b wrote the last version), and a has the scene by its digest
    assert calls == {"to_dict": 0, "from_dict": 1}
    stored = raw.get(sid)
    assert stored is not None
    record = stored.record
    assert record["format"] == RECORD_FORMAT and "scene" not in record["snapshot"]
    assert record["scene"] == pack_scene(scene)
    assert len(json.dumps(record)) < len(scene.to_json()) / 4  # the scene's JSON is not in it


def test_a_record_of_format_1_is_read_and_rewritten_in_format_2(two: tuple[Server, Server, SQLiteStore]) -> None:
    a, b, raw = two
    scene = large_scene(1, 30)
    started = _ask(a, op="start", scene=scene.to_dict(), flow="adaptive")
    full = _ask(a, op="snapshot", session=started["session"])["snapshot"]
    assert "scene" in full
    old = {"flow": "adaptive", "snapshot": full, "turns": 0, "scene_key": "k" * 32, "updated": time.time()}
    raw.put("old-one", old, version=None)  # as a server before format 2 wrote it
    text = truthful_answer(Prompt.from_dict(started["prompt"]), scene.objects[4], scene)
    reply = _ask(b, op="answer", session="old-one", text=text)
    assert reply.get("ok") and reply["turn"] == 1, reply
    stored = raw.get("old-one")
    assert stored is not None
    assert stored.record["format"] == RECORD_FORMAT and "scene_key" not in stored.record
    assert "scene" not in stored.record["snapshot"]
    assert _ask(a, op="snapshot", session="old-one")["snapshot"]["scene"] == full["scene"]


def test_a_damaged_packed_scene_is_a_store_error_and_store_check_finds_it(
        two: tuple[Server, Server, SQLiteStore]) -> None:
    a, b, raw = two
    scene = large_scene(2, 20)
    sid = _ask(a, op="start", scene=scene.to_dict(), flow="adaptive")["session"]
    stored = raw.get(sid)
    assert stored is not None
    other = Scene(scene.width, scene.height, [SceneObject(id=o.id, shape="circle", color=o.color, bbox=o.bbox)
                                              for o in scene.objects])
    forged = {**stored.record, "scene": {**pack_scene(other), "digest": stored.record["scene"]["digest"]}}
    raw.put(sid, forged, version=stored.version)
    assert raw.check()["readable"] == 0
    reply = _ask(b, op="prompt", session=sid)  # b has not read this scene: it finds the damage
    assert reply["error"]["code"] == "store" and "digest" in reply["error"]["message"]
    raw.put(sid, {**forged, "format": 3}, version=stored.version + 1)
    reply = _ask(b, op="prompt", session=sid)
    assert reply["error"]["code"] == "store" and "format" in reply["error"]["message"]
