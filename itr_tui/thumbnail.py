"""The scene drawn in the terminal: half-block characters in colour, or plain ASCII.

Each character cell shows two image pixels, the upper as the foreground of "▀" and the lower
as its background, in true colour; Rich brings the colours down to 256 or 16 on terminals
that have fewer. ``mode="ascii"`` (or a terminal with no colour at all) draws brightness
with ``" .:-=+*#%@"`` instead. Candidates are outlined and numbered, eliminated objects are
dimmed, the identified object is outlined in green.
"""

from __future__ import annotations

from rich.segment import Segment
from rich.style import Style
from textual.strip import Strip
from textual.widget import Widget

from itr_engine import Scene

from .picture import Marks, Picture

__all__ = ["RAMP", "Thumbnail"]

RAMP = " .:-=+*#%@"


class Thumbnail(Widget):
    """The scene picture; fits its pane and redraws when the pane changes size."""

    DEFAULT_CSS = "Thumbnail { height: 1fr; min-height: 3; }"

    def __init__(self, *, mode: str = "auto", id: str | None = None) -> None:
        super().__init__(id=id)
        self.mode = mode
        self.picture: Picture | None = None
        self.scene: Scene | None = None
        self.marks = Marks()
        self._lines: list[Strip] = []
        self._built_for: tuple[int, int] = (0, 0)

    def show(self, picture: Picture, scene: Scene, marks: Marks) -> None:
        self.picture, self.scene, self.marks = picture, scene, marks
        self._built_for = (0, 0)
        self.refresh()

    def _ascii(self) -> bool:
        if self.mode != "auto":
            return self.mode == "ascii"
        return self.app.console.color_system is None

    def _build(self, width: int, height: int) -> None:
        self._built_for = (width, height)
        self._lines = []
        if self.picture is None or self.scene is None or width < 2 or height < 1:
            return
        rgb, labels = self.picture.cells(self.scene, self.marks, width, height)
        ph, pw = len(rgb), len(rgb[0])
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
