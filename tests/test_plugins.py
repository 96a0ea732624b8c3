"""Third-party plug-ins: plugins/itr-plugin-example, installed by the test command."""

from __future__ import annotations

import numpy as np
import pytest

from itr_engine import Engine, PluginError
from itr_engine.perception import perceiver
from itr_engine.plugins import load_plugins

from .conftest import DIALOGS

pytest.importorskip("itr_plugin_example", reason="make setup installs plugins/itr-plugin-example")


def test_the_example_distribution_is_discovered() -> None:
    perception = load_plugins("itr_engine.perception")
    assert {"blocks", "thesis", "aruco"} <= set(perception.names)
    assert "color_first" in load_plugins("itr_engine.policies").names


def test_a_plugin_that_raises_on_import_is_reported_by_name_and_skipped() -> None:
    perception = load_plugins("itr_engine.perception")
    assert "broken_example" not in perception.names
    err = perception.errors["broken_example"]
    assert isinstance(err, PluginError) and err.plugin == "broken_example"
    assert "broken on purpose" in str(err)
    with pytest.raises(PluginError, match=r"broken_example.*broken on purpose"):
        perceiver("broken_example")
    assert perceiver("blocks") is not None  # the rest keep working


def test_the_aruco_backend_finds_tagged_objects() -> None:
    from itr_plugin_example.aruco import marker_image

    canvas = np.full((480, 640, 3), 255, np.uint8)
    for marker, (x, y) in {0: (40, 40), 3: (400, 60), 6: (200, 300)}.items():
        tag = marker_image(marker)
        canvas[y:y + tag.shape[0], x:x + tag.shape[1]] = tag[:, :, None]
    scene = Engine.default().perceive(canvas, backend="aruco")
    assert sorted((o.shape, o.color) for o in scene.objects) == [
        ("circle", "green"), ("square", "red"), ("triangle", "purple")]


def test_a_flow_can_use_the_plugin_policy() -> None:
    text = (DIALOGS / "adaptive.yaml").read_text("utf-8").replace("policy: information_gain", "policy: color_first")
    engine = Engine.from_text(text)
    from itr_engine import Scene

    from .conftest import SCENES

    session = engine.start(Scene.load(SCENES / "figure23.json"))
    assert session.prompt.kind == "color"  # information_gain would ask shape first here
