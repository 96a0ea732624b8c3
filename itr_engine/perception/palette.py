"""Naming colours: the palette of ``data/palette.yaml`` in CIE L*a*b*, and vectorised lookup."""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from functools import cached_property, lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, cast

import cv2
import numpy as np

from ..yaml12 import load_yaml12

__all__ = ["LUT_FILE", "Palette", "palette", "to_lab", "write_lut"]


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


@dataclass(frozen=True)
class Palette:
    names: tuple[str, ...]
    labs: np.ndarray  # (k, 3) prototypes in L*a*b*
    owner: np.ndarray  # (k,) index into names for each prototype
    lightness_weight: float
    neutral_chroma: float
    white_l: float
    black_l: float

    def name_lab(self, lab: np.ndarray) -> np.ndarray:
        """Index into ``names`` for each L*a*b* row of ``lab`` (shape (n, 3))."""
        lab = lab.reshape(-1, 3)
        w = np.array([self.lightness_weight, 1.0, 1.0], np.float32)
        chromatic = [i for i, n in enumerate(self.names) if n not in ("white", "grey", "black")]
        keep = np.isin(self.owner, chromatic)
        d = (((lab[:, None, :] - self.labs[None, keep, :]) * w) ** 2).sum(axis=2)
        out = self.owner[keep][np.argmin(d, axis=1)]
        chroma = np.hypot(lab[:, 1], lab[:, 2])
        light = lab[:, 0]
        # dark colours have less chroma to show: the bar falls with lightness below L* 50, to half
        neutral = chroma < self.neutral_chroma * np.clip(light / 50.0, 0.5, 1.0)
        grey = np.where(light >= self.white_l, self.names.index("white"),
                        np.where(light < self.black_l, self.names.index("black"), self.names.index("grey")))
        return np.where(neutral, grey, out)

    digest: str = ""  # of the palette file this palette was read from
    illuminants: tuple[tuple[float, float, float], ...] = ((1.0, 1.0, 1.0),)
    illuminant_spread: float = 0.35
    least_alternative: float = 0.1

    def cast_weights(self, brightest_rgb01: np.ndarray) -> np.ndarray:
        """How well each of :attr:`illuminants` explains the image's brightest colour (sRGB 0-1,
        e.g. a high percentile per channel): weights summing to 1, daylight's at least a half (what
        is seen stays the likeliest reading; the others are alternatives)."""
        lin = np.maximum(srgb_to_linear(np.asarray(brightest_rgb01, np.float64)), 1e-4)
        cast = np.log(lin / lin.max())
        gains = np.log(np.array(self.illuminants, np.float64))
        w = np.exp(-(np.linalg.norm(gains - cast, axis=1) / self.illuminant_spread) ** 2)
        w = w / w.sum()
        rest = w[1:].sum()
        if w[0] < 0.5:  # the first light is daylight
            w[1:] *= 0.5 / max(rest, 1e-12)
            w[0] = 0.5
        out: np.ndarray = w / w.sum()
        return out

    def alternatives(self, rgb01: np.ndarray, weights: np.ndarray) -> dict[str, float]:
        """The names one sRGB colour (0-1) takes under each light, weighted; the first is what
        it looks like as seen. Names below :attr:`least_alternative` are left out."""
        seen = linear_to_srgb(srgb_to_linear(np.asarray(rgb01, np.float32)) / np.array(self.illuminants, np.float32))
        out: dict[str, float] = {}
        for index, w in zip(self.name_lab(to_lab(seen)), weights, strict=True):  # one name per light
            out[self.names[int(index)]] = out.get(self.names[int(index)], 0.0) + float(w)
        # rounded down, so that they never sum to more than 1
        return {n: math.floor(p * 1000) / 1000 for n, p in sorted(out.items(), key=lambda kv: -kv[1])
                if p >= self.least_alternative}

    @cached_property
    def lut(self) -> np.ndarray:
        """Name index for every RGB colour quantised to 32 levels a channel (``lut[r >> 3, g >> 3, b >> 3]``):
        the packaged table (``data/palette_lut.npz``) when it was made from this very palette, else
        computed (about 70 ms)."""
        try:
            with resources.files("itr_engine").joinpath(LUT_FILE).open("rb") as fh, np.load(fh) as data:
                if bytes(data["digest"]).decode() == self.digest and self.digest:
                    return np.array(data["lut"], np.uint8)
        except (OSError, KeyError, ValueError):
            pass
        return self.compute_lut()

    def compute_lut(self) -> np.ndarray:
        levels = (np.arange(32, dtype=np.float32) * 8 + 4) / 255.0
        r, g, b = np.meshgrid(levels, levels, levels, indexing="ij")
        rgb = np.stack([r, g, b], axis=-1)
        return self.name_lab(to_lab(rgb).reshape(-1, 3)).reshape(32, 32, 32).astype(np.uint8)

    def name_rgb8(self, rgb: np.ndarray) -> np.ndarray:
        """Name index of each 8-bit RGB row of ``rgb`` (shape (n, 3)), through :attr:`lut`."""
        q = (rgb >> 3).astype(np.intp)
        out: np.ndarray = self.lut[q[:, 0], q[:, 1], q[:, 2]]
        return out

    def name(self, lab: np.ndarray) -> str:
        """The name of one L*a*b* colour."""
        return self.names[int(self.name_lab(np.asarray(lab, np.float32))[0])]


#: The colour-name table made from ``data/palette.yaml``, shipped so that the first image of a
#: process is named at once; ``python -m itr_engine.perception.palette`` writes it again.
LUT_FILE = "data/palette_lut.npz"


@lru_cache(maxsize=1)
def palette() -> Palette:
    """The packaged palette (``data/palette.yaml``)."""
    raw_bytes = resources.files("itr_engine").joinpath("data/palette.yaml").read_bytes()
    text = raw_bytes.decode("utf-8")
    raw = cast(dict[str, Any], load_yaml12(text))
    names = tuple(raw["prototypes"])
    rgb, owner = [], []
    for i, name in enumerate(names):
        for proto in raw["prototypes"][name]:
            rgb.append(proto)
            owner.append(i)
    labs = to_lab(np.array(rgb, np.float32) / 255.0)
    lights = tuple(tuple(float(g) for g in gains) for gains in raw["illuminants"].values())
    return Palette(names, labs.astype(np.float32), np.array(owner), float(raw["lightness_weight"]),
                   float(raw["neutral_chroma"]), float(raw["neutral"]["white"]), float(raw["neutral"]["black"]),
                   hashlib.sha256(raw_bytes).hexdigest(), lights,  # type: ignore[arg-type]
                   float(raw["illuminant_spread"]), float(raw["least_alternative"]))


def write_lut(path: str | Path) -> None:
    """Write the colour-name table of the packaged palette to ``path`` (an .npz)."""
    p = palette()
    np.savez_compressed(path, lut=p.compute_lut(), digest=np.frombuffer(p.digest.encode(), np.uint8))


if __name__ == "__main__":
    out = Path(str(resources.files("itr_engine").joinpath(LUT_FILE)))
    write_lut(out)
    print(f"wrote {out}")
