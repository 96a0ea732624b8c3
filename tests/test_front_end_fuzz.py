"""Random answer sequences through the real front ends: ``itr chat`` processes and one
``itr serve --stdio`` process. Neither may crash or print a traceback; every dialogue goes
on or ends cleanly, and the server answers every line with one JSON reply (never
``internal``). The TUI's own fuzz test is tests/tui/test_fuzz.py.
"""

from __future__ import annotations

import json
import random
import subprocess
import sys
from pathlib import Path

from itr_engine.serve.client import Client

from .helpers import ROOT, SCENES

ITR = [sys.executable, "-m", "itr_engine.cli"]
FLOWS = ("thesis", "adaptive", "menu")
WORDS = ("square", "circle", "rectangle", "triangle", "red", "purple", "green", "blue", "yellow", "yes", "no", "left",
         "right", "top", "1", "2", "3", "4", "9", "none")
JUNK = ("banana", "sqaure", "purpel", "yse", "", "   ", "!!!", "0", "*", "#", "repeat", "back", "red or blue",
        "\x1b[2J", "x" * 600, "-1", "99", "ñ", "start over", "help")
SCENE_FILES = (SCENES / "figure6.json", SCENES / "figure7.json", SCENES / "figure8.json", SCENES / "figure26.json",
               ROOT / "tests" / "data" / "empty_table.json")


def _line(rng: random.Random) -> str:
    return rng.choice(WORDS) if rng.random() < 0.6 else rng.choice(JUNK)


def test_chat_processes_under_random_answers() -> None:
    rng = random.Random(11)
    for run in range(24):
        flow, scene = FLOWS[run % len(FLOWS)], SCENE_FILES[run % len(SCENE_FILES)]
        lines = [_line(rng) for _ in range(rng.randrange(0, 40))]
        if run % 4 == 0:
            lines.append("quit")
        done = subprocess.run([*ITR, "chat", str(scene), "--dialog", flow], input="\n".join(lines) + "\n",
                              capture_output=True, text=True, timeout=60, check=False)
        where = f"run {run}: {flow} on {scene.name}, answers {lines!r}"
        assert done.returncode == 0, f"{where}\n{done.stderr}"
        assert "Traceback" not in done.stderr + done.stdout, where
        if scene.name == "empty_table.json" and flow != "menu":
            assert "I see no objects" in done.stdout, where
        last = done.stdout.strip().splitlines()[-1]
        assert last.startswith("[") and last.split(",")[0][1:] in ("identified", "not_identified", "abandoned"), where


def test_stdio_server_under_random_requests(tmp_path: Path) -> None:
    rng = random.Random(12)
    scenes = [json.loads(p.read_text()) for p in SCENE_FILES]
    with Client.spawn([*ITR, "serve", "--stdio", "--store", str(tmp_path / "s.db")]) as client:
        live: list[str] = []
        for turn in range(1500):
            roll = rng.random()
            if roll < 0.12 or not live:
                request = {"op": "start", "flow": rng.choice(FLOWS), "scene": rng.choice(scenes)}
            elif roll < 0.8:
                request = {"op": "answer", "session": rng.choice(live), "text": _line(rng)}
            elif roll < 0.85:
                request = {"op": "prompt", "session": rng.choice(live)}
            elif roll < 0.9:
                request = {"op": "snapshot", "session": rng.choice(live)}
            elif roll < 0.93:
                request = {"op": "close", "session": rng.choice(live)}
            elif roll < 0.96:
                request = {"op": "answer", "session": rng.choice(live), "text": rng.choice((7, None, [], {"a": 1}))}
            else:
                request = {"op": rng.choice(("ping", "flows", "nope")), "x": _line(rng)}
            request["id"] = turn
            reply = client.send_raw(json.dumps(request))
            where = f"turn {turn}: {request!r} -> {reply!r}"
            assert reply.get("id") == turn, where
            if "error" in reply:
                assert reply["error"]["code"] != "internal", where
                assert reply["error"]["message"], where
                continue
            assert reply.get("ok") is True, where
            if request["op"] == "start":
                live.append(reply["session"])
                if not request["scene"]["objects"] and request["flow"] != "menu":
                    assert reply["finished"] and "I see no objects" in reply["prompt"]["text"], where
            if request["op"] in ("start", "answer", "prompt") and reply["finished"]:
                assert reply["result"]["outcome"] in ("identified", "not_identified", "abandoned"), where
                if reply["session"] in live:
                    live.remove(reply["session"])
            if request["op"] == "close":
                live.remove(request["session"])
        assert client.request("ping")["pong"] is True
