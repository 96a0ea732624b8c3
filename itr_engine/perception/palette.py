"""Naming colours: the palette of ``data/palette.yaml`` in CIE L*a*b*, and vectorised lookup."""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from functools import cached_property, lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, cast

import numpy as np

from ..yaml12 import load_yaml12
from .colorspace import linear_to_srgb, srgb_to_linear, to_lab
from .lights import Lights

__all__ = ["LUT_FILE", "Palette", "palette", "write_lut"]

_FAR = 1e4  # squared distance: a prototype out of a colour's hue gate


@dataclass(frozen=True)
class Palette:
    names: tuple[str, ...]
    labs: np.ndarray  # (k, 3) prototypes in L*a*b*
    owner: np.ndarray  # (k,) index into names for each prototype
    lightness_weight: float
    neutral_chroma: float
    white_l: float
    black_l: float

    def _chromatic(self, lab: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Squared distances (CIE94: lightness weighed by :attr:`lightness_weight`, chroma and hue
        by :attr:`chroma_k` and :attr:`hue_k`) of each L*a*b* row to each chromatic prototype,
        shape (n, k), and those prototypes' indices into ``names``."""
        keep = np.isin(self.owner, [i for i, n in enumerate(self.names) if n not in ("white", "grey", "black")])
        protos = self.labs[keep]
        # CIE94, the prototype the reference: a difference of chroma counts less the more
        # chromatic the prototype is, one of hue a little less; so a dark or greyish colour is
        # named by its hue, not by the prototypes that lie nearest the neutral axis (the dark
        # browns took every dark, weakly coloured blue and green)
        d = lab[:, None, :] - protos[None, :, :]
        c_proto = np.hypot(protos[:, 1], protos[:, 2])[None, :]
        dc = np.hypot(lab[:, 1], lab[:, 2])[:, None] - c_proto
        dh2 = np.maximum(d[:, :, 1] ** 2 + d[:, :, 2] ** 2 - dc ** 2, 0.0)
        out = ((d[:, :, 0] * self.lightness_weight) ** 2 + (dc / (1.0 + self.chroma_k * c_proto)) ** 2
               + dh2 / (1.0 + self.hue_k * c_proto) ** 2)
        # a name needs its hue: a prototype more than hue_gate degrees of hue away cannot name a
        # colour (the near-neutral reddish brown took bluish blacks and navies, hue 250-295)
        cos = (lab[:, None, 1] * protos[None, :, 1] + lab[:, None, 2] * protos[None, :, 2]) / np.maximum(
            np.hypot(lab[:, 1], lab[:, 2])[:, None] * c_proto, 1e-6)
        out = np.where(cos < math.cos(math.radians(self.hue_gate)), out + _FAR, out)
        return out.astype(np.float32), self.owner[keep]

    def name_lab(self, lab: np.ndarray) -> np.ndarray:
        """Index into ``names`` for each L*a*b* row of ``lab`` (shape (n, 3))."""
        lab = lab.reshape(-1, 3)
        d, owners = self._chromatic(lab)
        out = owners[np.argmin(d, axis=1)]
        chroma = np.hypot(lab[:, 1], lab[:, 2])
        light = lab[:, 0]
        # dark colours have less chroma to show: the bar falls with lightness below L* 50, to half
        bar = np.clip(light / 50.0, 0.5, 1.0)
        neutral = chroma < self.neutral_chroma * bar
        # below L* dark_axis the neutral axis is a prototype too (its distance the chroma, scaled
        # as the bar is): a dark colour nearer it than any prototype of its hue is black or grey
        neutral |= (light < self.dark_axis) & (chroma / bar < np.sqrt(d.min(axis=1)))
        grey = np.where(light >= self.white_l, self.names.index("white"),
                        np.where(light < self.black_l, self.names.index("black"), self.names.index("grey")))
        return np.where(neutral, grey, out)

    digest: str = ""  # of the palette file this palette was read from
    lights: Lights | None = None  # the lights a scene may be under (None: daylight only)
    least_alternative: float = 0.1
    chroma_k: float = 0.0  # CIE94 (palette.yaml difference): a chroma difference counts 1 / (1 + chroma_k * C) ...
    hue_k: float = 0.0  # ... and a hue difference 1 / (1 + hue_k * C), C the prototype's chroma
    hue_gate: float = 180.0  # degrees: a prototype further than this in hue names no colour (180: any)
    dark_axis: float = 0.0  # L*: below it the neutral axis competes with the prototypes (0: never)

    def misfit(self, lab: np.ndarray) -> np.ndarray:
        """How far each L*a*b* row of ``lab`` is from having a name: the distance to the nearest
        chromatic prototype (lightness weighed as in naming) or to the neutral axis (its chroma)."""
        lab = lab.reshape(-1, 3)
        out: np.ndarray = np.minimum(np.sqrt(self._chromatic(lab)[0].min(axis=1)), np.hypot(lab[:, 1], lab[:, 2]))
        return out

    def exposure(self, brightest_rgb01: np.ndarray) -> float:
        """How much to brighten a dim photo's colours before naming them (see :meth:`.Lights.exposure`)."""
        return self.lights.exposure(brightest_rgb01) if self.lights else 1.0

    def light_weights(self, brightest_rgb01: np.ndarray, samples_rgb01: np.ndarray) -> np.ndarray:
        """How likely each of :attr:`lights` lit the scene (see :mod:`.lights`); daylight alone: [1]."""
        return self.lights.weights(self.misfit, brightest_rgb01, samples_rgb01) if self.lights else np.ones(1)

    def reading(self, rgb01: np.ndarray, weights: np.ndarray) -> tuple[str, dict[str, float]]:
        """The likeliest name of one sRGB colour (0-1) over the lights, weighted by ``weights``
        (from :meth:`light_weights`), and the names it may have (those below
        :attr:`least_alternative` left out; one name: no doubt)."""
        gains = self.lights.gains if self.lights else np.ones((1, 3))
        seen = linear_to_srgb(srgb_to_linear(np.asarray(rgb01, np.float32)) / gains.astype(np.float32))
        out: dict[str, float] = {}
        for index, w in zip(self.name_lab(to_lab(seen)), weights, strict=True):  # one name per light
            out[self.names[int(index)]] = out.get(self.names[int(index)], 0.0) + float(w)
        ranked = sorted(out.items(), key=lambda kv: -kv[1])
        # rounded down, so that they never sum to more than 1
        maybe = {n: math.floor(p * 1000) / 1000 for n, p in ranked if p >= self.least_alternative}
        return ranked[0][0], maybe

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
    lights = Lights.from_config(raw["lights"], float(raw["illuminant_spread"]))
    return Palette(names, labs.astype(np.float32), np.array(owner), float(raw["lightness_weight"]),
                   float(raw["neutral_chroma"]), float(raw["neutral"]["white"]), float(raw["neutral"]["black"]),
                   hashlib.sha256(raw_bytes).hexdigest(), lights, float(raw["least_alternative"]),
                   float(raw["difference"]["chroma"]), float(raw["difference"]["hue"]),
                   float(raw.get("hue_gate", 180.0)), float(raw.get("dark_axis", 0.0)))


def write_lut(path: str | Path) -> None:
    """Write the colour-name table of the packaged palette to ``path`` (an .npz)."""
    p = palette()
    np.savez_compressed(path, lut=p.compute_lut(), digest=np.frombuffer(p.digest.encode(), np.uint8))


if __name__ == "__main__":
    out = Path(str(resources.files("itr_engine").joinpath(LUT_FILE)))
    write_lut(out)
    print(f"wrote {out}")
