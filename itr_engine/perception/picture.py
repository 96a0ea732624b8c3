"""A scene given as objects drawn as a picture (:func:`render_scene`): for a screen (``itr
tui`` with a scene file) at the scene's size, or within a bounded size (``fit``: the server's
``view`` of a session started on objects), where what it costs is bounded by the canvas, not
by the scene: one canvas, each object drawn into its own small box and composited at once (no
full-size mask per object is kept), its pixels claimed from the request's image budget
(:func:`~itr_engine.limits.claim`), and the request's time limit checked as it goes."""

from __future__ import annotations

import math
from dataclasses import replace

import cv2
import numpy as np

from ..limits import check, claim
from ..scene import Scene
from .colorspace import linear_to_srgb, srgb_to_linear
from .generate import SS, Block, Style, _light, _table, render, scene_colors

__all__ = ["BYTES_PER_PIXEL", "render_scene", "scene_blocks"]

#: Bytes a bounded drawing holds at most per pixel of its (supersampled) canvas: the linear
#: picture, the table's texture and the light field while they are made, and the shadow.
BYTES_PER_PIXEL = 64
_CHECK_EVERY = 256  # objects drawn between two looks at the request's time limit


def scene_blocks(scene: Scene) -> list[Block]:
    """Each object as the block drawn for it: its shape and colour in its bbox. An object of a
    category and no shape is drawn as what it is, seen from above: a kitchen's round things
    (plates, mugs, pans) as discs, its long ones (forks, knives) as bars, anything else as its box."""
    from ..testing import kitchen_categories

    colors = scene_colors()["blocks"]
    kitchen = kitchen_categories()
    blocks = []
    for o in scene.objects:
        _, _, w, h = o.bbox
        cx, cy = o.center
        shape = o.shape
        if shape == "unknown":
            kind = kitchen.get(o.category)
            shape = "rectangle" if kind is None or kind.get("long") else "circle"
        rgb = tuple(colors[o.color][0]) if o.color in colors else (128, 128, 128)
        size = (float(min(w, h)), float(min(w, h))) if shape in ("circle", "square", "triangle") else (float(w),
                                                                                                      float(h))
        blocks.append(Block(shape, o.color, (float(cx), float(cy)), size, 0.0, rgb))
    return blocks


def render_scene(scene: Scene, *, table: str = "linen", seed: int = 0,
                 fit: tuple[int, int] | None = None) -> np.ndarray:
    """A clean picture (BGR) of a scene given as objects (a scene JSON has no image): each
    object drawn as its shape and colour (:func:`scene_blocks`), on a plain table (no noise,
    blur or compression). ``fit`` (width, height): drawn shrunk to fit it (never enlarged), in
    memory of that size whatever the scene's size and number of objects."""
    style = Style(width=scene.width, height=scene.height, table=table, shadow=0.1, noise=0.0, blur=0.0, jpeg=None,
                  shading=0.0)
    if fit is None:
        return render(scene_blocks(scene), style, seed=seed).image
    return _bounded(scene, style, fit, seed)


def _bounded(scene: Scene, style: Style, fit: tuple[int, int], seed: int) -> np.ndarray:
    scale = min(1.0, fit[0] / scene.width, fit[1] / scene.height)
    small = replace(style, width=max(1, round(scene.width * scale)), height=max(1, round(scene.height * scale)))
    w, h = small.width * SS, small.height * SS
    claim(BYTES_PER_PIXEL * w * h, "drawing the scene")
    rng = np.random.default_rng(seed)
    lin = srgb_to_linear(_table(small, rng))
    k = scale * SS  # scene pixels to canvas pixels
    blocks = scene_blocks(scene)
    shadow = np.zeros((h, w), np.uint8)
    offset = (style.shadow_offset[0] * k, style.shadow_offset[1] * k)
    for i, block in enumerate(blocks):
        if i % _CHECK_EVERY == 0:
            check("drawing the scene")
        _draw(shadow, block, k, (-offset[0], -offset[1]))
    if blocks:
        soft = cv2.GaussianBlur(shadow.astype(np.float32) / 255.0, (0, 0), max(5 * k, 0.5))
        lin *= (1.0 - style.shadow * soft)[:, :, None]
    del shadow
    colors: dict[tuple[int, ...], np.ndarray] = {}
    for i, block in enumerate(blocks):
        if i % _CHECK_EVERY == 0:
            check("drawing the scene")
        _composite(lin, block, k, colors)
    lin *= _light(small, (h, w))[:, :, None]
    srgb = cv2.resize(linear_to_srgb(lin), (small.width, small.height), interpolation=cv2.INTER_AREA)
    out: np.ndarray = cv2.cvtColor(np.clip(srgb * 255.0 + 0.5, 0, 255).astype(np.uint8), cv2.COLOR_RGB2BGR)
    return out


def _draw(canvas: np.ndarray, block: Block, k: float, origin: tuple[float, float]) -> None:
    """Fill ``block`` (scaled by ``k``, moved by ``-origin``) into ``canvas`` with 255,
    anti-aliased: a circle as OpenCV's ellipse, the others as their corners (upright, as
    :func:`scene_blocks` makes them), in fixed point (4 fraction bits) kept near the canvas (an
    object far outside it stays outside, within int32)."""
    h, w = canvas.shape[:2]
    cx, cy = block.center[0] * k - origin[0], block.center[1] * k - origin[1]
    bw, bh = block.size[0] * k / 2, block.size[1] * k / 2
    if block.shape == "circle":
        centre = (_fix(cx, w), _fix(cy, h))
        cv2.ellipse(canvas, centre, (_fix(bw, w), _fix(bh, h)), 0, 0, 360, 255, -1, cv2.LINE_AA, 4)
        return
    if block.shape == "triangle":
        r = block.size[0] * k / math.sqrt(3)
        corners = [(cx, cy - r), (cx + r * _COS30, cy + r / 2), (cx - r * _COS30, cy + r / 2)]
    else:
        corners = [(cx - bw, cy - bh), (cx + bw, cy - bh), (cx + bw, cy + bh), (cx - bw, cy + bh)]
    points = np.array([[_fix(x, w), _fix(y, h)] for x, y in corners], np.int32)
    cv2.fillPoly(canvas, [points], 255, cv2.LINE_AA, shift=4)


_COS30 = math.cos(math.radians(30))


def _fix(value: float, size: int) -> int:
    return round(min(max(value, -size), 2 * size) * 16)


def _box(block: Block, k: float) -> tuple[float, float, float, float]:
    """The block's box on the canvas (scaled by ``k``): x0, y0, x1, y1."""
    cx, cy = block.center[0] * k, block.center[1] * k
    r = block.size[0] * k / math.sqrt(3) if block.shape == "triangle" else 0.0
    bw, bh = max(block.size[0] * k / 2, r), max(block.size[1] * k / 2, r)
    return cx - bw, cy - bh, cx + bw, cy + bh


def _composite(lin: np.ndarray, block: Block, k: float, colors: dict[tuple[int, ...], np.ndarray]) -> None:
    """Draw one block over ``lin`` (linear RGB), through a mask of its own box only."""
    h, w = lin.shape[:2]
    bx0, by0, bx1, by1 = _box(block, k)
    x0, y0 = max(math.floor(bx0) - 1, 0), max(math.floor(by0) - 1, 0)
    x1, y1 = min(math.ceil(bx1) + 2, w), min(math.ceil(by1) + 2, h)
    if x1 <= x0 or y1 <= y0:
        return
    mask = np.zeros((y1 - y0, x1 - x0), np.uint8)
    _draw(mask, block, k, (x0, y0))
    assert block.rgb is not None
    col = colors.get(block.rgb)
    if col is None:
        col = colors[block.rgb] = srgb_to_linear(np.array(block.rgb, np.float32) / 255.0)
    alpha = (mask.astype(np.float32) * (1 / 255.0))[:, :, None]
    sl = (slice(y0, y1), slice(x0, x1))
    lin[sl] += (col - lin[sl]) * alpha
