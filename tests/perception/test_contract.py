"""One contract, every registered perception backend (as transitions runs one suite per variant)."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from itr_engine import Engine, ImageError, PluginError, Scene
from itr_engine.perception import Perceiver, perceive, perceiver
from itr_engine.perception.generate import GeneratedScene
from itr_engine.plugins import PERCEPTION, Registry, load_plugins
from itr_engine.vocabulary import vocabulary

from ..helpers import perception_backends


def test_both_builtins_are_registered_through_entry_points() -> None:
    plugins = load_plugins(PERCEPTION)
    assert {"blocks", "thesis"} <= set(plugins.names)
    assert set(plugins.errors) <= {"broken_example"}  # the example distribution's deliberately broken one


@pytest.fixture(params=perception_backends())
def backend(request: pytest.FixtureRequest) -> str:
    return str(request.param)


@pytest.fixture(scope="module")
def engine() -> Engine:
    return Engine.default()


def test_is_a_perceiver(engine: Engine, backend: str) -> None:
    p = perceiver(backend)
    assert isinstance(p, Perceiver)
    assert p.name == backend


def test_returns_a_valid_scene_of_the_image_size(engine: Engine, backend: str, scene7: GeneratedScene) -> None:
    scene = engine.perceive(scene7.image, backend=backend)
    assert isinstance(scene, Scene)
    h, w = scene7.image.shape[:2]
    assert (scene.width, scene.height) == (w, h)
    shapes, colors = {*vocabulary().shapes, "unknown"}, {*vocabulary().colors, "unknown"}
    assert len(set(scene.ids)) == len(scene.objects)
    for o in scene.objects:
        x, y, bw, bh = o.bbox
        assert x >= 0 and y >= 0 and x + bw <= w + 1 and y + bh <= h + 1
        assert o.shape in shapes and o.color in colors
        assert o.alpha in (0, 1, 4)
        assert o.area is not None and 0 < o.area <= bw * bh + 1
        cx, cy = o.center
        assert x <= cx <= x + bw and y <= cy <= y + bh


def test_is_deterministic_and_path_equals_array(engine: Engine, backend: str, scene7: GeneratedScene,
                                                tmp_path: Path) -> None:
    path = tmp_path / "s.png"
    cv2.imwrite(str(path), scene7.image)
    a = engine.perceive(scene7.image, backend=backend)
    b = engine.perceive(str(path), backend=backend)
    assert a.to_dict() == b.to_dict()
    assert b.source == str(path)


@pytest.mark.parametrize("kind", ["grey", "rgba", "16bit", "float"])
def test_takes_any_image_layout(engine: Engine, backend: str, scene7: GeneratedScene, kind: str) -> None:
    img = scene7.image
    variants = {
        "grey": cv2.cvtColor(img, cv2.COLOR_BGR2GRAY),
        "rgba": cv2.cvtColor(img, cv2.COLOR_BGR2BGRA),
        "16bit": img.astype(np.uint16) * 257,
        "float": img.astype(np.float32) / 255.0,
    }
    scene = engine.perceive(variants[kind], backend=backend)
    assert (scene.width, scene.height) == (img.shape[1], img.shape[0])
    if kind != "grey":
        assert scene.to_dict() == engine.perceive(img, backend=backend).to_dict()


def test_empty_table_and_tiny_image(engine: Engine, backend: str) -> None:
    blank = np.full((480, 640, 3), (120, 160, 190), np.uint8)
    assert isinstance(engine.perceive(blank, backend=backend), Scene)
    tiny = np.full((8, 8, 3), 200, np.uint8)
    assert engine.perceive(tiny, backend=backend).width == 8


def test_bad_image_is_an_image_error(engine: Engine, backend: str, tmp_path: Path) -> None:
    bad = tmp_path / "bad.png"
    bad.write_text("not a picture")
    with pytest.raises(ImageError, match=r"bad\.png: not an image"):
        engine.perceive(bad, backend=backend)


def test_unknown_backend_names_the_known_ones(engine: Engine) -> None:
    with pytest.raises(PluginError, match=r"no such plug-in.*blocks"):
        perceiver("nope")


def test_a_raising_backend_is_reported_by_name(scene7: GeneratedScene) -> None:
    class Broken:
        name = "broken"

        def perceive(self, image: object) -> Scene:
            raise ZeroDivisionError("boom")

    class Liar:
        name = "liar"

        def perceive(self, image: object) -> object:
            return {"width": 1}

    registry = Registry()
    registry.add(PERCEPTION, "broken", Broken)
    registry.add(PERCEPTION, "liar", Liar)
    with pytest.raises(PluginError, match=r"plug-in 'broken'.*ZeroDivisionError: boom"):
        perceive(scene7.image, backend="broken", registry=registry)
    with pytest.raises(PluginError, match="returned dict, not a Scene"):
        perceive(scene7.image, backend="liar", registry=registry)
    assert perceive(scene7.image, registry=registry).objects  # the others keep working
