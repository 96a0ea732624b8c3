"""A small progress bar for long commands, drawn on stderr only when it is a terminal."""

from __future__ import annotations

import sys
import time
from collections.abc import Iterable, Iterator
from typing import TextIO, TypeVar

__all__ = ["progress"]

T = TypeVar("T")


def progress(items: Iterable[T], total: int, label: str, *, stream: TextIO | None = None) -> Iterator[T]:
    """Yield ``items``, drawing ``label [#####.....] 12/40 3.1 s`` as they go (on a terminal only)."""
    out = stream if stream is not None else sys.stderr
    live = hasattr(out, "isatty") and out.isatty()
    start = time.perf_counter()
    for done, item in enumerate(items, start=1):
        yield item
        if live:
            filled = round(30 * done / max(total, 1))
            elapsed = time.perf_counter() - start
            out.write(f"\r{label} [{'#' * filled}{'.' * (30 - filled)}] {done}/{total} {elapsed:.1f} s")
            out.flush()
    if live:
        out.write("\n")
        out.flush()
