"""A scene's picture, and its pixels as the thumbnail draws them; no Textual here.

:func:`cells` shrinks the picture to the thumbnail's cells and draws the marks (OpenCV). A
:class:`Picture` holds the image either as an array or, for the first scene of ``itr tui``, as
the raw pixels a helper process sent: the helper read the scene while the app was starting
(``prefetch``) and draws the thumbnail's cells on request, so the app's first frame does not
wait for numpy and OpenCV to be imported (a tenth of a second of a starting app's time). The
array is made from the raw pixels when something needs it (Feature Congestion, after the
first frame); a helper that fails or ends is done without (the cells are drawn here).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

from itr_engine import Scene

if TYPE_CHECKING:
    import numpy as np

__all__ = ["Grid", "Marks", "Picture", "cells"]

_CANDIDATE = (40, 220, 255)  # BGR: amber
_FOUND = (60, 230, 60)
_HIGHLIGHT = (255, 255, 255)

#: Rows of [r, g, b] pixels, and the labels to print over them (cell -> text).
Grid = tuple[list[list[list[int]]], dict[tuple[int, int], str]]


@dataclass(frozen=True)
class Marks:
    """What to mark on the picture: candidates in list order, one highlighted, one found."""

    candidates: tuple[int, ...] = ()
    highlight: int | None = None
    found: int | None = None


def _outline(obj_contour: tuple[tuple[int, int], ...] | None, bbox: tuple[int, int, int, int],
             sx: float, sy: float) -> np.ndarray:
    import numpy as np

    if obj_contour:
        pts = np.array(obj_contour, np.float64)
    else:
        x, y, w, h = bbox
        pts = np.array([[x, y], [x + w, y], [x + w, y + h], [x, y + h]], np.float64)
    return np.round(pts * [sx, sy]).astype(np.int32).reshape(-1, 1, 2)


def cells(image: np.ndarray, scene: Scene, marks: Marks, cols: int, rows: int) -> Grid:
    """The picture at ``cols`` x ``2 rows`` pixels (RGB) with the marks drawn, and the labels
    to print over it (cell -> text)."""
    import cv2
    import numpy as np

    cols, rows = max(cols, 2), max(rows, 1)
    h, w = image.shape[:2]
    scale = min(cols / w, 2 * rows / h)
    pw, ph = max(int(w * scale), 1), max(int(h * scale), 2)
    small = cv2.resize(image, (pw, ph), interpolation=cv2.INTER_AREA)
    keep = set(marks.candidates) | ({marks.found} if marks.found is not None else set())
    dim = np.zeros((ph, pw), np.uint8)
    for o in scene.objects:
        if o.id not in keep:
            cv2.fillPoly(dim, [_outline(o.contour, o.bbox, pw / w, ph / h)], 1)
    if dim.any():
        grey = cv2.cvtColor(cv2.cvtColor(small, cv2.COLOR_BGR2GRAY), cv2.COLOR_GRAY2BGR)
        faded = (0.35 * grey + 0.65 * 200).astype(np.uint8)
        small[dim > 0] = faded[dim > 0]
    labels: dict[tuple[int, int], str] = {}

    def mark(object_id: int, color: tuple[int, int, int], label: str) -> None:
        o = scene.by_id(object_id)
        cv2.polylines(small, [_outline(o.contour, o.bbox, pw / w, ph / h)], True, color, 1)
        cx, cy = o.center
        labels[(min(int(cx * pw / w), pw - 1), min(int(cy * ph / h) // 2, (ph - 1) // 2))] = label

    for n, cid in enumerate(marks.candidates, start=1):
        mark(cid, _HIGHLIGHT if cid == marks.highlight else _CANDIDATE, str(n))
    if marks.found is not None:
        mark(marks.found, _FOUND, "✓")
    pixels: list[list[list[int]]] = cv2.cvtColor(small, cv2.COLOR_BGR2RGB).tolist()
    return pixels, labels


class Helper(Protocol):
    """A process that holds the same picture and draws its cells (``prefetch``)."""

    def cells(self, marks: Marks, cols: int, rows: int) -> Grid: ...

    def close(self) -> None: ...


class Picture:
    """A scene's image: an ``array`` (BGR), or ``raw`` pixels of ``shape`` that a ``helper``
    process holds too."""

    def __init__(self, array: np.ndarray | None = None, *, raw: bytes | None = None,
                 shape: tuple[int, ...] = (), helper: Helper | None = None) -> None:
        if array is None and raw is None:
            raise ValueError("a Picture needs an array or raw pixels")
        self._array = array
        self._raw = raw
        self.shape = tuple(array.shape) if array is not None else shape
        self._helper = helper

    @property
    def array(self) -> np.ndarray:
        """The image as a BGR array (made from the raw pixels the first time; imports numpy)."""
        if self._array is None:
            import numpy as np

            assert self._raw is not None
            self._array = np.frombuffer(self._raw, np.uint8).reshape(self.shape).copy()
            self._raw = None
        return self._array

    def cells(self, scene: Scene, marks: Marks, cols: int, rows: int) -> Grid:
        """:func:`cells` of this picture: drawn by the helper while there is one."""
        if self._helper is not None:
            try:
                return self._helper.cells(marks, cols, rows)
            except (OSError, EOFError, ValueError):  # the helper is gone or broken: drawn here instead
                self.release()
        return cells(self.array, scene, marks, cols, rows)

    def release(self) -> None:
        """Let the helper go (it ends); the picture is drawn here from now on."""
        helper, self._helper = self._helper, None
        if helper is not None:
            helper.close()
