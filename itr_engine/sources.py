"""One way to turn what a person or host names into a Scene: a scene JSON file, or an image,
video or camera index read by a perception backend (no flow is compiled to read one)."""

from __future__ import annotations

from typing import Any, TypeGuard

from .defaults import DEFAULT_PERCEPTION
from .scene import Scene

__all__ = ["is_scene_file", "read_scene", "source_of"]


def is_scene_file(ref: Any) -> TypeGuard[str]:
    """True for a reference that names a scene JSON file rather than an image."""
    return isinstance(ref, str) and ref.lower().endswith(".json")


def source_of(text: str) -> str | int:
    """A command-line reference: digits are a camera index, anything else a path."""
    return int(text) if text.isdigit() else text


def read_scene(ref: Any, *, backend: str = DEFAULT_PERCEPTION, frame: int | None = None) -> Scene:
    """The scene ``ref`` names: a scene JSON file, or an image (path, array), a video file or a
    camera index, perceived with ``backend``."""
    if is_scene_file(ref):
        return Scene.load(ref)
    from .perception.backends import perceive

    return perceive(ref, backend=backend, frame=frame)
