"""Where a Feature Congestion value stands among the reference images (``data/clutter_scale.json``).

JSON beside the module, not YAML through importlib.resources: ``itr clutter IMAGE`` reads it at
the end of a command whose whole time a person waits for, and the json module is already loaded
where PyYAML and importlib.resources would take 35 ms."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

__all__ = ["clutter_scale"]


def clutter_scale(value: float, *, digest: str | None = None) -> dict[str, Any]:
    """The reference images nearest below and above ``value``, and a sentence saying so. ``digest``
    is the SHA-256 of the image measured: a reference image is never placed beside itself (its
    entry is left out, and ``itself`` names it)."""
    text = (Path(__file__).resolve().parent.parent / "data" / "clutter_scale.json").read_text("utf-8")
    entries: list[dict[str, Any]] = json.loads(text)["scale"]
    itself = next((s for s in entries if digest is not None and s.get("sha256") == digest), None)
    scale = [s for s in entries if s is not itself]
    below = [s for s in scale if s["value"] <= value]
    above = [s for s in scale if s["value"] > value]
    low, high = (below[-1] if below else None), (above[0] if above else None)
    if low and high:
        where = f"between {low['what']} ({low['value']:.2f}) and {high['what']} ({high['value']:.2f})"
    elif high:
        where = f"below {high['what']} ({high['value']:.2f}), the least cluttered reference image"
    else:
        assert low is not None
        where = f"above {low['what']} ({low['value']:.2f}), the most cluttered reference image"
    if itself is not None:
        where += f"; it is the reference image {itself['what']} ({itself['value']:.2f} with visual-clutter)"
    return {"below": low, "above": high, "itself": itself, "sentence": where}
