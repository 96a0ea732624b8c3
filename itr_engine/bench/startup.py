"""``itr bench startup``: what a person waits for when they type a command, as whole processes,
each as a ratio to a bare ``python -c pass`` measured in the same run."""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from ..flow.load import packaged_flow
from ..progress import progress

__all__ = ["bench_startup"]

_SCENE = {"width": 640, "height": 480, "objects": [
    {"id": 0, "shape": "square", "color": "red", "bbox": [40, 40, 60, 60]},
    {"id": 1, "shape": "circle", "color": "blue", "bbox": [400, 300, 80, 80]}]}


def _time(argv: list[str], stdin: str, runs: int) -> dict[str, float]:
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        subprocess.run(argv, input=stdin, capture_output=True, text=True, check=True, timeout=120)
        times.append(time.perf_counter() - t0)
    return {"median_s": round(statistics.median(times), 4), "min_s": round(min(times), 4)}


def bench_startup(runs: int = 10) -> dict[str, Any]:
    """Median wall time of each command over ``runs`` launches, and its ratio to bare Python."""
    import cv2

    from ..perception.generate import generate_scene

    itr = [sys.executable, "-m", "itr_engine.cli"]
    with tempfile.TemporaryDirectory() as tmp:
        scene = Path(tmp) / "scene.json"
        scene.write_text(json.dumps(_SCENE), "utf-8")
        image = Path(tmp) / "scene.png"
        cv2.imwrite(str(image), generate_scene(10_000, n=6).image)
        commands: dict[str, tuple[list[str], str]] = {
            "python -c pass": ([sys.executable, "-c", "pass"], ""),
            "itr --help": ([*itr, "--help"], ""),
            "itr validate thesis.yaml": ([*itr, "validate", str(_packaged("thesis"))], ""),
            "itr chat SCENE.json (quit)": ([*itr, "chat", str(scene)], "quit\n"),
            "itr clutter IMAGE --json (640x480)": ([*itr, "clutter", str(image), "--json"], ""),
        }
        rows = {name: _time(argv, stdin, runs)
                for name, (argv, stdin) in progress(commands.items(), len(commands), "startup")}
    base = rows["python -c pass"]["median_s"]
    for row in rows.values():
        row["x_python"] = round(row["median_s"] / base, 2)
    return {"runs": runs, "python": sys.version.split()[0], "commands": rows}


def _packaged(name: str) -> Path:
    return packaged_flow(name)
