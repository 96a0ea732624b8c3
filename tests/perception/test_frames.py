"""Perception plug-ins may take the whole frame: pixels, source, metadata and detections
(issue 14): a sidecar-detection plug-in needs no environment variable to find its boxes."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import pytest

from itr_engine import PluginError, Scene
from itr_engine.perception import Frame, perceive, render_scene
from itr_engine.plugins import PERCEPTION, Registry

from ..helpers import SCENES

TRUTH = Scene.load(SCENES / "kitchen_02.json")


class Sidecar:
    """Objects from the detections that came with the frame; colours from its pixels."""

    name = "sidecar"

    def __init__(self) -> None:
        self.seen: list[Frame] = []

    def perceive(self, image: Any) -> Scene:
        raise AssertionError("a backend with perceive_frame is given the frame")

    def perceive_frame(self, frame: Frame) -> Scene:
        self.seen.append(frame)
        return Scene.from_detections(frame.detections, image=frame.pixels)


class Raises:
    name = "raises"

    def perceive(self, image: Any) -> Scene:
        raise AssertionError("not called")

    def perceive_frame(self, frame: Frame) -> Scene:
        raise RuntimeError("the detector's server is down")


def test_a_plugin_gets_the_frame_with_its_detections_source_and_metadata(
        tmp_path: Path) -> None:
    photo = tmp_path / "table.png"
    assert cv2.imwrite(str(photo), render_scene(TRUTH))
    boxes = [{"category_id": o.category, "bbox": list(o.bbox), "score": 0.9} for o in TRUTH.objects]
    sidecar, registry = Sidecar(), Registry()
    registry.add(PERCEPTION, "sidecar", lambda: sidecar)
    scene = perceive(photo, backend="sidecar", detections=boxes, metadata={"stamp": 12.5}, registry=registry)
    assert [(o.category, o.color) for o in scene.objects] == [(o.category, o.color) for o in TRUTH.objects]
    frame = sidecar.seen[0]
    assert frame.source == str(photo) and frame.metadata == {"stamp": 12.5}
    assert (frame.width, frame.height) == (640, 480)
    assert scene.source == str(photo)


def test_a_plugin_that_raises_on_a_frame_is_named() -> None:
    registry = Registry()
    registry.add(PERCEPTION, "raises", Raises)
    with pytest.raises(PluginError, match=r"raises.*the detector's server is down"):
        perceive(render_scene(TRUTH), backend="raises", registry=registry)
