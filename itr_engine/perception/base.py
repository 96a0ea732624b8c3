"""The perception plug-in interface."""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

from ..scene import Scene

__all__ = ["Perceiver"]


@runtime_checkable
class Perceiver(Protocol):
    """A perception backend, registered in the ``itr_engine.perception`` entry-point group.

    The entry point names a class (or any callable) that takes no arguments and returns an
    object with ``perceive``. ``perceive`` gets an 8-bit BGR ``numpy`` array (the engine has
    already read and checked the image) and returns a :class:`~itr_engine.Scene` of the
    image's size, with shape, colour, bbox, centroid, area and α for every object found.
    """

    name: str

    def perceive(self, image: Any) -> Scene: ...
