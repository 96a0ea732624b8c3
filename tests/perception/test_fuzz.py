"""Every perception backend on a few hundred frames of random content: always a Scene, never
an exception (a real photo of bricks on a grey board used to raise IndexError in blocks).

The frames are made from a seeded generator, so a failure names a seed that reproduces it:
``frame(seed)`` in this file gives the same pixels again.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import cv2
import numpy as np
import pytest

from itr_engine import Engine, Scene

from ..helpers import FC, SCENES, perception_backends

FRAMES = 400
PHOTOS = sorted(FC.glob("lego_*.jpg")) + sorted(SCENES.glob("*.jpg"))


@cache
def _photo(path: Path) -> np.ndarray:
    image = cv2.imread(str(path), cv2.IMREAD_COLOR)
    assert image is not None, path
    return image


def _size(rng: np.random.Generator) -> tuple[int, int]:
    return int(rng.integers(8, 321)), int(rng.integers(8, 241))


def _noise(rng: np.random.Generator) -> np.ndarray:
    w, h = _size(rng)
    return rng.integers(0, 256, (h, w, 3), dtype=np.uint8)


def _gradient(rng: np.random.Generator) -> np.ndarray:
    w, h = _size(rng)
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    a, b, c = rng.uniform(-2, 2, 3)
    out = np.stack([(a * xx + b * yy + c * 40 + k * 60) % 256 for k in range(3)], axis=-1)
    return out.astype(np.uint8)


def _flat(rng: np.random.Generator) -> np.ndarray:
    w, h = _size(rng)
    return np.full((h, w, 3), rng.integers(0, 256, 3), np.uint8)


def _shapes(rng: np.random.Generator) -> np.ndarray:
    """Rectangles and ellipses of random colours on a plain table, one colour or many."""
    w, h = _size(rng)
    image = np.full((h, w, 3), rng.integers(0, 256, 3), np.uint8)
    one_colour = rng.random() < 0.3
    colour = tuple(int(v) for v in rng.integers(0, 256, 3))
    for _ in range(int(rng.integers(1, 12))):
        if not one_colour:
            colour = tuple(int(v) for v in rng.integers(0, 256, 3))
        x, y = int(rng.integers(-10, w)), int(rng.integers(-10, h))
        if rng.random() < 0.5:
            cv2.rectangle(image, (x, y), (x + int(rng.integers(1, w)), y + int(rng.integers(1, h))), colour, -1)
        else:
            axes = (int(rng.integers(1, max(2, w // 2))), int(rng.integers(1, max(2, h // 2))))
            cv2.ellipse(image, (x, y), axes, float(rng.uniform(0, 180)), 0, 360, colour, -1)
    return image


def _specks(rng: np.random.Generator) -> np.ndarray:
    """Tiny dots and one-pixel lines: blobs far below any size limit."""
    w, h = _size(rng)
    image = np.full((h, w, 3), rng.integers(0, 256, 3), np.uint8)
    for _ in range(int(rng.integers(1, 40))):
        colour = tuple(int(v) for v in rng.integers(0, 256, 3))
        x, y = int(rng.integers(0, w)), int(rng.integers(0, h))
        if rng.random() < 0.5:
            image[y:y + int(rng.integers(1, 4)), x:x + int(rng.integers(1, 4))] = colour
        else:
            cv2.line(image, (x, y), (int(rng.integers(0, w)), int(rng.integers(0, h))), colour, 1)
    return image


def _photo_crop(rng: np.random.Generator) -> np.ndarray:
    """A crop of a bundled photo, rescaled (LEGO on wood and on a grey board, the thesis figures)."""
    image = _photo(PHOTOS[int(rng.integers(0, len(PHOTOS)))])
    h, w = image.shape[:2]
    cw, ch = int(rng.integers(8, w + 1)), int(rng.integers(8, h + 1))
    x, y = int(rng.integers(0, w - cw + 1)), int(rng.integers(0, h - ch + 1))
    crop = image[y:y + ch, x:x + cw]
    scale = float(rng.uniform(0.1, 1.5))
    size = (max(8, min(640, int(cw * scale))), max(8, min(480, int(ch * scale))))
    return cv2.resize(crop, size, interpolation=cv2.INTER_AREA if scale < 1 else cv2.INTER_LINEAR)


MAKERS = (_noise, _gradient, _flat, _shapes, _shapes, _specks, _photo_crop, _photo_crop)


def frame(seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return MAKERS[seed % len(MAKERS)](rng)


@pytest.fixture(scope="module")
def engine() -> Engine:
    return Engine.default()


@pytest.mark.parametrize("backend", perception_backends())
def test_random_frames_always_give_a_scene(engine: Engine, backend: str) -> None:
    failures = []
    for seed in range(FRAMES):
        image = frame(seed)
        try:
            scene = engine.perceive(image, backend=backend)
        except Exception as exc:  # collected, so one run reports every seed that fails
            failures.append(f"seed {seed} ({MAKERS[seed % len(MAKERS)].__name__}, {image.shape}): "
                            f"{type(exc).__name__}: {exc}")
            continue
        assert isinstance(scene, Scene)
        assert (scene.width, scene.height) == (image.shape[1], image.shape[0])
    assert not failures, "\n".join(failures)


def test_a_blob_of_one_colour_name_is_not_split() -> None:
    """The IndexError's own case: every pixel of a blob takes the same colour name."""
    from itr_engine.perception.splits import split_by_color

    names = np.zeros((20, 20), np.intp)
    comp = np.zeros((20, 20), bool)
    comp[5:15, 5:15] = True
    pieces = split_by_color(names, comp, 10)
    assert len(pieces) == 1 and (pieces[0] == comp).all()
