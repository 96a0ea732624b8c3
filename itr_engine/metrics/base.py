"""The metric plug-in interface, and one call that runs a metric by name."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

from ..errors import PluginError
from ..plugins import METRICS, current, guarded
from ..scene import Scene

if TYPE_CHECKING:
    from ..plugins import Registry

__all__ = ["METRICS", "Metric", "measure"]


@runtime_checkable
class Metric(Protocol):
    """A metric backend, registered in the ``itr_engine.metrics`` entry-point group.

    ``measure(scene, image)`` returns a JSON-ready dict. ``needs_image`` says whether the image
    is used (Feature Congestion) or only the scene (workload); ``image`` may then be ``None``.
    """

    name: str
    needs_image: bool

    def measure(self, scene: Scene | None, image: Any) -> dict[str, Any]: ...


def measure(name: str, scene: Scene | None, image: Any = None, *, registry: Registry | None = None) -> dict[str, Any]:
    """Run the metric plug-in ``name`` (made once per registry; ``registry``: the current one);
    a plug-in that raises is reported by name."""
    metric = (registry or current()).make(METRICS, name)
    result = guarded(lambda: metric.measure(scene, image), group=METRICS, plugin=name)
    if not isinstance(result, dict):
        raise PluginError(f"returned {type(result).__name__}, not a dict", group=METRICS, plugin=name)
    return result
