"""``itr bench memory``: the resident memory of a real ``itr serve`` process as sessions are
started and abandoned (never answered, never closed), against its memory after the first 1000."""

from __future__ import annotations

import json
import tempfile
from pathlib import Path
from typing import Any

from ..errors import ItrError
from ..progress import progress
from ..serve.client import Client
from ..testing import random_scene
from .processes import running_server

__all__ = ["bench_memory", "rss_mib"]

BATCH = 200  # requests written before their replies are read


def rss_mib(pid: int) -> float:
    """Resident memory of process ``pid`` in MiB (Linux /proc)."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return round(int(line.split()[1]) / 1024, 1)
    raise ItrError(f"no VmRSS for process {pid}")


def bench_memory(*, sessions: int = 30_000, store: str | None = None) -> dict[str, Any]:
    """RSS after 1000, then at each tenth of ``sessions`` abandoned sessions."""
    scenes = [random_scene(90_000 + i, 3 + i % 10).to_dict() for i in range(50)]
    marks = sorted({1000, *(sessions * k // 10 for k in range(1, 11))})
    with tempfile.TemporaryDirectory() as tmp, running_server("--store", store or str(Path(tmp) / "s.db")) as (
            proc, port), Client.connect(port, timeout=120) as client:
        points: dict[int, float] = {0: rss_mib(proc.pid)}
        done = 0
        for mark in progress(marks, len(marks), "sessions"):
            while done < mark:
                n = min(BATCH, mark - done)
                replies = client.send_many([json.dumps({"op": "start", "id": done + i, "flow": "thesis",
                                                        "scene": scenes[(done + i) % len(scenes)]})
                                            for i in range(n)])
                if any("error" in r for r in replies):
                    raise ItrError(f"a start failed: {next(r for r in replies if 'error' in r)}")
                done += n
            points[mark] = rss_mib(proc.pid)
        live = client.request("ping")["sessions"]
    return {"sessions": sessions, "rss_mib": points, "cached_live_at_end": live,
            "ratio_to_1000": round(points[sessions] / points[1000], 2)}

