"""Third-party plug-ins: plugins/itr-plugin-example, installed by the test command."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from itr_engine import Engine, PluginError
from itr_engine.perception import perceiver
from itr_engine.plugins import PERCEPTION, POLICIES, Registry, load_plugins
from itr_engine.testing import plugin_distribution

from .helpers import DIALOGS

pytest.importorskip("itr_plugin_example", reason="make setup installs plugins/itr-plugin-example")


def test_the_example_distribution_is_discovered() -> None:
    perception = load_plugins(PERCEPTION)
    assert {"blocks", "thesis", "aruco"} <= set(perception.names)
    assert "color_first" in load_plugins(POLICIES).names


@pytest.fixture
def broken_plugin(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Registry]:
    """A distribution whose perception entry point raises on import, installed for this test only
    (an environment a user sets up with 'make setup' carries no broken plug-in), and a registry
    that finds it (the process's found its entry points before, and keeps them)."""
    plugin_distribution(tmp_path, "itr_broken_fixture", 'raise ImportError("this plug-in is broken on purpose")\n',
                        {PERCEPTION: {"broken_example": "itr_broken_fixture:Nothing"}})
    monkeypatch.syspath_prepend(str(tmp_path))
    yield Registry()


def test_the_user_environment_has_no_broken_plugin() -> None:
    assert load_plugins(PERCEPTION).errors == {}


def test_a_plugin_that_raises_on_import_is_reported_by_name_and_skipped(broken_plugin: Registry) -> None:
    perception = broken_plugin.plugins(PERCEPTION)
    assert "broken_example" not in perception.names
    err = perception.errors["broken_example"]
    assert isinstance(err, PluginError) and err.plugin == "broken_example"
    assert "broken on purpose" in str(err)
    with pytest.raises(PluginError, match=r"broken_example. \(itr_engine.perception\).*broken on purpose"):
        perceiver("broken_example", registry=broken_plugin)
    assert perceiver("blocks", registry=broken_plugin) is not None  # the rest keep working
    assert "broken_example" not in load_plugins(PERCEPTION).names  # the process's registry is untouched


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

    from .helpers import SCENES

    session = engine.start(Scene.load(SCENES / "figure23.json"))
    assert session.prompt.kind == "color"  # information_gain would ask shape first here


def test_plugins_are_imported_once_and_only_when_named() -> None:
    """Validating a flow reads the policy names without importing a plug-in; a flow's policy
    is the only one its engine imports; a second engine imports nothing again."""
    import subprocess
    import sys

    code = ("import sys\n"
            "from itr_engine.flow.load import load_flow, packaged_flow\n"
            "load_flow(packaged_flow('thesis'))\n"
            "print('itr_plugin_example.policy' in sys.modules, 'itr_engine.policies.builtin' in sys.modules)\n"
            "from itr_engine import Engine\n"
            "Engine.from_yaml('adaptive').policy()\n"
            "print('itr_plugin_example.policy' in sys.modules, 'itr_plugin_example.aruco' in sys.modules)\n"
            "from itr_engine.plugins import default_registry\n"
            "Engine.from_yaml('adaptive').policy()\n"
            "print(default_registry().loads)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=60)
    assert done.stdout.split() == ["False", "False", "False", "False", "1"]


def test_a_registry_makes_each_backend_once_and_two_registries_differ() -> None:
    from itr_engine.metrics.base import measure
    from itr_engine.plugins import METRICS

    made: list[object] = []

    class Counting:
        name, needs_image = "counting", False

        def __init__(self) -> None:
            made.append(self)

        def measure(self, scene: object, image: object) -> dict[str, int]:
            return {"made": len(made)}

    first, second = Registry(), Registry()
    for registry in (first, second):
        registry.add(METRICS, "counting", Counting)
    assert [measure("counting", None, registry=first) for _ in range(3)] == [{"made": 1}] * 3
    assert measure("counting", None, registry=second) == {"made": 2}
    assert first.make(PERCEPTION, "blocks") is first.make(PERCEPTION, "blocks") is not second.make(PERCEPTION, "blocks")
    with pytest.raises(PluginError, match=r"'counting' \(itr_engine.metrics\): no such plug-in"):
        measure("counting", None)  # the process's registry has no such metric
    first.add(METRICS, "fails", lambda: 1 / 0)
    with pytest.raises(PluginError, match=r"'fails' \(itr_engine.metrics\): could not be created: ZeroDivisionError"):
        measure("fails", None, registry=first)
    assert measure("counting", None, registry=first) == {"made": 2}  # the registry goes on
