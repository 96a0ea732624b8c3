"""A deterministic generator of photo-like scenes of blocks on a table, with ground truth.

``generate_scene(seed)`` draws random blocks (shape, colour, size, rotation), places them on
a plain or wood-grain table, and renders them with a lighting gradient, soft shadows, shading
across each block, sensor noise, blur and JPEG compression. ``render(blocks, style)`` renders
blocks you lay out yourself (the thesis figures are laid out in ``data/figure_scenes.yaml``).
The truth is a :class:`~itr_engine.scene.Scene` of what is visible: the bbox, area and
centroid of each block's visible part, and α from its contacts (see :func:`alpha_from_masks`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import lru_cache
from importlib import resources
from typing import Any, cast

import cv2
import numpy as np

from ..scene import Scene, SceneObject
from ..yaml12 import load_yaml12
from .colorspace import linear_to_srgb, srgb_to_linear
from .regions import MIN_OBJECT_FRACTION, alpha_from_masks

__all__ = ["Block", "GeneratedScene", "Style", "figure_scene", "generate_scene", "render", "scene_colors"]

SS = 2  # supersampling factor for anti-aliased edges


@lru_cache(maxsize=1)
def scene_colors() -> dict[str, Any]:
    """The generator's colour variants, tables and sizes (``data/scene_colors.yaml``)."""
    text = resources.files("itr_engine").joinpath("data/scene_colors.yaml").read_text("utf-8")
    data: dict[str, Any] = cast(dict[str, Any], load_yaml12(text))
    return data


@dataclass(frozen=True)
class Block:
    """One block to draw: centre and size in pixels, angle in degrees, colour as a name and sRGB."""

    shape: str
    color: str
    center: tuple[float, float]
    size: tuple[float, float]  # (width, height) before rotation; the diameter twice for a circle
    angle: float = 0.0
    rgb: tuple[int, int, int] | None = None

    def polygon(self, scale: float = 1.0) -> np.ndarray:
        cx, cy = self.center[0] * scale, self.center[1] * scale
        w, h = self.size[0] * scale, self.size[1] * scale
        if self.shape == "circle":
            t = np.linspace(0, 2 * math.pi, 180, endpoint=False)
            pts = np.stack([np.cos(t) * w / 2, np.sin(t) * h / 2], axis=1)
        elif self.shape == "triangle":
            r = w / math.sqrt(3)
            t = np.array([-90.0, 30.0, 150.0]) * math.pi / 180
            pts = np.stack([np.cos(t) * r, np.sin(t) * r], axis=1)
        else:
            pts = np.array([[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2]])
        a = math.radians(self.angle)
        rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
        out: np.ndarray = pts @ rot.T + np.array([cx, cy])
        return out

    @property
    def radius(self) -> float:
        """Radius of a circle around the block (for placement)."""
        if self.shape == "triangle":
            return self.size[0] / math.sqrt(3)
        return math.hypot(self.size[0], self.size[1]) / 2


@dataclass(frozen=True)
class Style:
    """How the photo looks: table, light, shadows, noise, blur, compression."""

    width: int = 640
    height: int = 480
    table: str = "oak"
    light: tuple[float, float, float] = (1.0, 0.0, 0.0)  # gain, gradient strength, gradient angle (deg)
    vignette: float = 0.0
    shadow: float = 0.15  # darkening under the shadow (0-0.25)
    shadow_offset: tuple[float, float] = (6.0, 8.0)
    shading: float = 0.05  # brightness change across a block
    noise: float = 2.0  # sensor noise, standard deviation in 8-bit levels
    blur: float = 0.6  # Gaussian blur sigma in pixels
    jpeg: int | None = 90  # JPEG quality, None for none
    grain_seed: int = 0
    illuminant: tuple[float, float, float] = (1.0, 1.0, 1.0)  # linear-RGB gains of the light's colour
    second_table: str | None = None  # a second surface (a board on the floor) ...
    second_edge: tuple[float, float] = (0.0, 0.5)  # ... beyond a line: its normal's angle (deg), offset (0-1)
    studs: bool = False  # square and rectangular blocks get studs and a darker side, as LEGO bricks do


@dataclass
class GeneratedScene:
    """A rendered image (BGR), its ground truth, and what made it."""

    image: np.ndarray
    truth: Scene
    blocks: list[Block]
    style: Style
    visible: list[float] = field(default_factory=list)  # visible fraction of each block

    def truth_dict(self) -> dict[str, Any]:
        data = self.truth.to_dict()
        for obj, frac in zip(data["objects"], self.visible, strict=True):
            obj["visible"] = round(frac, 3)
        data["generator"] = {"style": {k: getattr(self.style, k) for k in self.style.__dataclass_fields__}}
        return data


def _table(style: Style, rng: np.random.Generator) -> np.ndarray:
    """The table as float RGB in [0, 1] at the supersampled size, before lighting."""
    info = scene_colors()["tables"][style.table]
    h, w = style.height * SS, style.width * SS
    base = np.array(info["color"], np.float32) / 255.0
    img = np.empty((h, w, 3), np.float32)
    img[:] = base
    grain = float(info.get("grain", 0.0))
    if grain > 0:
        yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
        angle = rng.uniform(-0.3, 0.3)
        u = xx * math.cos(angle) + yy * math.sin(angle)
        v = -xx * math.sin(angle) + yy * math.cos(angle)
        warp = cv2.GaussianBlur(rng.standard_normal((h // 16 + 1, w // 16 + 1)).astype(np.float32), (0, 0), 2)
        warp = cv2.resize(warp, (w, h), interpolation=cv2.INTER_CUBIC) * 40.0
        period = rng.uniform(10, 22) * SS
        rings = np.sin((v + warp) * (2 * math.pi / period) + 0.002 * u)
        fine = cv2.GaussianBlur(rng.standard_normal((h, w)).astype(np.float32), (0, 0), SS)
        tex = 1.0 + grain * (0.8 * rings + 0.6 * fine)
        img *= tex[:, :, None]
    else:
        fine = cv2.GaussianBlur(rng.standard_normal((h, w)).astype(np.float32), (0, 0), 1.5 * SS)
        img *= (1.0 + 0.01 * fine)[:, :, None]
    return img


def _light(style: Style, shape: tuple[int, int]) -> np.ndarray:
    h, w = shape
    gain, strength, angle = style.light
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    xn, yn = xx / w - 0.5, yy / h - 0.5
    a = math.radians(angle)
    field_ = gain * (1.0 + strength * (xn * math.cos(a) + yn * math.sin(a)))
    if style.vignette:
        field_ *= 1.0 - style.vignette * (xn**2 + yn**2) * 2
    out: np.ndarray = np.asarray(field_, np.float32)
    return out


def _studs(block: Block, mask: np.ndarray, origin: tuple[int, int]) -> np.ndarray:
    """Brightness over a brick seen from above (supersampled crop): a darker side along its
    edge (its 3-D side and bevel) and a grid of studs, each lit on one side and shadowed on
    the other, so its outline is ragged and its colour uneven, as in a photo."""
    side = cv2.erode(mask, np.ones((3, 3), np.uint8), iterations=max(2, round(0.06 * min(block.size) * SS)))
    out = np.where(side > 127, 1.0, 0.72).astype(np.float32)
    w, h = block.size[0] * SS, block.size[1] * SS
    pitch = min(w, h) / 2
    nx, ny = max(1, round(w / pitch)), max(1, round(h / pitch))
    a = math.radians(block.angle)
    cx, cy = block.center[0] * SS - origin[0], block.center[1] * SS - origin[1]
    r = 0.3 * pitch
    for i in range(nx):
        for j in range(ny):
            u, v = (i + 0.5) * w / nx - w / 2, (j + 0.5) * h / ny - h / 2
            x, y = cx + u * math.cos(a) - v * math.sin(a), cy + u * math.sin(a) + v * math.cos(a)
            cv2.circle(out, (round(x + 0.25 * r), round(y + 0.25 * r)), round(r), 0.8, -1, cv2.LINE_AA)
            cv2.circle(out, (round(x), round(y)), round(r), 1.12, -1, cv2.LINE_AA)
    return out


def render(blocks: list[Block], style: Style, *, seed: int = 0) -> GeneratedScene:
    """Render ``blocks`` (drawn in order, later ones on top) with ``style``; deterministic in ``seed``."""
    rng = np.random.default_rng(seed)
    h, w = style.height * SS, style.width * SS
    lin = srgb_to_linear(_table(style, rng))
    if style.second_table is not None:
        other = srgb_to_linear(_table(replace(style, table=style.second_table), rng))
        yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
        a = math.radians(style.second_edge[0])
        side = (xx / w - 0.5) * math.cos(a) + (yy / h - 0.5) * math.sin(a) > style.second_edge[1] - 0.5
        lin = np.where(side[:, :, None], other, lin)
    masks: list[np.ndarray] = []
    for block in blocks:
        m = np.zeros((h, w), np.uint8)
        cv2.fillPoly(m, [np.round(block.polygon(SS) * 16).astype(np.int32)], 255, cv2.LINE_AA, shift=4)
        masks.append(m)
    if style.shadow > 0 and blocks:
        shadow = np.zeros((h, w), np.float32)
        dx, dy = style.shadow_offset[0] * SS, style.shadow_offset[1] * SS
        moved = np.array([[1, 0, dx], [0, 1, dy]], np.float32)
        for m in masks:
            shadow = np.maximum(shadow, cv2.warpAffine(m, moved, (w, h)).astype(np.float32) / 255.0)
        shadow = cv2.GaussianBlur(shadow, (0, 0), 5 * SS)
        lin *= (1.0 - style.shadow * shadow)[:, :, None]
    colors = scene_colors()["blocks"]
    for block, m in zip(blocks, masks, strict=True):
        rgb = block.rgb or tuple(colors[block.color][int(rng.integers(len(colors[block.color])))])
        col = srgb_to_linear(np.array(rgb, np.float32) / 255.0)
        x0, y0, bw, bh = cv2.boundingRect(m)
        if bw == 0 or bh == 0:
            continue
        sl = (slice(y0, y0 + bh), slice(x0, x0 + bw))
        yy, xx = np.mgrid[0:bh, 0:bw].astype(np.float32)
        a = rng.uniform(0, 2 * math.pi)
        ramp = ((xx / max(bw, 1) - 0.5) * math.cos(a) + (yy / max(bh, 1) - 0.5) * math.sin(a)) * 2
        shade = (1.0 + style.shading * ramp)[:, :, None]
        alpha = (m[sl].astype(np.float32) / 255.0)[:, :, None]
        if style.studs and block.shape in ("square", "rectangle"):
            shade = shade * _studs(block, m[sl], (x0, y0))[:, :, None]
        lin[sl] = lin[sl] * (1 - alpha) + col * shade * alpha
    lin *= _light(style, (h, w))[:, :, None] * np.array(style.illuminant, np.float32)
    srgb = linear_to_srgb(lin)
    img = cv2.resize(srgb, (style.width, style.height), interpolation=cv2.INTER_AREA)
    if style.blur > 0:
        img = cv2.GaussianBlur(img, (0, 0), style.blur)
    img = img * 255.0 + rng.normal(0, style.noise, img.shape).astype(np.float32)
    bgr = cv2.cvtColor(np.clip(img + 0.5, 0, 255).astype(np.uint8), cv2.COLOR_RGB2BGR)
    if style.jpeg:
        ok, enc = cv2.imencode(".jpg", bgr, [cv2.IMWRITE_JPEG_QUALITY, int(style.jpeg)])
        if ok:
            bgr = cv2.imdecode(enc, cv2.IMREAD_COLOR)
    return GeneratedScene(bgr, *_truth(blocks, masks, style))


def _truth(blocks: list[Block], masks: list[np.ndarray], style: Style) -> tuple[Scene, list[Block], Style, list[float]]:
    full = [cv2.resize(m, (style.width, style.height), interpolation=cv2.INTER_AREA) >= 128 for m in masks]
    visible = []
    above = np.zeros((style.height, style.width), bool)
    for m in reversed(full):
        visible.append(m & ~above)
        above |= m
    visible.reverse()
    least = MIN_OBJECT_FRACTION * style.width * style.height
    keep = [i for i, v in enumerate(visible) if v.sum() >= least]
    alphas = alpha_from_masks([visible[i] for i in keep])
    objects, fractions = [], []
    for new_id, (i, alpha) in enumerate(zip(keep, alphas, strict=True)):
        v = visible[i]
        ys, xs = np.nonzero(v)
        x0, y0 = int(xs.min()), int(ys.min())
        bbox = (x0, y0, int(xs.max()) - x0 + 1, int(ys.max()) - y0 + 1)
        objects.append(SceneObject(id=new_id, shape=blocks[i].shape, color=blocks[i].color, bbox=bbox,
                                   centroid=(round(float(xs.mean()), 1), round(float(ys.mean()), 1)),
                                   area=float(v.sum()), alpha=alpha))
        fractions.append(float(v.sum()) / max(float(full[i].sum()), 1.0))
    return (Scene(width=style.width, height=style.height, objects=objects),
            [blocks[i] for i in keep], style, fractions)


def _random_block(rng: np.random.Generator, scale: float, colors: list[str]) -> Block:
    info = scene_colors()
    shape = str(rng.choice(["circle", "square", "rectangle", "triangle"]))
    lo, hi = info["sizes"][shape]
    s = float(rng.uniform(lo, hi)) * scale
    size = (s * float(rng.uniform(*info["aspect"])), s) if shape == "rectangle" else (s, s)
    angle = float(rng.uniform(0, 180)) if shape != "circle" else 0.0
    return Block(shape, str(rng.choice(colors)), (0.0, 0.0), size, angle)


def generate_scene(seed: int, *, n: int | None = None, width: int = 640, height: int = 480,
                   touching: float = 0.0, border: float = 0.0, style: Style | None = None,
                   photo: bool = False) -> GeneratedScene:
    """A random scene of ``n`` blocks (3-10 when not given), deterministic in ``seed``.

    ``touching`` is the chance that a block is placed against (or partly over) another one;
    ``border`` the chance that it is placed across the image border. Otherwise blocks stand
    apart, as on a tidy table. ``photo``: what real photos do besides, each drawn at random:
    a warm or cool illuminant, a second surface beyond a line (half the scenes), bricks with
    studs and darker sides, and low-contrast blocks (a fifth of them take the block colour
    nearest the surface under them: white on a white board, black or brown on walnut).
    """
    rng = np.random.default_rng(seed)
    info = scene_colors()
    count = int(rng.integers(3, 11)) if n is None else n
    scale = min(width / 640, height / 480)
    if style is None:
        tables = sorted(t for t, spec in info["tables"].items() if not spec.get("photo"))
        style = Style(width=width, height=height, table=str(rng.choice(tables)),
                      light=(float(rng.uniform(0.85, 1.1)), float(rng.uniform(0.0, 0.45)), float(rng.uniform(0, 360))),
                      vignette=float(rng.uniform(0, 0.3)), shadow=float(rng.uniform(0.08, 0.2)),
                      shadow_offset=(float(rng.uniform(-8, 8)) * scale, float(rng.uniform(3, 10)) * scale),
                      shading=float(rng.uniform(0.0, 0.07)), noise=float(rng.uniform(1.0, 4.0)),
                      blur=float(rng.uniform(0.3, 1.1)), jpeg=int(rng.integers(70, 96)), grain_seed=seed)
    colors = sorted(info["blocks"])
    low_contrast = 0.0
    if photo:
        names = sorted(info["illuminants"])
        second = str(rng.choice(sorted(info["tables"]))) if rng.random() < 0.5 else None
        style = replace(style, illuminant=tuple(info["illuminants"][names[int(rng.integers(len(names)))]]),
                        second_table=second if second != style.table else None,
                        second_edge=(float(rng.uniform(0, 360)), float(rng.uniform(0.3, 0.7))), studs=True)
        low_contrast = 0.2
    placed: list[Block] = []
    margin = 14 * scale
    for _ in range(count):
        for _attempt in range(200):
            b = _random_block(rng, scale, colors)
            r = b.radius
            if placed and rng.random() < touching:
                other = placed[int(rng.integers(len(placed)))]
                a = rng.uniform(0, 2 * math.pi)
                d = (other.radius + r) * float(rng.uniform(0.7, 0.95))
                c = (other.center[0] + d * math.cos(a), other.center[1] + d * math.sin(a))
                ok = r <= c[0] <= width - r and r <= c[1] <= height - r
            else:
                pad = -r * 0.4 if rng.random() < border else r + 4
                c = (float(rng.uniform(pad, width - pad)), float(rng.uniform(pad, height - pad)))
                ok = all(math.dist(c, o.center) >= r + o.radius + margin for o in placed)
            if ok:
                # no draw at all in other scenes, so that every seed keeps its scene
                low = low_contrast > 0 and rng.random() < low_contrast
                color = _nearest_block_color(style, c, width, height) if low else b.color
                placed.append(Block(b.shape, color, c, b.size, b.angle))
                break
    return render(placed, style, seed=seed)


def _nearest_block_color(style: Style, at: tuple[float, float], width: int, height: int) -> str:
    """The block colour most like the surface at ``at`` in L*a*b* (a low-contrast block)."""
    info = scene_colors()
    table = style.table
    if style.second_table is not None:
        a = math.radians(style.second_edge[0])
        if (at[0] / width - 0.5) * math.cos(a) + (at[1] / height - 0.5) * math.sin(a) > style.second_edge[1] - 0.5:
            table = style.second_table

    def lab(rgb: list[int]) -> np.ndarray:
        bgr = np.array([[rgb[::-1]]], np.float32) / 255.0  # float input: L* 0-100, a* b* signed
        out: np.ndarray = cv2.cvtColor(bgr, cv2.COLOR_BGR2LAB)[0, 0]
        return out

    base = lab(info["tables"][table]["color"])
    return str(min(info["blocks"], key=lambda name: float(np.linalg.norm(lab(info["blocks"][name][0]) - base))))


@lru_cache(maxsize=1)
def _figures() -> dict[str, Any]:
    text = resources.files("itr_engine").joinpath("data/figure_scenes.yaml").read_text("utf-8")
    data: dict[str, Any] = cast(dict[str, Any], load_yaml12(text))
    return data


def figure_scene(name: str, *, seed: int = 0) -> GeneratedScene:
    """A scene laid out after a thesis figure (``figure23``, ``figure26``) in ``data/figure_scenes.yaml``."""
    spec = _figures()[name]
    style = Style(**{k: tuple(v) if isinstance(v, list) else v for k, v in spec.get("style", {}).items()})  # type: ignore[arg-type]
    blocks = [Block(b["shape"], b["color"], tuple(b["center"]), tuple(b["size"]), float(b.get("angle", 0)))
              for b in spec["blocks"]]
    return render(blocks, style, seed=seed)
