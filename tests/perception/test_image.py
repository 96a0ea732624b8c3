"""Bad images: each a clear ImageError or a correct result, never a traceback or a memory blow-up."""

from __future__ import annotations

import io
import struct
import tracemalloc
import zlib
from contextlib import redirect_stderr
from pathlib import Path

import cv2
import numpy as np
import pytest

from itr_engine import Engine, ImageError
from itr_engine.cli.main import main
from itr_engine.perception import load_frame, load_image
from itr_engine.perception.generate import GeneratedScene, generate_scene

from ..helpers import run


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def huge_png(path: Path, side: int = 20000, *, depth: int = 1, color_type: int = 0) -> Path:
    """A valid PNG of side x side pixels (a few hundred KB; 1.2 GB once decoded as BGR); a
    1-bit grey one unless ``depth``/``color_type`` say otherwise (16, 6: 16-bit RGBA)."""
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[color_type]
    row = b"\x00" + b"\x00" * ((side * channels * depth + 7) // 8)
    comp = zlib.compressobj(9)
    body = b"".join(comp.compress(row) for _ in range(side)) + comp.flush()
    ihdr = struct.pack(">IIBBBBB", side, side, depth, color_type, 0, 0, 0)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", ihdr) + _chunk(b"IDAT", body) + _chunk(b"IEND", b""))
    return path


@pytest.fixture(scope="module")
def scene() -> GeneratedScene:
    return generate_scene(3)


def test_zero_byte_file(tmp_path: Path) -> None:
    p = tmp_path / "empty.png"
    p.write_bytes(b"")
    with pytest.raises(ImageError, match=r"empty\.png: the file is empty \(0 bytes\)"):
        load_image(p)


def test_truncated_png(tmp_path: Path, scene: GeneratedScene) -> None:
    _, data = cv2.imencode(".png", scene.image)
    p = tmp_path / "cut.png"
    p.write_bytes(data.tobytes()[: len(data) // 2])
    with pytest.raises(ImageError, match=r"cut\.png: the PNG data cannot be decoded"):
        load_image(p)


def test_truncated_jpeg_header(tmp_path: Path) -> None:
    p = tmp_path / "cut.jpg"
    p.write_bytes(b"\xff\xd8\xff\xe0\x00\x10JFIF")
    with pytest.raises(ImageError, match="JPEG file without a frame header"):
        load_image(p)


def test_text_named_png(tmp_path: Path) -> None:
    p = tmp_path / "notes.png"
    p.write_text("hello, I am not a picture\n")
    with pytest.raises(ImageError, match=r"notes\.png: not an image this tool reads"):
        load_image(p)


def test_missing_file_and_directory(tmp_path: Path) -> None:
    with pytest.raises(ImageError, match="cannot read"):
        load_image(tmp_path / "nope.png")
    with pytest.raises(ImageError, match="is a directory"):
        load_image(tmp_path)


def test_one_pixel_image(tmp_path: Path) -> None:
    p = tmp_path / "dot.png"
    cv2.imwrite(str(p), np.zeros((1, 1, 3), np.uint8))
    with pytest.raises(ImageError, match=r"the image is 1x1 pixels; at least 8x8"):
        load_image(p)


@pytest.mark.parametrize("shape", [(8, 30000, 3), (30000, 8, 3)])
def test_a_strip_is_refused_as_an_image_not_as_an_opencv_failure(tmp_path: Path, shape: tuple[int, int, int]) -> None:
    """8x30000 passed the 8x8 check and then failed inside OpenCV's resize (a 'plugin' error)."""
    p = tmp_path / "strip.png"
    cv2.imwrite(str(p), np.full(shape, 200, np.uint8))
    with pytest.raises(ImageError, match=r"more than 40 times the other"):
        Engine.default().perceive(str(p))


def _refused_peak(path: Path, message: str) -> int:
    """The peak memory (bytes traced) of refusing the image at ``path`` with ``message``."""
    tracemalloc.start()
    try:
        with pytest.raises(ImageError, match=message):
            load_image(path)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    return int(peak)


def test_huge_image_is_refused_before_decoding(tmp_path: Path) -> None:
    p = huge_png(tmp_path / "huge.png")
    assert p.stat().st_size < 5_000_000
    # the file is read (a few MB); 1.2 GB of pixels never are
    assert _refused_peak(p, r"20000x20000 pixels, more than the limit.*not decoded") < 50_000_000


def test_a_png_bomb_under_the_pixel_limit_is_refused_by_its_decoded_size(tmp_path: Path) -> None:
    p = huge_png(tmp_path / "bomb.png", 5000, depth=16, color_type=6)  # 25 Mpx: 200 MB as 16-bit RGBA
    assert p.stat().st_size < 2_000_000
    assert _refused_peak(p, r"5000x5000\) would take 191 MiB decoded, more than 160 MiB") < 20_000_000


def test_clutter_of_a_large_image_is_computed_downsampled(tmp_path: Path) -> None:
    from itr_engine.metrics import feature_congestion
    from itr_engine.metrics.congestion import FeatureCongestion

    big = cv2.resize(generate_scene(5).image, (3200, 2400), interpolation=cv2.INTER_NEAREST)  # 7.7 Mpx
    result = FeatureCongestion().measure(None, big)
    assert result["downsampled"] == {"from": [3200, 2400], "to": [2309, 1732]}
    assert 0.5 < result["feature_congestion"] < 10 and feature_congestion(generate_scene(5).image) > 0
    code, out, _ = run("clutter", str(_write(tmp_path / "big.png", big)))
    assert code == 0 and "downsampled to 2309x1732 first" in out


def _write(path: Path, img: np.ndarray) -> Path:
    cv2.imwrite(str(path), img)
    return path


def test_greyscale_rgba_and_16bit_pngs_read_as_bgr(tmp_path: Path, scene: GeneratedScene) -> None:
    img = scene.image
    grey = tmp_path / "grey.png"
    cv2.imwrite(str(grey), cv2.cvtColor(img, cv2.COLOR_BGR2GRAY))
    rgba = tmp_path / "rgba.png"
    bgra = cv2.cvtColor(img, cv2.COLOR_BGR2BGRA)
    bgra[:10, :10, 3] = 0  # a transparent corner comes out white
    cv2.imwrite(str(rgba), bgra)
    deep = tmp_path / "deep.png"
    cv2.imwrite(str(deep), img.astype(np.uint16) * 257)
    for p in (grey, rgba, deep):
        out = load_image(p)
        assert out.shape == img.shape and out.dtype == np.uint8
    assert (load_image(rgba)[:10, :10] == 255).all()
    assert np.array_equal(load_image(deep), img)
    engine = Engine.default()
    colours = engine.perceive(deep)
    assert colours.to_dict() == engine.perceive(img).to_dict()
    assert len(engine.perceive(grey).objects) >= 1


def test_cli_bad_image_is_one_line_without_traceback(tmp_path: Path) -> None:
    p = tmp_path / "bad.png"
    p.write_text("nope")
    err = io.StringIO()
    with redirect_stderr(err):
        code = main(["perceive", str(p)], stdout=io.StringIO(), stderr=err)
    assert code == 1
    text = err.getvalue()
    assert text.count("\n") == 1 and "Traceback" not in text and "bad.png" in text


def test_frames_from_a_video_file_and_an_array(tmp_path: Path) -> None:
    path = tmp_path / "clip.avi"
    frames = [generate_scene(s, n=4).image for s in (1, 2, 3)]
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 5, (640, 480))
    for f in frames:
        writer.write(f)
    writer.release()
    first = load_frame(path)
    last = load_frame(path, frame=-1)
    assert first.shape == (480, 640, 3)
    assert np.abs(first.astype(int) - frames[0]).mean() < 6
    assert np.abs(last.astype(int) - frames[2]).mean() < 6
    assert np.array_equal(load_frame(frames[1]), frames[1])
    scene = Engine.default().perceive(path)
    assert len(scene.objects) == 4


def test_missing_video_and_camera(tmp_path: Path) -> None:
    with pytest.raises(ImageError, match="no such video file"):
        load_frame(tmp_path / "nope.mp4")
    with pytest.raises(ImageError, match="camera 63: cannot open"):
        load_frame(63)
    with pytest.raises(ImageError, match="a camera index is 0 to 63, got 99"):
        load_frame(99)
    with pytest.raises(ImageError, match="not an image source"):
        load_frame(True)
