"""Perception: images to scenes. Backends are plug-ins (``itr_engine.perception`` entry points).

``perceive(image, backend=...)`` reads an image with a backend, as ``metrics.measure`` runs
a metric. Built-in backends: ``blocks`` (default) in :mod:`.blocks`, ``thesis`` in :mod:`.thesis`.
Names are imported on first use (:mod:`itr_engine.lazy`): OpenCV loads when an image does.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy import exports

if TYPE_CHECKING:
    from .backends import perceive, perceiver
    from .base import Frame, Perceiver
    from .draw import draw_scene
    from .generate import generate_scene, render_scene
    from .image import decode_image, load_frame, load_image

_HOMES = {"perceive": "backends", "perceiver": "backends",
          "Frame": "base", "Perceiver": "base", "draw_scene": "draw", "generate_scene": "generate",
          "render_scene": "generate",
          "load_frame": "image", "load_image": "image", "decode_image": "image"}

__all__ = ["Frame", "Perceiver", "decode_image", "draw_scene", "generate_scene", "load_frame", "load_image", "perceive",
           "perceiver", "render_scene"]

__getattr__, __dir__ = exports(__name__, globals(), _HOMES)
