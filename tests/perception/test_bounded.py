"""No image makes a perception backend work on more than MAX_ANALYSED pixels: a larger one is
shrunk first, and the objects found come back in the image's own pixels (issue 27, item 2)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from itr_engine.perception import backends
from itr_engine.perception.backends import MAX_ANALYSED, perceive


@pytest.mark.parametrize("backend", ["blocks", "thesis"])
def test_a_large_image_is_analysed_shrunk_and_its_objects_are_in_its_own_pixels(
        backend: str, monkeypatch: pytest.MonkeyPatch) -> None:
    image = np.full((3000, 4000, 3), (60, 120, 60), np.uint8)  # (the thesis backend wants a coloured floor)
    image[1000:1600, 1200:2000] = (30, 30, 220)  # a red block, 800 x 600 at (1200, 1000)
    seen: list[tuple[int, int]] = []
    chosen = backends.perceiver(backend)
    original = chosen.perceive

    def spy(picture: Any) -> Any:
        seen.append(picture.shape[:2])
        return original(picture)

    monkeypatch.setattr(chosen, "perceive", spy)
    scene = perceive(image, backend=backend)
    assert seen and seen[0][0] * seen[0][1] <= MAX_ANALYSED  # before: all 12,000,000 pixels
    assert (scene.width, scene.height) == (4000, 3000)
    red = [o for o in scene.objects if o.color == "red"]
    assert red, scene.objects
    x, y, w, h = red[0].bbox
    assert abs(x - 1200) < 30 and abs(y - 1000) < 30 and abs(w - 800) < 60 and abs(h - 600) < 60, red[0].bbox
    cx, cy = red[0].center
    assert abs(cx - 1600) < 30 and abs(cy - 1300) < 30


def test_a_camera_frame_of_1920_by_1080_is_analysed_as_it_is(monkeypatch: pytest.MonkeyPatch) -> None:
    seen: list[tuple[int, int]] = []
    chosen = backends.perceiver("blocks")
    original = chosen.perceive
    monkeypatch.setattr(chosen, "perceive", lambda picture: seen.append(picture.shape[:2]) or original(picture))
    perceive(np.full((1080, 1920, 3), (60, 120, 60), np.uint8), backend="blocks")
    assert seen == [(1080, 1920)]
