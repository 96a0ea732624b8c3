"""Perception as a peer of metrics: ``perceive(image, backend=...)`` reads an image with a
backend plug-in; no flow is compiled to read one."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any, cast

from ..defaults import DEFAULT_PERCEPTION
from ..errors import PluginError
from ..plugins import guarded, load_plugin, plugin_names
from ..scene import Scene
from .base import Frame, Perceiver

__all__ = ["GROUP", "MADE", "perceive", "perceiver"]

GROUP = "itr_engine.perception"


#: Backends made so far, by name (one instance per process: a backend may build tables once).
MADE: dict[str, Perceiver] = {}


def perceiver(backend: str = DEFAULT_PERCEPTION) -> Perceiver:
    """The perception backend named ``backend`` (made once per process)."""
    if backend not in MADE:
        if not plugin_names(GROUP):
            raise PluginError("no perception backend is installed, so images cannot be read; "
                              "give a scene JSON file instead", group=GROUP, plugin=backend)
        factory = load_plugin(GROUP, backend)
        MADE[backend] = cast(Perceiver, guarded(factory, group=GROUP, plugin=backend, doing="could not be created:"))
    return MADE[backend]


def perceive(image: Any, *, backend: str = DEFAULT_PERCEPTION, frame: int | None = None,
             metadata: Mapping[str, Any] | None = None, detections: Any = None,
             white: tuple[int, int] | None = None) -> Scene:
    """Find the objects in an image with a perception plug-in.

    ``image`` is a path, a BGR numpy array, a camera index or a video file (its first
    frame); see :func:`itr_engine.perception.load_frame`. A backend with ``perceive_frame``
    gets a :class:`Frame`: the pixels with the source, ``metadata`` and ``detections``.
    ``white``: a pixel (x, y) of something white (a white card): the light's colour is taken
    from it and divided out first (:mod:`.balance`). A bad
    image raises :class:`ImageError`; a plug-in that is missing, fails to load or raises
    gives a :class:`PluginError` naming it.
    """
    from .image import load_frame  # OpenCV is imported only when an image is read

    chosen = perceiver(backend)
    picture = load_frame(image, frame=frame)
    if white is not None:
        from .balance import balance_to_white

        picture = balance_to_white(picture, white)
    source = str(image) if isinstance(image, (str, Path)) else f"camera {image}" if isinstance(image, int) else None
    whole = Frame(picture, source, dict(metadata or {}), detections)
    by_frame = getattr(chosen, "perceive_frame", None)
    scene = guarded(lambda: by_frame(whole) if callable(by_frame) else chosen.perceive(picture), group=GROUP,
                    plugin=backend)
    if not isinstance(scene, Scene):
        raise PluginError(f"returned {type(scene).__name__}, not a Scene", group=GROUP, plugin=backend)
    if isinstance(image, (str, Path)):
        scene = Scene(width=scene.width, height=scene.height, objects=scene.objects, source=str(image))
    return scene
