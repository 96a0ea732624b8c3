"""Where a Feature Congestion value stands among the reference images (``data/clutter_scale.json``).

JSON beside the module, not YAML through importlib.resources: ``itr clutter IMAGE`` reads it at
the end of a command whose whole time a person waits for, and the json module is already loaded
where PyYAML and importlib.resources would take 35 ms."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

__all__ = ["clutter_scale"]


def clutter_scale(value: float) -> dict[str, Any]:
    """The reference images nearest below and above ``value``, and a sentence saying so."""
    text = (Path(__file__).resolve().parent.parent / "data" / "clutter_scale.json").read_text("utf-8")
    scale: list[dict[str, Any]] = json.loads(text)["scale"]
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
    return {"below": low, "above": high, "sentence": where}
