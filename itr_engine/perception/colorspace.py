"""sRGB, linear light and CIE L*a*b*: the conversions perception, the palette, the lights and
the generator share."""

from __future__ import annotations

from functools import lru_cache

import cv2
import numpy as np

__all__ = ["linear_table", "linear_to_srgb", "srgb_to_linear", "to_lab"]


def srgb_to_linear(c: np.ndarray) -> np.ndarray:
    """sRGB (0-1) to linear light (float32)."""
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4).astype(np.float32)


def linear_to_srgb(c: np.ndarray) -> np.ndarray:
    """Linear light to sRGB (0-1, clipped; float32)."""
    c = np.clip(c, 0, 1)
    return np.where(c <= 0.0031308, c * 12.92, 1.055 * np.power(c, 1 / 2.4) - 0.055).astype(np.float32)


def to_lab(rgb01: np.ndarray) -> np.ndarray:
    """float RGB in [0, 1] (any shape ending in 3) to CIE L*a*b* (L in 0-100)."""
    flat = np.ascontiguousarray(rgb01.reshape(-1, 1, 3).astype(np.float32))
    out: np.ndarray = cv2.cvtColor(flat, cv2.COLOR_RGB2LAB).reshape(rgb01.shape)
    return out


@lru_cache(maxsize=1)
def linear_table() -> np.ndarray:
    """Linear light (float32) of each 8-bit sRGB value, ``table[v]``: a look-up for 8-bit images."""
    return srgb_to_linear(np.arange(256, dtype=np.float32) / np.float32(255))
