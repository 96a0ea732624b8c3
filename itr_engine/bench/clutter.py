"""``itr bench clutter``: Feature Congestion time per image, against the reference (visual-clutter
1.0.7, run in its own interpreter) when one is given."""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
import tempfile
import time
from importlib import resources
from pathlib import Path
from typing import Any

from ..errors import ItrError
from ..progress import progress

__all__ = ["bench_clutter", "reference_seconds", "run_reference"]

_REFERENCE_SCRIPT = """
import json, sys, time
from visual_clutter import Vlc
for path in sys.argv[1:]:
    t0 = time.perf_counter()
    value, _ = Vlc(path).getClutter_FC(p=1, pix=0)
    print(json.dumps({"path": path, "value": float(value), "seconds": time.perf_counter() - t0}), flush=True)
"""


def run_reference(python: str, paths: list[str]) -> dict[str, dict[str, float]]:
    """Time visual-clutter in its own interpreter (a separate virtual environment) on ``paths``."""
    try:
        done = subprocess.run([python, "-c", _REFERENCE_SCRIPT, *paths], capture_output=True, text=True,
                              timeout=60 * len(paths) + 60, check=False)
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise ItrError(f"the reference could not run with {python}: {exc}") from exc
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["no output"])[-1]
        raise ItrError(f"the reference failed with {python}: {last}")
    rows = [json.loads(line) for line in done.stdout.splitlines() if line.startswith("{")]
    return {r["path"]: r for r in rows}


_REFERENCE_COMMAND = """
import sys
from visual_clutter import Vlc
print(float(Vlc(sys.argv[1]).getClutter_FC(p=1, pix=0)[0]))
"""
#: Images per size timed as whole processes (each launch costs the reference 5-15 s).
WHOLE = 3
#: Times each image is measured in-process (the median counts; the reference, at seconds an
#: image, is timed once).
REPEATS = 3


def _whole(argv: list[str]) -> float:
    """The wall time of one whole process, as a person who types the command waits for it."""
    t0 = time.perf_counter()
    done = subprocess.run(argv, capture_output=True, text=True, timeout=600, check=False)
    if done.returncode != 0:
        raise ItrError(f"{argv[0]} failed: {(done.stderr.strip().splitlines() or ['no output'])[-1]}")
    return time.perf_counter() - t0


def whole_processes(paths: list[str], reference: str | None) -> dict[str, Any]:
    """``itr clutter PATH --json`` and (with ``reference``) the reference, each a whole process."""
    ours = [_whole([sys.executable, "-m", "itr_engine.cli", "clutter", p, "--json"]) for p in paths]
    row: dict[str, Any] = {"images": len(paths), "ours_median_s": round(statistics.median(ours), 3)}
    if reference:
        theirs = [_whole([reference, "-c", _REFERENCE_COMMAND, p]) for p in paths]
        row["reference_median_s"] = round(statistics.median(theirs), 3)
        row["speedup"] = round(row["reference_median_s"] / row["ours_median_s"], 1)
    return row


def bench_clutter(*, scenes: int = 100, seed: int = 10_000, reference: str | None = None) -> dict[str, Any]:
    """Feature Congestion time per image at 640x480 and 1280x720 (reading a PNG and computing),
    against visual-clutter 1.0.7 run in the interpreter ``reference`` when given."""
    import cv2

    from ..metrics.congestion import FeatureCongestion
    from ..perception.generate import generate_scene

    metric = FeatureCongestion()
    metric.measure(None, generate_scene(seed - 1).image)  # warm-up, not timed
    report: dict[str, Any] = {"images_per_size": scenes,
                              "timing": f"read the PNG and compute, per image (ours: the median of {REPEATS} runs)",
                              "sizes": {}}
    with tempfile.TemporaryDirectory() as tmp:
        for w, h in ((640, 480), (1280, 720)):
            paths = []
            for i in range(scenes):
                path = str(Path(tmp) / f"{w}x{h}_{i}.png")
                cv2.imwrite(path, generate_scene(seed + i, width=w, height=h).image)
                paths.append(path)
            times, values = [], {}
            for path in progress(paths, len(paths), f"clutter {w}x{h}"):
                runs = []
                for _ in range(REPEATS):  # a 60 ms figure on a shared machine: the median of a few
                    t0 = time.perf_counter()
                    values[path] = metric.measure(None, path)["feature_congestion"]
                    runs.append(time.perf_counter() - t0)
                times.append(statistics.median(runs))
            row: dict[str, Any] = {"median_s": round(statistics.median(times), 4), "min_s": round(min(times), 4),
                                   "max_s": round(max(times), 4)}
            if reference:
                ref = run_reference(reference, paths)
                ref_times = [ref[p]["seconds"] for p in paths]
                row["reference_median_s"] = round(statistics.median(ref_times), 3)
                row["speedup"] = round(row["reference_median_s"] / row["median_s"], 1)
                row["worst_relative_difference"] = round(max(abs(values[p] / ref[p]["value"] - 1) for p in paths), 5)
            row["whole_process"] = whole_processes(paths[:WHOLE], reference)
            report["sizes"][f"{w}x{h}"] = row
    recorded = reference_seconds()
    report["recorded_reference_640x480_median_s"] = recorded
    report["speedup_640x480_vs_recorded"] = round(recorded / report["sizes"]["640x480"]["median_s"], 1) \
        if recorded else None
    return report


def reference_seconds() -> float | None:
    """The reference's median wall time per 640x480 image, as recorded beside its values."""
    try:
        text = resources.files("itr_engine").joinpath("data/fc_reference_times.json").read_text("utf-8")
    except OSError:
        return None
    data = json.loads(text)
    times = [v["reference_seconds"] for v in data["images"].values() if (v["width"], v["height"]) == (640, 480)]
    return statistics.median(times) if times else None
