"""The perception plug-in interface, and the frame a plug-in is given."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

from ..scene import Scene

__all__ = ["Frame", "Perceiver"]


@dataclass(frozen=True)
class Frame:
    """One picture to perceive, with what is known about it.

    ``pixels`` is the 8-bit BGR ``numpy`` array (read and checked by the engine); ``source``
    the path, ``"camera N"`` or ``None`` for an array; ``metadata`` what the caller passed
    along (a timestamp, a frame id, the camera's pose); ``detections`` a detector's output for
    this picture as the caller gave it (a vision_msgs/Detection2DArray or COCO results, see
    :mod:`itr_engine.detections`), or ``None``.
    """

    pixels: Any
    source: str | None = None
    metadata: Mapping[str, Any] = field(default_factory=dict)
    detections: Any = None

    @property
    def width(self) -> int:
        return int(self.pixels.shape[1])

    @property
    def height(self) -> int:
        return int(self.pixels.shape[0])


@runtime_checkable
class Perceiver(Protocol):
    """A perception backend, registered in the ``itr_engine.perception`` entry-point group.

    The entry point names a class (or any callable) that takes no arguments and returns an
    object with ``perceive``. ``perceive`` gets an 8-bit BGR ``numpy`` array (the engine has
    already read and checked the image) and returns a :class:`~itr_engine.Scene` of the
    image's size, with shape, colour, bbox, centroid, area and α for every object found.
    A backend that also has ``perceive_frame(frame: Frame) -> Scene`` is given the whole
    :class:`Frame` instead (the source, the metadata and any detections with the pixels).
    """

    name: str

    def perceive(self, image: Any) -> Scene: ...
