"""Perception: images to scenes. Backends are plug-ins (``itr_engine.perception`` entry points).

Built-in backends: ``blocks`` (default) in :mod:`.blocks`, ``thesis`` in :mod:`.thesis`.
"""

from .base import Perceiver
from .draw import draw_scene
from .generate import generate_scene, render_scene
from .image import load_frame, load_image

__all__ = ["Perceiver", "draw_scene", "generate_scene", "load_frame", "load_image", "render_scene"]
