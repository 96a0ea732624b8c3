"""``itr store check`` and ``itr store backup`` (issue 12 item 11)."""

from __future__ import annotations

import json
from pathlib import Path

from itr_engine.serve import Server
from itr_engine.serve.store import SQLiteStore

from ..helpers import run

SCENE = {"width": 64, "height": 48, "objects": [{"id": 0, "shape": "square", "color": "red", "bbox": [1, 1, 5, 5]},
                                                {"id": 1, "shape": "circle", "color": "red", "bbox": [20, 1, 5, 5]}]}


def test_backup_and_check_a_store_in_use(tmp_path: Path) -> None:
    db = tmp_path / "s.db"
    live = SQLiteStore(db)  # a server still has it open: the sessions are in the -wal file
    server = Server(live)
    # real sessions: 'readable' means a server resumes them
    sids = [json.loads(server.handle(json.dumps({"op": "start", "scene": SCENE})))["session"] for _ in range(3)]
    code, out, _ = run("store", "backup", str(tmp_path / "copy.db"), "--store", str(db))
    assert code == 0 and "3 sessions backed up" in out
    code, out, _ = run("store", "check", "--store", str(tmp_path / "copy.db"))
    assert code == 0 and "integrity ok; 3 sessions, 3 readable" in out
    live._db.execute("UPDATE sessions SET data = 'not json' WHERE id = ?", (sids[1],))
    code, out, _ = run("store", "check", "--store", str(db))
    assert code == 1 and "3 sessions, 2 readable" in out
    live.close()


def test_store_commands_refuse_what_they_cannot_do(tmp_path: Path) -> None:
    db = tmp_path / "s.db"
    SQLiteStore(db).close()
    (tmp_path / "there.db").write_text("")
    code, _, err = run("store", "backup", str(tmp_path / "there.db"), "--store", str(db))
    assert code == 1 and "exists already" in err
    code, _, err = run("store", "check", "--store", str(tmp_path / "missing.db"))
    assert code == 1 and "no session store there" in err
    code, _, err = run("store", "check", "--store", "redis://127.0.0.1:1/0")
    assert code == 1 and "BGSAVE" in err


def test_purge_works_on_every_store_and_check_says_what_fits_the_store(redis_url: str) -> None:
    """``purge`` is in the store protocol; it once refused every store but SQLite ("only a SQLite
    store is checked or backed up here ... for Redis use BGSAVE", to ``--store memory`` too)."""
    code, out, err = run("store", "purge", "--store", "memory")
    assert (code, err) == (0, "") and out.startswith("memory: 0 sessions with no answer for")
    code, out, err = run("store", "purge", "--store", redis_url, "--expire", "60")
    assert (code, err) == (0, "") and out.startswith("redis: 0 sessions with no answer for 60 s removed")
    code, _, err = run("store", "check", "--store", "memory")
    assert code == 1 and "only a SQLite store is checked here, not a memory store" in err
    assert "only inside its server's process" in err and "BGSAVE" not in err
    code, _, err = run("store", "backup", "x.db", "--store", redis_url)
    assert code == 1 and "not a redis store; use Redis's own BGSAVE" in err

