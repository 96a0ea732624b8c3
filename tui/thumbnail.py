"""The scene drawn in the terminal: half-block characters in colour, or plain ASCII.

Each character cell shows two image pixels, the upper as the foreground of "▀" and the lower
as its background, in true colour; Rich brings the colours down to 256 or 16 on terminals
that have fewer. ``mode="ascii"`` (or a terminal with no colour at all) draws brightness
with ``" .:-=+*#%@"`` instead. Candidates are outlined and numbered, eliminated objects are
dimmed, the identified object is outlined in green.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from rich.segment import Segment
from rich.style import Style
from textual.strip import Strip
from textual.widget import Widget

from itr_engine import Scene

if TYPE_CHECKING:  # OpenCV and numpy are imported where a picture is drawn (by then the scene's
    import numpy as np  # worker has loaded them), so the app's first paint does not wait for them

__all__ = ["Marks", "Thumbnail", "cells"]

RAMP = " .:-=+*#%@"
_CANDIDATE = (40, 220, 255)  # BGR: amber
_FOUND = (60, 230, 60)
_HIGHLIGHT = (255, 255, 255)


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


def cells(image: np.ndarray, scene: Scene, marks: Marks, cols: int, rows: int
          ) -> tuple[np.ndarray, dict[tuple[int, int], str]]:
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
    return cv2.cvtColor(small, cv2.COLOR_BGR2RGB), labels


class Thumbnail(Widget):
    """The scene picture; fits its pane and redraws when the pane changes size."""

    DEFAULT_CSS = "Thumbnail { height: 1fr; min-height: 3; }"

    def __init__(self, *, mode: str = "auto", id: str | None = None) -> None:
        super().__init__(id=id)
        self.mode = mode
        self.image: np.ndarray | None = None
        self.scene: Scene | None = None
        self.marks = Marks()
        self._lines: list[Strip] = []
        self._built_for: tuple[int, int] = (0, 0)

    def show(self, image: np.ndarray, scene: Scene, marks: Marks) -> None:
        self.image, self.scene, self.marks = image, scene, marks
        self._built_for = (0, 0)
        self.refresh()

    def _ascii(self) -> bool:
        if self.mode != "auto":
            return self.mode == "ascii"
        return self.app.console.color_system is None

    def _build(self, width: int, height: int) -> None:
        self._built_for = (width, height)
        self._lines = []
        if self.image is None or self.scene is None or width < 2 or height < 1:
            return
        rgb, labels = cells(self.image, self.scene, self.marks, width, height)
        ph, pw = rgb.shape[:2]
        pad = max((width - pw) // 2, 0)
        label_style = Style(color="black", bgcolor="rgb(255,220,40)", bold=True)
        found_style = Style(color="black", bgcolor="rgb(60,230,60)", bold=True)
        ascii_art = self._ascii()
        for row in range((ph + 1) // 2):
            segs = [Segment(" " * pad)] if pad else []
            top = rgb[2 * row]
            bottom = rgb[2 * row + 1] if 2 * row + 1 < ph else top
            x = 0
            while x < pw:
                label = labels.get((x, row))
                if label is not None:
                    text = label[: max(pw - x, 1)]
                    segs.append(Segment(text, found_style if label == "✓" else label_style))
                    x += len(text)
                    continue
                t, b = top[x], bottom[x]
                if ascii_art:
                    lum = (0.299 * (int(t[0]) + int(b[0])) + 0.587 * (int(t[1]) + int(b[1]))
                           + 0.114 * (int(t[2]) + int(b[2]))) / 2
                    segs.append(Segment(RAMP[min(int(lum / 256 * len(RAMP)), len(RAMP) - 1)]))
                else:
                    segs.append(Segment("▀", Style(color=f"rgb({t[0]},{t[1]},{t[2]})",
                                                   bgcolor=f"rgb({b[0]},{b[1]},{b[2]})")))
                x += 1
            self._lines.append(Strip(segs))

    def render_line(self, y: int) -> Strip:
        width, height = self.size.width, self.size.height
        if self._built_for != (width, height):
            self._build(width, height)
        if 0 <= y < len(self._lines):
            return self._lines[y]
        return Strip.blank(width)

    def on_resize(self) -> None:
        self._built_for = (0, 0)
        self.refresh()
