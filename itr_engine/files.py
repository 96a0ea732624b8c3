"""Reading a file someone named: only a regular file, and never more than a cap.

A FIFO or ``/dev/stdin`` would block for ever, ``/dev/zero`` would fill the memory, a file
under ``/proc`` says it is empty and may block (``/proc/kmsg``), a file
that grows while it is read would pass a size check made before: so the type is checked,
the size is checked, and the read itself is capped. Every reader of a named file (images,
flows, scenes) goes through :func:`read_capped`.
"""

from __future__ import annotations

import os
import stat
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

__all__ = ["IMAGE_SUFFIXES", "TEXT_LIMIT", "image_files", "read_capped", "read_text_capped", "regular_file"]

#: The image files a folder is read for (itr clutter DIR, itr calibrate --images, itr survey DIR).
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".webp", ".ppm", ".pgm", ".pnm")
#: A text file a person names (a categories file, a survey's CSV) is read up to this.
TEXT_LIMIT = 16 * 1024 * 1024


def image_files(folder: Path) -> list[Path]:
    """The images directly in ``folder``, by name."""
    return sorted(p for p in folder.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES and p.is_file())


def read_text_capped(path: str | Path, fail: Callable[[str], Exception], limit: int = TEXT_LIMIT) -> str:
    """:func:`read_capped` for UTF-8 text; text that is not UTF-8 is ``fail``'s too."""
    data = read_capped(path, limit, fail)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise fail(f"is not UTF-8 text (byte {exc.start})") from None


def _regular(info: os.stat_result, limit: int | None, fail: Callable[[str], Exception]) -> None:
    if stat.S_ISDIR(info.st_mode):
        raise fail("is a directory, not a file")
    if not stat.S_ISREG(info.st_mode):  # a FIFO, a device, a socket: reading could block or never end
        raise fail("is not a regular file")
    if limit is not None and info.st_size > limit:
        raise fail(f"the file is {_size(info.st_size)}, more than {_size(limit)}")


@contextmanager
def regular_file(path: str | Path, fail: Callable[[str], Exception]) -> Iterator[str]:
    """For a reader that opens a file itself (OpenCV's ``VideoCapture``): the regular file
    ``path``, opened without blocking and checked on its open descriptor (so it cannot be
    swapped for a FIFO after the check), as a path to that descriptor (``/proc/self/fd/N``)
    while the block runs; anything else raises ``fail(reason)``."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except OSError as exc:
        raise fail(f"cannot read: {exc.strerror or exc}") from exc
    try:
        _regular(os.fstat(fd), None, fail)
        by_fd = f"/proc/self/fd/{fd}"
        yield by_fd if os.path.exists(by_fd) else str(path)
    finally:
        os.close(fd)


def read_capped(path: str | Path, limit: int, fail: Callable[[str], Exception]) -> bytes:
    """The bytes of the regular file ``path``, at most ``limit`` of them; anything else raises
    ``fail(reason)`` (the caller's own error, with the caller's context)."""
    p = Path(path)
    try:
        info = p.stat()
        _regular(info, limit, fail)
        if info.st_size == 0:  # empty, or a /proc or /sys file whose size is not known (one may block)
            return b""
        with p.open("rb") as fh:
            data = fh.read(min(info.st_size, limit) + 1)  # capped even if the file grows meanwhile
    except OSError as exc:
        raise fail(f"cannot read: {exc.strerror or exc}") from exc
    if len(data) > limit:
        raise fail(f"the file is more than {_size(limit)}")
    return data


def _size(n: int) -> str:
    return f"{n / 2**20:.0f} MiB" if n >= 2**20 else f"{n / 1024:.0f} KiB" if n >= 1024 else f"{n} bytes"
