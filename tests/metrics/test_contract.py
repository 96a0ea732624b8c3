"""One contract, every registered metric backend."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from itr_engine import PluginError, Scene
from itr_engine.metrics import Metric, measure
from itr_engine.perception.generate import generate_scene
from itr_engine.plugins import METRICS, load_plugins

NAMES = load_plugins(METRICS).names


def test_builtins_are_registered() -> None:
    plugins = load_plugins(METRICS)
    assert {"workload", "feature_congestion"} <= set(plugins.names) and not plugins.errors


@pytest.fixture(scope="module")
def sample() -> tuple[Scene, np.ndarray]:
    g = generate_scene(21, n=5)
    return g.truth, g.image


def _finite(value: object) -> bool:
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, dict):
        return all(_finite(v) for v in value.values())
    if isinstance(value, list):
        return all(_finite(v) for v in value)
    return True


@pytest.mark.parametrize("name", NAMES)
def test_measures_a_scene_and_image_as_json(name: str, sample: tuple[Scene, np.ndarray]) -> None:
    scene, image = sample
    metric = load_plugins(METRICS).get(name)()
    assert isinstance(metric, Metric) and metric.name == name
    first = measure(name, scene, image)
    assert first == measure(name, scene, image)  # deterministic
    assert json.loads(json.dumps(first)) == first  # JSON-ready
    assert _finite(first)
    if not metric.needs_image:
        assert measure(name, scene, None) == first


@pytest.mark.parametrize("name", NAMES)
def test_empty_scene(name: str, sample: tuple[Scene, np.ndarray]) -> None:
    _, image = sample
    empty = Scene(width=image.shape[1], height=image.shape[0])
    assert isinstance(measure(name, empty, image), dict)


def test_a_raising_metric_is_reported_by_name(monkeypatch: pytest.MonkeyPatch) -> None:
    from itr_engine.metrics import workload

    def boom(self: object, scene: object, image: object = None) -> dict:  # type: ignore[type-arg]
        raise KeyError("oops")

    monkeypatch.setattr(workload.WorkloadMetric, "measure", boom)
    with pytest.raises(PluginError, match=r"plug-in 'workload'.*KeyError"):
        measure("workload", Scene(width=10, height=10))
    with pytest.raises(PluginError, match="no such plug-in"):
        measure("nope", None)
