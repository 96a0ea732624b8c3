"""sensor_msgs/Image fields to a BGR array (no ROS needed): every encoding the node takes, any
row padding, and each bad field named."""

from __future__ import annotations

import numpy as np
import pytest

from itr_engine import ImageError
from itr_engine.ros.frames import MAX_PIXELS, to_bgr

BGR = np.random.default_rng(24).integers(0, 256, (5, 7, 3), dtype=np.uint8)


def _padded(rows: np.ndarray, pad: int) -> tuple[int, bytes]:
    flat = rows.reshape(rows.shape[0], -1)
    step = flat.shape[1] + pad
    return step, np.hstack([flat, np.full((flat.shape[0], pad), 255, np.uint8)]).tobytes()


@pytest.mark.parametrize("pad", [0, 3, 64])
def test_every_encoding_gives_the_same_bgr_pixels_whatever_the_padding(pad: int) -> None:
    gray = BGR[:, :, 1]
    alpha = np.full((5, 7, 1), 77, np.uint8)
    sources = {"bgr8": BGR, "rgb8": BGR[:, :, ::-1], "bgra8": np.concatenate([BGR, alpha], 2),
               "rgba8": np.concatenate([BGR[:, :, ::-1], alpha], 2)}
    for encoding, pixels in sources.items():
        step, data = _padded(np.ascontiguousarray(pixels), pad)
        assert np.array_equal(to_bgr(7, 5, encoding, step, data), BGR), encoding
    step, data = _padded(gray, pad)
    out = to_bgr(7, 5, "mono8", step, data)
    assert out.shape == (5, 7, 3) and all(np.array_equal(out[:, :, c], gray) for c in range(3))


@pytest.mark.parametrize(("fields", "words"), [
    ((7, 5, "yuv422", 14, bytes(70)), "encoding 'yuv422' is not supported"),
    ((7, 5, "bgr8", 20, bytes(100)), "step 20 is smaller than a row of 7 bgr8 pixels (21 bytes)"),
    ((0, 0, "bgr8", 0, b""), "got 0x0"),
    ((10_000, 10_000, "mono8", 10_000, b""), "got 10000x10000"),
    ((4097, 4096, "mono8", 4097, b""), f"at most {MAX_PIXELS} pixels"),
    ((7, 5, "bgr8", 21, bytes(104)), "data has 104 bytes; step 21 x height 5 is 105"),
])
def test_a_bad_frame_is_an_image_error_naming_the_field(fields: tuple[object, ...], words: str) -> None:
    with pytest.raises(ImageError, match=words.replace("(", r"\(").replace(")", r"\)")):
        to_bgr(*fields)  # type: ignore[arg-type]
