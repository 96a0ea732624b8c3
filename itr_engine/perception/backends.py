"""Perception as a peer of metrics: ``perceive(image, backend=...)`` reads an image with a
backend plug-in; no flow is compiled to read one."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

from ..defaults import DEFAULT_PERCEPTION
from ..errors import PluginError
from ..plugins import PERCEPTION, current, guarded
from ..scene import Scene
from .base import Frame, Perceiver

if TYPE_CHECKING:
    from ..plugins import Registry

__all__ = ["GROUP", "MAX_ANALYSED", "WORK_PER_PIXEL", "perceive", "perceiver"]

GROUP = PERCEPTION

#: Pixels a backend analyses at most: a larger image is shrunk to this many first (its aspect
#: kept) and the objects found are scaled back to the image's own coordinates, so no image a
#: client sends makes a backend work on more (the thesis backend needs about 30 bytes a pixel).
#: A 1920 x 1080 camera frame is analysed as it is.
MAX_ANALYSED = 2_100_000
#: Bytes a backend is counted to need per analysed pixel (against a server's image budget).
WORK_PER_PIXEL = 40


def perceiver(backend: str = DEFAULT_PERCEPTION, *, registry: Registry | None = None) -> Perceiver:
    """The perception backend named ``backend`` (made once per registry: a backend may build
    tables once; ``registry``: the current one by default)."""
    reg = registry or current()
    if not reg.names(GROUP):
        raise PluginError("no perception backend is installed, so images cannot be read; "
                          "give a scene JSON file instead", group=GROUP, plugin=backend)
    return cast(Perceiver, reg.make(GROUP, backend))


def perceive(image: Any, *, backend: str = DEFAULT_PERCEPTION, frame: int | None = None,
             metadata: Mapping[str, Any] | None = None, detections: Any = None,
             white: tuple[int, int] | None = None, registry: Registry | None = None) -> Scene:
    """Find the objects in an image with a perception plug-in.

    ``image`` is a path, a BGR numpy array, a camera index or a video file (its first
    frame); see :func:`itr_engine.perception.load_frame`. A backend with ``perceive_frame``
    gets a :class:`Frame`: the pixels with the source, ``metadata`` and ``detections``.
    ``white``: a pixel (x, y) of something white (a white card): the light's colour is taken
    from it and divided out first (:mod:`.balance`). A bad
    image raises :class:`ImageError`; a plug-in that is missing, fails to load or raises
    gives a :class:`PluginError` naming it. ``registry``: where the backend is found (the current one).
    """
    from ..limits import check, claim
    from .image import load_frame  # OpenCV is imported only when an image is read

    chosen = perceiver(backend, registry=registry)
    full = load_frame(image, frame=frame)
    height, width = full.shape[:2]
    if white is not None and not (0 <= white[0] < width and 0 <= white[1] < height):
        from ..errors import ImageError

        raise ImageError(f"the white reference ({white[0]}, {white[1]}) is outside the {width}x{height} image")
    picture, scale = _bounded(full)
    claim(WORK_PER_PIXEL * picture.shape[0] * picture.shape[1], "perceiving the image")
    check("perceiving the image")
    if white is not None:
        from .balance import balance_to_white

        picture = balance_to_white(picture, (min(int(white[0] * scale), picture.shape[1] - 1),
                                             min(int(white[1] * scale), picture.shape[0] - 1)))
    source = str(image) if isinstance(image, (str, Path)) else f"camera {image}" if isinstance(image, int) else None
    extra = {"scale": scale} if scale != 1.0 else {}
    whole = Frame(picture, source, {**dict(metadata or {}), **extra}, detections)
    by_frame = getattr(chosen, "perceive_frame", None)
    scene = guarded(lambda: by_frame(whole) if callable(by_frame) else chosen.perceive(picture), group=GROUP,
                    plugin=backend)
    if not isinstance(scene, Scene):
        raise PluginError(f"returned {type(scene).__name__}, not a Scene", group=GROUP, plugin=backend)
    if scale != 1.0:
        scene = _scaled_back(scene, scale, width, height)
    if isinstance(image, (str, Path)):
        scene = Scene(width=scene.width, height=scene.height, objects=scene.objects, source=str(image))
    return scene


def _bounded(picture: Any) -> tuple[Any, float]:
    """``picture`` shrunk to at most :data:`MAX_ANALYSED` pixels, and the factor it was shrunk by."""
    height, width = picture.shape[:2]
    if width * height <= MAX_ANALYSED:
        return picture, 1.0
    import cv2

    scale = (MAX_ANALYSED / (width * height)) ** 0.5
    size = (max(1, int(width * scale)), max(1, int(height * scale)))
    return cv2.resize(picture, size, interpolation=cv2.INTER_AREA), scale


def _scaled_back(scene: Scene, scale: float, width: int, height: int) -> Scene:
    """The objects a backend found on a picture shrunk by ``scale``, in the image's own pixels."""
    from dataclasses import replace

    k = 1.0 / scale

    def box(b: tuple[int, int, int, int]) -> tuple[int, int, int, int]:
        x, y = min(int(b[0] * k), width - 1), min(int(b[1] * k), height - 1)
        return x, y, max(1, min(round(b[2] * k), width - x)), max(1, min(round(b[3] * k), height - y))

    objects = [replace(o, bbox=box(o.bbox), centroid=(o.center[0] * k, o.center[1] * k),
                       area=None if o.area is None else o.area * k * k,
                       contour=None if o.contour is None else tuple((int(px * k), int(py * k)) for px, py in o.contour))
               for o in scene.objects]
    return Scene(width=width, height=height, objects=objects, source=scene.source)
