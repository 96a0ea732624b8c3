"""Which light lit a scene: lights along the Planckian locus, weighed by how well each makes the
scene's objects look like colours that have names.

A photo's colours are its objects' colours times the light's (von Kries, in linear RGB), and a
camera's own white balance leaves part of a warm or cool cast. A single colour cannot tell a
white brick under a bulb from a tan one in daylight; a scene can: under the right light every
object looks like a colour with a name (a prototype of ``data/palette.yaml``, or a neutral), under
a wrong one most of them do not. So each light of a grid along the locus (blackbodies from
``lights.kelvin``, evenly in mired, daylight among them) is weighed by

* a prior: daylight itself has ``lights.daylight_share`` (most photos are white-balanced for
  their light), the others share the rest by how far they are from it (``lights.spread_mired``);
* the image's brightest pixels: how well the light's colour explains their cast
  (``illuminant_spread``; max-RGB, weak evidence only: the brightest pixels of a table of
  blocks are as often a yellow or pink block as something white);
* the objects: each object's colour with the light divided out is at some distance (CIE ΔE,
  lightness weighed as in naming) from the nearest named colour; the distances, each capped at
  ``lights.fit_cap`` so that one odd object (a false detection, a colour no one names) cannot
  decide alone, add up as a Gaussian misfit of width ``lights.fit_sigma``.

Gray-world is not among the cues: a wooden table is not grey.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from .colorspace import linear_to_srgb, srgb_to_linear, to_lab

__all__ = ["DAYLIGHT_K", "Lights", "planckian_gains"]

#: The locus point taken as daylight (the correlated colour temperature of D65): gains 1, 1, 1.
DAYLIGHT_K = 6504.0
_XYZ_TO_LINEAR = np.array([[3.2406, -1.5372, -0.4986], [-0.9689, 1.8758, 0.0415], [0.0557, -0.2040, 1.0570]])


def _planckian_xy(kelvin: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """CIE 1931 xy of blackbodies (Kim et al.'s cubic approximation of the locus, 1667-25000 K)."""
    t = np.clip(np.asarray(kelvin, np.float64), 1667.0, 25000.0)
    x = np.where(t <= 4000, -0.2661239e9 / t**3 - 0.2343589e6 / t**2 + 0.8776956e3 / t + 0.179910,
                 -3.0258469e9 / t**3 + 2.1070379e6 / t**2 + 0.2226347e3 / t + 0.240390)
    y = np.where(t <= 2222, -1.1063814 * x**3 - 1.34811020 * x**2 + 2.18555832 * x - 0.20219683,
                 np.where(t <= 4000, -0.9549476 * x**3 - 1.37418593 * x**2 + 2.09137015 * x - 0.16748867,
                          3.0817580 * x**3 - 5.87338670 * x**2 + 3.75112997 * x - 0.37001483))
    return x, y


def planckian_gains(kelvin: Any) -> np.ndarray:
    """Linear-sRGB gains of blackbody light at ``kelvin`` relative to daylight's (6504 K), the
    largest channel 1: shape ``(n, 3)`` for ``n`` temperatures (2700 K: about 1, 0.44, 0.10)."""
    def rgb(k: np.ndarray) -> np.ndarray:
        x, y = _planckian_xy(k)
        xyz = np.stack([x / y, np.ones_like(x), (1 - x - y) / y], axis=-1)
        out: np.ndarray = xyz @ _XYZ_TO_LINEAR.T
        return out

    gains = rgb(np.atleast_1d(np.asarray(kelvin, np.float64))) / rgb(np.array([DAYLIGHT_K]))
    out: np.ndarray = gains / gains.max(axis=1, keepdims=True)
    return out


@dataclass(frozen=True)
class Lights:
    """The lights a scene may have been taken under, and how each is weighed (``data/palette.yaml``)."""

    kelvin: np.ndarray  # (n,), daylight among them
    gains: np.ndarray  # (n, 3) linear-sRGB gains
    spread_mired: float = 100.0
    daylight_share: float = 0.5  # prior: most photos are white-balanced for the light they were taken in
    cast_spread: float = 1.0  # natural-log gains: how far the brightest pixels' cast may be from a light's
    fit_sigma: float = 5.0
    fit_cap: float = 15.0
    white_level: float = 1.0  # linear: the scene's brightest pixels are taken to be (at least) this light ...
    most_exposure: float = 1.0  # ... brightening a dim photo at most this many times (1: never)

    @classmethod
    def from_config(cls, raw: dict[str, Any], cast_spread: float) -> Lights:
        low, high = (float(k) for k in raw["kelvin"])
        mired = np.linspace(1e6 / high, 1e6 / low, int(raw["steps"]))
        mired[np.argmin(np.abs(mired - 1e6 / DAYLIGHT_K))] = 1e6 / DAYLIGHT_K  # daylight exactly
        kelvin = 1e6 / mired
        exposure = raw.get("exposure", {})
        return cls(kelvin, planckian_gains(kelvin), float(raw["spread_mired"]), float(raw["daylight_share"]),
                   cast_spread, float(raw["fit_sigma"]), float(raw["fit_cap"]), float(exposure.get("white", 1.0)),
                   float(exposure.get("most", 1.0)))

    def exposure(self, brightest_rgb01: Any) -> float:
        """How many times brighter the scene is seen than the photo shows it: a dim photo (its
        brightest pixels, sRGB 0-1, below :attr:`white_level` in linear light) is brightened
        until they reach it, at most :attr:`most_exposure` times. Lightness is anchored to the
        brightest region of a scene, which looks white or nearly (Gilchrist's anchoring rule),
        so an under-exposed photo's white does not read grey, nor its yellow brown."""
        top = float(np.max(srgb_to_linear(np.asarray(brightest_rgb01, np.float64))))
        return float(np.clip(self.white_level / max(top, 1e-4), 1.0, self.most_exposure))

    @property
    def daylight(self) -> int:
        """The index of daylight among the lights."""
        return int(np.argmin(np.abs(self.kelvin - DAYLIGHT_K)))

    def weights(self, misfit: Callable[[np.ndarray], np.ndarray], brightest_rgb01: Any,
                samples_rgb01: Any = ()) -> np.ndarray:
        """How likely each light is (summing to 1), from the prior, the brightest pixels' colour
        (sRGB 0-1, e.g. a high percentile per channel) and the objects' colours (sRGB 0-1, (k, 3));
        ``misfit`` says how far L*a*b* rows are from a named colour (the palette's)."""
        mired, day = 1e6 / self.kelvin, 1e6 / DAYLIGHT_K
        logp = -0.5 * ((mired - day) / self.spread_mired) ** 2  # the other lights share what daylight leaves
        logp += np.log(1 - self.daylight_share) - np.log(np.exp(logp).sum() - 1.0)
        logp[self.daylight] = np.log(self.daylight_share)
        lin = np.maximum(srgb_to_linear(np.asarray(brightest_rgb01, np.float64)), 1e-4)
        cast = np.log(lin / lin.max())
        logp -= (np.linalg.norm(np.log(self.gains) - cast, axis=1) / self.cast_spread) ** 2
        samples = np.asarray(samples_rgb01, np.float32).reshape(-1, 3)
        if len(samples):
            seen = linear_to_srgb(srgb_to_linear(samples)[None, :, :] / self.gains[:, None, :].astype(np.float32))
            far = np.minimum(misfit(to_lab(seen).reshape(-1, 3)), self.fit_cap).reshape(len(self.gains), -1)
            logp -= (far**2).sum(axis=1) / (2 * self.fit_sigma**2)
        w = np.exp(logp - logp.max())
        out: np.ndarray = w / w.sum()
        return out
