"""Feature Congestion clutter (Rosenholtz, Li & Nakano 2007), vectorised with OpenCV and numpy.

By default it reproduces ``visual-clutter`` 1.0.7 (``Vlc(path).getClutter_FC(p=1)``), the
reference implementation, including its quirks:

* its Lab conversion divides XYZ by 95.047/100/108.833 instead of 0.95047/1/1.08883, so
  nearly every value falls on the linear branch of the cube root;
* its Gaussian pyramid (pyrtools ``binom5``) carries a gain of sqrt(2) per pass, i.e. 2 per
  level; ``unit_gain=True`` gives the MATLAB-faithful pyramid whose levels keep the scale;
* the maps of coarser levels are brought back to full size by zero-insertion with a
  unit-sum kernel (a quarter of the value in the interior) before the maximum over scales.

Features, each over a 3-level pyramid: colour (the volume of the local L*a*b* covariance
ellipsoid, Gaussian window sigma 3), luminance contrast (local spread of a difference of
Gaussians), orientation (local covariance of cos/sin 2θ from oriented second-derivative
energy, window sigma 14). Maximum over scales, weighted sum over features (1/0.2088,
1/0.0660, 1/0.0269), mean over the image.
"""

from __future__ import annotations

import math
import threading
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np

from ..perception.colorspace import linear_table
from ..perception.image import as_bgr, load_frame

__all__ = ["FeatureCongestion", "feature_congestion"]

#: Pixels Feature Congestion is computed on at most (4 megapixels, about 2300x1700): a larger
#: image is first downsampled (area averaging) and the result says so ("downsampled").
MAX_PIXELS = 4_000_000

_REFLECT = cv2.BORDER_REFLECT_101
_ZERO = cv2.BORDER_CONSTANT
_BINOM5 = np.array([1, 4, 6, 4, 1], np.float64) / 16.0
_COLLAPSE = np.array([0.05, 0.25, 0.4, 0.25, 0.05])
WEIGHTS = {"color": 0.2088, "contrast": 0.0660, "orientation": 0.0269}


def gauss1d(half: int, sigma: float, center: float = 0.0) -> np.ndarray:
    t = np.arange(-half, half + 1, dtype=np.float64)
    k = np.exp(-((t - center) ** 2) / (2 * sigma**2))
    out: np.ndarray = k / k.sum()
    return out


_RGB_TO_XYZ = np.array([[0.412453, 0.357580, 0.180423], [0.212671, 0.715160, 0.072169],
                        [0.019334, 0.119193, 0.950227]])
_WHITE = np.array([95.047, 100.0, 108.833])  # the reference's scaling (a hundred times the usual)


#: sRGB 0-255 -> linear light as the reference computes it (in float32, the usual formula), in float64
_LINEAR = linear_table().astype(np.float64)
_LINEAR_LUT = _LINEAR.reshape(1, 256)


def _exact_lab(rgb: np.ndarray) -> list[np.ndarray]:
    """The reference's sRGB -> 'Lab' step by step (both branches of the cube root)."""
    lin = cv2.LUT(rgb, _LINEAR_LUT)
    xyz = cv2.transform(lin, _RGB_TO_XYZ / _WHITE[:, None])
    f = 7.787 * xyz + 16 / 116
    high = xyz >= 0.008856
    f[high] = np.cbrt(xyz[high])
    fx, fy, fz = cv2.split(f)
    return [116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)]


#: The brightest 8-bit value whose grey, and so (each of X, Y, Z growing with R, G and B) every
#: colour no channel of which is above it, stays on the cube root's linear branch.
LINEAR_UP_TO = 241
#: On the linear branch, L = 116 (7.787 Y + 16/116) - 16, a = 500 * 7.787 (X - Y), b = 200 * 7.787
#: (Y - Z): the constants cancel, and 'Lab' is one matrix times linear RGB.
_LINEAR_LAB = np.array([[0, 116 * 7.787, 0], [500 * 7.787, -500 * 7.787, 0], [0, 200 * 7.787, -200 * 7.787]]) \
    @ (_RGB_TO_XYZ / _WHITE[:, None])


def reference_lab(bgr: np.ndarray) -> list[np.ndarray]:
    """The reference's sRGB -> 'Lab' (with its XYZ scaling) of an 8-bit BGR image: the L, a, b
    planes in float64.

    8-bit input, so linearising is a table look-up; with the reference's white scaling nearly
    every pixel is on the cube root's linear branch, where the whole conversion is one matrix
    (applied plane by plane); the few brighter pixels are converted step by step."""
    lin = [cv2.LUT(channel, _LINEAR_LUT) for channel in cv2.split(bgr)]  # B, G, R planes, float64
    planes = []
    for row in _LINEAR_LAB[:, ::-1]:  # plane by plane: three planes of fresh memory instead of nine
        plane = cv2.addWeighted(lin[0], row[0], lin[1], row[1], 0.0)
        planes.append(cv2.scaleAdd(lin[2], row[2], plane, dst=plane))
    dim = cv2.inRange(bgr, (0, 0, 0), (LINEAR_UP_TO,) * 3)
    if cv2.countNonZero(dim) < dim.size:
        bright = np.nonzero(dim == 0)
        for plane, exact in zip(planes, _exact_lab(bgr[bright][None, :, ::-1].copy()), strict=True):
            plane[bright] = exact[0]
    return planes


def _sep(img: np.ndarray, kx: np.ndarray, ky: np.ndarray, border: int) -> np.ndarray:
    """Separable filtering in ``img``'s own precision (float64 for colour, float32 elsewhere)."""
    out: np.ndarray = cv2.sepFilter2D(img, -1, kx, ky, borderType=border)
    return out


class _Pooler:
    """Normalised Gaussian pooling (the reference's RRoverlapconv, applied in x then y):
    zero outside the image, rescaled by how much of the window overlaps it."""

    def __init__(self, kernel: np.ndarray) -> None:
        self.k = kernel
        self._norm: dict[tuple[Any, ...], tuple[np.ndarray, ...]] = {}

    def __call__(self, img: np.ndarray) -> np.ndarray:
        key = (*img.shape[:2], img.dtype.str)
        if key not in self._norm:  # the overlap is separable: rows scaled by row sums, columns by column sums
            h, w = img.shape[:2]  # (a kernel of sum 1 overlaps fully inside: only the edges change)
            self._norm[key] = (_edges(h, len(self.k) // 2), (1.0 / _overlap_1d(h, self.k)).astype(img.dtype),
                               _edges(w, len(self.k) // 2), (1.0 / _overlap_1d(w, self.k)).astype(img.dtype))
        rows, row_scale, cols, col_scale = self._norm[key]
        out = _sep(img, self.k, self.k, _ZERO)
        out[rows] *= row_scale[rows, None]
        out[:, cols] *= col_scale[cols]
        return out


def _edges(n: int, half: int) -> np.ndarray:
    """The indices of ``n`` samples within ``half`` of either end, each once."""
    return np.array(sorted({*range(min(half, n)), *range(max(n - half, 0), n)}), np.intp)


def pyramid(channel: np.ndarray, levels: int, *, unit_gain: bool = False) -> list[np.ndarray]:
    """pyrtools' Gaussian pyramid: binom5 (gain sqrt 2 per pass unless ``unit_gain``), reflect1 edges,
    every other sample from the first."""
    k = _BINOM5 * (1.0 if unit_gain else math.sqrt(2.0))
    out = [channel]
    for _ in range(1, levels):
        out.append(_sep(out[-1], k, k, _REFLECT)[::2, ::2].copy())
    return out


def _upsample(img: np.ndarray) -> np.ndarray:
    """pyrtools ``upConv`` with the collapse kernel, step 2: zero-insertion, then the unit-sum 5x5."""
    h, w = img.shape
    up = np.zeros((2 * h, 2 * w), img.dtype)
    up[::2, ::2] = img
    return _sep(up, _COLLAPSE, _COLLAPSE, _REFLECT)


def collapse(levels: list[np.ndarray]) -> np.ndarray:
    """Maximum over scales, each coarser level brought up to the finest's size."""
    out = levels[0].copy()
    for scale in range(1, len(levels)):
        here = levels[scale]
        for _ in range(scale):
            here = _upsample(here)
        h, w = min(out.shape[0], here.shape[0]), min(out.shape[1], here.shape[1])
        np.maximum(out[:h, :w], here[:h, :w], out=out[:h, :w])
    return out


def _color(ch: list[np.ndarray], pool: _Pooler) -> np.ndarray:
    """One level's colour clutter: the volume of the local L*a*b* covariance ellipsoid."""
    deltas = (0.0007**2, 0.1**2, 0.05**2)
    mean = [pool(x) for x in ch]
    cov = {}
    t = np.empty_like(ch[0])
    for i in range(3):
        for j in range(i, 3):
            c = pool(cv2.multiply(ch[i], ch[j], dst=t))
            c -= cv2.multiply(mean[i], mean[j], dst=t)
            if i == j:
                c += deltas[i]
            cov[i, j] = c
    del mean  # in place from here on: a process's first image pays for every fresh page it touches
    a, b, c, d, e, f = cov[0, 0], cov[1, 1], cov[2, 2], cov[0, 1], cov[0, 2], cov[1, 2]
    # det of [[a d e] [d b f] [e f c]] = a(bc - f^2) - d(dc - fe) + e(df - be)
    u = np.empty_like(t)
    det = cv2.multiply(a, cv2.subtract(cv2.multiply(b, c, dst=t), cv2.multiply(f, f, dst=u), dst=t))
    det -= cv2.multiply(d, cv2.subtract(cv2.multiply(d, c, dst=t), cv2.multiply(f, e, dst=u), dst=t), dst=t)
    det += cv2.multiply(e, cv2.subtract(cv2.multiply(d, f, dst=t), cv2.multiply(b, e, dst=u), dst=t), dst=t)
    np.maximum(det, 0.0, out=det)
    out: np.ndarray = cv2.pow(det, 1 / 6).astype(np.float32)  # sqrt(det) ** (1/3); collapsed in float32
    return out


def _contrast(level: np.ndarray, pool: _Pooler, sigma: float) -> np.ndarray:
    """One level's luminance contrast clutter: the local spread of a difference of Gaussians."""
    half = round(3 * sigma)
    inner, outer = gauss1d(half, 0.71 * sigma), gauss1d(half, 1.14 * sigma)
    c = np.abs(_sep(level, inner, inner, _REFLECT) - _sep(level, outer, outer, _REFLECT))
    m = pool(c)
    out: np.ndarray = np.sqrt(np.abs(pool(c * c) - m * m)).astype(np.float32)  # collapsed in float32
    return out


def orientation_filters(sigma: float) -> list[list[tuple[float, np.ndarray, np.ndarray]]]:
    """Second-derivative filters across 0, 90, 45 and 135 degrees (-G(-s) + 2 G(0) - G(+s)), each as
    separable terms ``(weight, kx, ky)``.

    Each G is an isotropic Gaussian shifted by s along the angle; its samples are
    G(y - cy) G(x - cx), so it is the outer product of two 1-D Gaussians, each normalised,
    exactly as the 2-D kernel normalised by its sum (the reference rotates sampled kernels
    with bicubic interpolation; for a Gaussian this wide, sigma 2 px, sampling it rotated is
    the same to well under 0.1 %). Along an axis the three terms share a factor, so one
    separable pass does it; on a diagonal it takes three."""
    half = round(3 * sigma)
    out = []
    for angle in (0.0, 90.0, 45.0, -45.0):
        a = math.radians(angle)
        terms = []
        for weight, d in ((-1.0, sigma), (2.0, 0.0), (-1.0, -sigma)):
            cy, cx = d * math.cos(a), d * math.sin(a)
            terms.append((weight, gauss1d(half, sigma, cx), gauss1d(half, sigma, cy)))
        if angle == 0.0:  # cx = 0 in every term: one pass, x smoothing and the y second derivative
            terms = [(1.0, terms[1][1], np.sum([w * ky for w, _, ky in terms], axis=0))]
        elif angle == 90.0:  # cy ~ 0 in every term
            terms = [(1.0, np.sum([w * kx for w, kx, _ in terms], axis=0), terms[1][2])]
        out.append(terms)
    return out


def _oriented(level: np.ndarray, terms: list[tuple[float, np.ndarray, np.ndarray]]) -> np.ndarray:
    weight, kx, ky = terms[0]
    out = _sep(level, kx, ky, _REFLECT)
    if weight != 1.0:
        out *= np.float32(weight)
    for weight, kx, ky in terms[1:]:
        out += np.float32(weight) * _sep(level, kx, ky, _REFLECT)
    return out


_ONE = np.array([1.0])


def _overlap_1d(n: int, k: np.ndarray) -> np.ndarray:
    """How much of kernel ``k`` overlaps each of ``n`` samples (its sum in the interior)."""
    half = len(k) // 2
    out: np.ndarray = np.convolve(np.ones(n), k, mode="full")[half:half + n]
    return out


def _expand_pool_reduce_x(img: np.ndarray, k: np.ndarray) -> np.ndarray:
    """The x half of the reference's ``reduce(RRoverlapconvexpand(x, k), k)``, as it computes it:
    double by zero-insertion with a normalised filter of gain 2, then filter with reflection and
    take every other sample (used as it stands only near the left and right edges)."""
    h, w = img.shape
    k2 = k * 2
    tmp = np.zeros((h, 2 * w), img.dtype)
    tmp[:, ::2] = img
    tmp = _sep(tmp, k2, _ONE, _ZERO) * (float(k2.sum()) / _overlap_1d(2 * w, k2))[None, :].astype(img.dtype)
    out: np.ndarray = _sep(tmp, k, _ONE, _REFLECT)[:, ::2]
    return out


def _polyphase(k: np.ndarray) -> np.ndarray:
    """Zero-insertion, the gain-2 filter, the filter and every other sample, away from the edges:
    one filter on the original samples, the even taps of ``k * 2k``."""
    out: np.ndarray = np.convolve(k, 2 * k)[::2].copy()
    return out


#: Samples at each edge where the overlap normalisation and the reflection reach (the rest is
#: the polyphase filter), and the strip the reference's own steps are run on to get them.
_EDGE, _STRIP = 6, 16


def _expand_pool_reduce(img: np.ndarray, k: np.ndarray) -> np.ndarray:
    """The reference's ``reduce(RRoverlapconvexpand(x, k), k)`` (x, then y), to float rounding.

    Inside the image it is one polyphase filter at the original size; within ``_EDGE`` samples of
    an edge, where the normalisation and the reflection change it, the reference's own steps
    (doubling the size) are run on a strip of ``_STRIP`` samples and copied in."""
    g = _polyphase(k)
    rows = _sep(img, g, _ONE, _REFLECT)
    rows[:, :_EDGE] = _expand_pool_reduce_x(img[:, :_STRIP], k)[:, :_EDGE]
    rows[:, -_EDGE:] = _expand_pool_reduce_x(img[:, -_STRIP:], k)[:, -_EDGE:]
    out = _sep(rows, _ONE, g, _REFLECT)
    out[:_EDGE] = _expand_pool_reduce_x(np.ascontiguousarray(rows[:_STRIP].T), k).T[:_EDGE]
    out[-_EDGE:] = _expand_pool_reduce_x(np.ascontiguousarray(rows[-_STRIP:].T), k).T[-_EDGE:]
    return out


def _orientation(level: np.ndarray) -> np.ndarray:
    """One level's orientation clutter: the local covariance of (cos 2θ, sin 2θ) of oriented energy."""
    filters = orientation_filters(16 / 14 * 1.75)
    pool_k = gauss1d(round(2 * 1.75), 1.75)
    big = _Pooler(gauss1d(round(8 * 3.5), 4 * 3.5))
    noise = 0.001
    level32 = level.astype(np.float32)
    energy = [_expand_pool_reduce(_oriented(level32, f) ** 2, pool_k) for f in filters]
    total = energy[0] + energy[1] + energy[2] + energy[3] + 1.0
    c = (energy[0] - energy[1]) / total
    s = (energy[3] - energy[2]) / total
    mc, ms = big(c), big(s)
    c00 = big(c * c) - mc * mc + noise
    c11 = big(s * s) - ms * ms + noise
    c01 = big(c * s) - mc * ms
    out: np.ndarray = np.maximum(c00 * c11 - c01 * c01, 0.0) ** 0.25
    return out


def _shared(work: list[tuple[Callable[..., np.ndarray], tuple[Any, ...]]]) -> list[np.ndarray]:
    """Each ``fn(*args)`` of ``work``, taken in order by this thread and one more (OpenCV's filters
    and numpy's loops release the GIL, and are most of the time); on this thread alone when OpenCV
    is told to use one (``itr clutter DIR``'s processes). An error is raised here, the first one."""
    results: list[Any] = [None] * len(work)
    if cv2.getNumThreads() <= 1:
        return [fn(*args) for fn, args in work]
    queue = iter(enumerate(work))
    lock = threading.Lock()
    failed: list[BaseException] = []

    def run() -> None:
        while not failed:
            with lock:
                item = next(queue, None)
            if item is None:
                return
            i, (fn, args) = item
            try:
                results[i] = fn(*args)
            except BaseException as exc:  # raised again on the calling thread, below
                failed.append(exc)

    helper = threading.Thread(target=run, name="itr-congestion", daemon=True)
    helper.start()
    run()
    helper.join()
    if failed:
        raise failed[0]
    return results


@dataclass
class FeatureCongestion:
    """The ``feature_congestion`` metric plug-in: ``measure(scene, image) -> dict``."""

    levels: int = 3
    contrast_sigma: float = 1.0
    pool_sigma: float = 3.0
    unit_gain: bool = False  # True: MATLAB-faithful pyramid (no gain of 2 per level)

    name = "feature_congestion"
    needs_image = True

    def _maps(self, image_bgr: np.ndarray) -> dict[str, np.ndarray]:
        """The collapsed colour, contrast and orientation maps (float32)."""
        bgr = as_bgr(image_bgr)
        lab = reference_lab(bgr)
        lab_pyr = [pyramid(plane, self.levels, unit_gain=self.unit_gain) for plane in lab]
        pool = _Pooler(gauss1d(round(2 * self.pool_sigma), self.pool_sigma))
        # each feature's levels are independent until the maximum over scales: nine pieces of work,
        # the largest first, shared by two threads
        work: list[tuple[Callable[..., np.ndarray], tuple[Any, ...]]] = []
        for lv in range(self.levels):
            work += [(_orientation, (lab_pyr[0][lv],)), (_color, ([lab_pyr[c][lv] for c in range(3)], pool)),
                     (_contrast, (lab_pyr[0][lv], pool, self.contrast_sigma))]
        done = _shared(work)
        orientation, color, contrast = (collapse(done[f::3]) for f in range(3))
        return {"color": color, "contrast": contrast, "orientation": orientation}

    def maps(self, image_bgr: np.ndarray) -> dict[str, np.ndarray]:
        """The collapsed colour, contrast and orientation maps, and their weighted sum (``combined``),
        in float64."""
        m = {name: plane.astype(np.float64) for name, plane in self._maps(image_bgr).items()}
        m["combined"] = sum((m[name] / WEIGHTS[name] for name in WEIGHTS), np.zeros_like(m["color"]))
        return m

    def measure(self, scene: Any, image: Any) -> dict[str, Any]:
        picture = load_frame(image)
        h, w = picture.shape[:2]
        note: dict[str, Any] = {}
        if h * w > MAX_PIXELS:  # float64 maps of a 7000x7000 image would take gigabytes
            k = math.sqrt(MAX_PIXELS / (h * w))
            size = (max(8, int(w * k)), max(8, int(h * k)))
            picture = cv2.resize(picture, size, interpolation=cv2.INTER_AREA)
            note = {"downsampled": {"from": [w, h], "to": list(size)}}
        # the mean of the weighted sum is the weighted sum of the means (no combined map needed)
        means = {name: float(m.mean(dtype=np.float64)) / WEIGHTS[name] for name, m in self._maps(picture).items()}
        return {**note, "feature_congestion": means["color"] + means["contrast"] + means["orientation"],
                "color": means["color"], "contrast": means["contrast"], "orientation": means["orientation"],
                "pyramid": "unit gain (MATLAB)" if self.unit_gain else "gain 2 per level (visual-clutter 1.0.7)"}


def feature_congestion(image: Any, **options: Any) -> float:
    """The Feature Congestion value of an image (path, array, ...)."""
    return float(FeatureCongestion(**options).measure(None, image)["feature_congestion"])
