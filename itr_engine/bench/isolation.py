"""``itr bench isolation``: while other clients' requests are stuck, how fast is everyone else served?

A real ``itr serve --tcp`` process. Two faults, each for a few seconds: clients asking for a
slow image (a 7000x6000 picture: about a second of perception each, back to back), and a
SQLite store locked by another process. Meanwhile one client pings and (for the slow image)
answers its own dialogue; the latencies of those requests are the figures. The same client
measured on an idle server is the baseline in the same run.
"""

from __future__ import annotations

import json
import socket
import sqlite3
import statistics
import tempfile
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from ..serve.client import Client
from .processes import running_server

__all__ = ["bench_isolation", "slow_image"]

_SCENE = {"width": 640, "height": 480, "objects": [
    {"id": i, "shape": s, "color": c, "bbox": [20 + 150 * i, 40 + 90 * (i % 3), 60, 60]}
    for i, (s, c) in enumerate([("square", "red"), ("circle", "blue"), ("square", "blue"), ("circle", "red")])]}


def slow_image(folder: Path) -> Path:
    """A 7000x6000 picture in ``folder``: about a second of perception, small on disk."""
    import cv2
    import numpy as np

    img = np.full((6000, 7000, 3), 200, np.uint8)
    for i in range(30):
        cv2.rectangle(img, (100 + i * 200, 300 + i * 150), (200 + i * 200, 420 + i * 150), (0, 0, 220), -1)
    path = folder / "slow.png"
    cv2.imwrite(str(path), img)
    return path


def _percentiles(xs: list[float]) -> dict[str, float]:
    s = sorted(xs)
    return {"p50_ms": round(1000 * statistics.median(s), 2), "p99_ms": round(1000 * s[min(int(0.99 * len(s)),
                                                                                         len(s) - 1)], 2),
            "max_ms": round(1000 * s[-1], 2), "requests": len(s)}


def _probe(port: int, seconds: float, answers: bool) -> list[float]:
    """Ping (and answer a dialogue, started again when it ends) for ``seconds``; each latency."""
    out: list[float] = []
    with Client.connect(port) as client:
        sid = client.request("start", scene=_SCENE, flow="thesis")["session"] if answers else ""
        words: Iterator[str] = iter(())
        end = time.perf_counter() + seconds
        while time.perf_counter() < end:
            t0 = time.perf_counter()
            client.request("ping")
            out.append(time.perf_counter() - t0)
            if answers:
                word = next(words, None)
                if word is None:
                    sid = client.request("start", scene=_SCENE, flow="thesis")["session"]
                    words = iter(("square", "red", "yes"))
                    continue
                t0 = time.perf_counter()
                client.request("answer", session=sid, text=word)
                out.append(time.perf_counter() - t0)
            time.sleep(0.01)
    return out


def _hammer(port: int, image: Path, stop: threading.Event) -> None:
    with Client.connect(port, timeout=120) as client:
        while not stop.is_set():
            client.request("perceive", image=str(image))


def _stuck_answers(port: int, sid: str, stop: threading.Event) -> None:
    """Answers that wait on the locked store file (each gives up after the store's 2 s)."""
    with socket.create_connection(("127.0.0.1", port), timeout=120) as sock, sock.makefile("rw") as stream:
        while not stop.is_set():
            stream.write(json.dumps({"op": "answer", "id": 1, "session": sid, "text": "square", "turn": 1}) + "\n")
            stream.flush()
            stream.readline()


def bench_isolation(*, seconds: float = 4.0, stuck: int = 2) -> dict[str, Any]:
    """The latencies above, for ``stuck`` clients asking for the slow image, and a locked store."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        image = slow_image(folder)
        db = folder / "s.db"
        with running_server("--store", str(db), "--images", tmp) as (_, port):
            report: dict[str, Any] = {"idle": _percentiles(_probe(port, seconds, answers=True))}
            stop = threading.Event()
            hammers = [threading.Thread(target=_hammer, args=(port, image, stop)) for _ in range(stuck)]
            for h in hammers:
                h.start()
            time.sleep(0.3)
            report["slow_images"] = _percentiles(_probe(port, seconds, answers=True))
            stop.set()
            for h in hammers:
                h.join()
            with Client.connect(port) as client:
                sid = client.request("start", scene=_SCENE, flow="thesis")["session"]
            blocker = sqlite3.connect(db, isolation_level=None)
            blocker.execute("BEGIN EXCLUSIVE")
            stop = threading.Event()
            writers = [threading.Thread(target=_stuck_answers, args=(port, sid, stop)) for _ in range(stuck)]
            for w in writers:
                w.start()
            time.sleep(0.3)
            locked = _probe(port, seconds, answers=False)
            stop.set()
            for w in writers:
                w.join()
            blocker.execute("ROLLBACK")
            blocker.close()
            report["locked_store_pings"] = _percentiles(locked)
            report["stuck_clients"] = stuck
            report["seconds_each"] = seconds
            return report
