"""Feature Congestion agrees with visual-clutter 1.0.7 and survives any image."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest

from itr_engine import ImageError
from itr_engine.metrics.congestion import FeatureCongestion, feature_congestion

FC = Path(__file__).resolve().parent.parent / "data" / "fc_reference"
VALUES = json.loads((FC / "values.json").read_text())["images"]


@pytest.mark.parametrize("name", sorted(VALUES))
def test_within_half_a_percent_of_the_reference(name: str) -> None:
    ref = VALUES[name]["feature_congestion"]
    ours = feature_congestion(FC / name)
    assert abs(ours - ref) <= 0.005 * ref, (ours, ref)


def test_lab_in_one_matrix_is_the_step_by_step_conversion() -> None:
    """The linear-branch shortcut, and the bright pixels done the long way, equal the reference's steps."""
    from itr_engine.metrics.congestion import LINEAR_UP_TO, _exact_lab, reference_lab

    rng = np.random.default_rng(3)
    bgr = rng.integers(0, 256, (64, 80, 3)).astype(np.uint8)
    bgr[:8] = 255
    for ours, steps in zip(reference_lab(bgr), _exact_lab(bgr[:, :, ::-1].copy()), strict=True):
        np.testing.assert_allclose(ours, steps, rtol=0, atol=1e-12)
    # the bound holds and is tight: its grey is on the linear branch in X, Y and Z, the next grey is not
    from itr_engine.metrics.congestion import _LINEAR, _RGB_TO_XYZ, _WHITE

    def xyz(value: int) -> np.ndarray:
        return np.asarray(_RGB_TO_XYZ @ np.full(3, _LINEAR[value]) / _WHITE)

    assert (xyz(LINEAR_UP_TO) < 0.008856).all()
    assert (xyz(LINEAR_UP_TO + 1) >= 0.008856).any()


@pytest.mark.parametrize("shape", [(480, 640), (7, 9), (1, 1), (17, 33), (100, 5)])
def test_polyphase_expand_pool_reduce_is_the_reference_steps(shape: tuple[int, int]) -> None:
    from itr_engine.metrics.congestion import _expand_pool_reduce, _expand_pool_reduce_x, gauss1d

    k = gauss1d(4, 1.75)
    img = (np.random.default_rng(4).random(shape) ** 3).astype(np.float32)
    steps = _expand_pool_reduce_x(np.ascontiguousarray(_expand_pool_reduce_x(img, k).T), k).T
    np.testing.assert_allclose(_expand_pool_reduce(img, k), steps, rtol=0, atol=1e-6)


@pytest.mark.parametrize("shape", [(480, 640), (7, 9), (1, 1), (30, 13)])
def test_pooling_rescales_only_where_the_window_leaves_the_image(shape: tuple[int, int]) -> None:
    from itr_engine.metrics.congestion import _overlap_1d, _Pooler, _sep, gauss1d

    k = gauss1d(6, 3.0)
    img = np.random.default_rng(5).random(shape)
    whole = _sep(img, k, k, cv2.BORDER_CONSTANT) / np.outer(_overlap_1d(shape[0], k), _overlap_1d(shape[1], k))
    np.testing.assert_allclose(_Pooler(k)(img), whole, rtol=1e-13, atol=0)


def test_unit_gain_pyramid_is_an_option_and_differs() -> None:
    path = FC / "640x480_shapes40.png"
    default = FeatureCongestion().measure(None, path)
    matlab = FeatureCongestion(unit_gain=True).measure(None, path)
    assert matlab["pyramid"].startswith("unit gain")
    assert matlab["feature_congestion"] != pytest.approx(default["feature_congestion"], rel=1e-3)


@pytest.mark.parametrize("kind", ["blank", "tiny", "grey", "rgba", "16bit"])
def test_finite_on_awkward_images(kind: str) -> None:
    rng = np.random.default_rng(1)
    images = {
        "blank": np.full((480, 640, 3), 255, np.uint8),
        "tiny": rng.integers(0, 256, (8, 8, 3)).astype(np.uint8),
        "grey": rng.integers(0, 256, (120, 160)).astype(np.uint8),
        "rgba": rng.integers(0, 256, (120, 160, 4)).astype(np.uint8),
        "16bit": rng.integers(0, 65536, (120, 160, 3)).astype(np.uint16),
    }
    result = FeatureCongestion().measure(None, images[kind])
    for key in ("feature_congestion", "color", "contrast", "orientation"):
        assert np.isfinite(result[key]) and result[key] >= 0, (key, result)


def test_finite_on_a_large_image() -> None:
    img = np.full((3000, 4000, 3), 200, np.uint8)
    cv2.rectangle(img, (500, 500), (1500, 1200), (30, 40, 200), -1)
    cv2.circle(img, (3000, 2000), 600, (200, 120, 30), -1)
    value = FeatureCongestion().measure(None, img)["feature_congestion"]
    assert np.isfinite(value) and value > 1.0


def test_unreadable_file_is_a_clear_error(tmp_path: Path) -> None:
    bad = tmp_path / "x.jpg"
    bad.write_bytes(b"\xff\xd8\xff garbage")
    with pytest.raises(ImageError, match=r"x\.jpg"):
        feature_congestion(bad)


def test_the_maps_add_up_to_the_value() -> None:
    """``maps()`` (float64, with the weighted sum) and ``measure()`` (the sum of the means) agree."""
    image = cv2.imread(str(FC / "640x480_shapes40.png"))
    metric = FeatureCongestion()
    maps = metric.maps(image)
    assert set(maps) == {"color", "contrast", "orientation", "combined"}
    value = metric.measure(None, image)["feature_congestion"]
    assert float(maps["combined"].mean()) == pytest.approx(value, rel=1e-9)
