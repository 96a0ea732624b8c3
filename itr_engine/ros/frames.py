"""Camera frames: a sensor_msgs/Image's fields as a BGR array, every field checked first.

Encodings ``bgr8``, ``rgb8``, ``bgra8``, ``rgba8`` and ``mono8``; any ``step`` (row stride) at
least the row's bytes, the padding dropped. A frame that is empty, larger than
:data:`MAX_SIDE` or :data:`MAX_PIXELS`, of another encoding, or whose data is not ``step *
height`` bytes is an :class:`~itr_engine.errors.ImageError` naming the field.
"""

from __future__ import annotations

from typing import Any

from ..errors import ImageError

__all__ = ["ENCODINGS", "MAX_PIXELS", "MAX_SIDE", "to_bgr"]

#: encoding -> (bytes per pixel, the OpenCV conversion to BGR, or None for BGR itself)
ENCODINGS: dict[str, tuple[int, str | None]] = {
    "bgr8": (3, None), "rgb8": (3, "COLOR_RGB2BGR"), "bgra8": (4, "COLOR_BGRA2BGR"), "rgba8": (4, "COLOR_RGBA2BGR"),
    "mono8": (1, "COLOR_GRAY2BGR")}
#: A frame's width and height at most, and its pixels at most (a 4096 x 4096 camera fits).
MAX_SIDE = 8192
MAX_PIXELS = 4096 * 4096


def to_bgr(width: int, height: int, encoding: str, step: int, data: Any, *, source: str = "image") -> Any:
    """The frame as a BGR ``uint8`` array of ``height`` x ``width`` x 3 (a copy: the message's
    buffer is not kept)."""
    import numpy as np

    if encoding not in ENCODINGS:
        raise ImageError(f"encoding {encoding[:32]!r} is not supported (supported: {', '.join(ENCODINGS)})",
                         source=source)
    if not (0 < width <= MAX_SIDE and 0 < height <= MAX_SIDE) or width * height > MAX_PIXELS:
        raise ImageError(f"a frame is 1 to {MAX_SIDE} pixels a side and at most {MAX_PIXELS} pixels, got "
                         f"{width}x{height}", source=source)
    channels, conversion = ENCODINGS[encoding]
    row = width * channels
    if step < row:
        raise ImageError(f"step {step} is smaller than a row of {width} {encoding} pixels ({row} bytes)",
                         source=source)
    size = len(data)
    if size != step * height:
        raise ImageError(f"data has {size} bytes; step {step} x height {height} is {step * height}", source=source)
    rows = np.frombuffer(data, np.uint8).reshape(height, step)[:, :row]
    pixels = rows.reshape(height, width, channels) if channels > 1 else rows
    if conversion is None:
        return np.ascontiguousarray(pixels).copy()
    import cv2

    return cv2.cvtColor(np.ascontiguousarray(pixels), getattr(cv2, conversion))
