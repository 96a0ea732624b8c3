"""The app's own small widgets: the candidate list, the dialogue log and the option buttons."""

from __future__ import annotations

from typing import Any, Self

from rich.text import Text
from textual import events
from textual.widgets import Button, DataTable, RichLog

from .model import Row

__all__ = ["CandidateList", "DialogueLog", "OptionButton"]

PENDING = "…"  # an "asks" not worked out yet


class CandidateList(DataTable[str | Text]):
    """The candidates: number, what and where, workload W, the questions the dialogue would
    ask for it, and the workload's category; one row per object, keyed by its id."""

    COLUMNS = ("#", "object, where", "W", "asks", "category (W)")

    def on_mount(self) -> None:
        self._headed()

    def _headed(self) -> None:
        if not self.columns:
            self.add_columns(*self.COLUMNS)

    def show(self, rows: list[Row]) -> None:
        self._headed()  # (the app may show rows as it mounts, before this list's own mount)
        self.clear()
        for row in rows:
            w = f"{row.w:.2f}" if row.w < 100 else f"{row.w:.0f}"
            badge = Text(f" {row.level} {row.words} ", style=f"bold black on {row.color}")
            asks = PENDING if row.asks is None else str(row.asks)
            self.add_row(str(row.number), f"{row.what}, {row.where}", w, asks, badge, key=str(row.object_id))

    def fill_asks(self, predicted: dict[int, int]) -> None:
        """The "asks" still pending, now that they are worked out."""
        asks = list(self.columns)[self.COLUMNS.index("asks")]
        for key in list(self.rows):
            if key.value is not None and self.get_cell(key, asks) == PENDING:
                self.update_cell(key, asks, str(predicted.get(int(key.value), 0)))


class DialogueLog(RichLog):
    """The dialogue: what is said is wrapped to the log's width, and wrapped again when that
    width changes (a log renders each line once, at the width it had: a narrower terminal used
    to cut the question off mid-sentence, a wider one kept it narrow); its newest line stays in
    view when the terminal is resized (a new size used to leave it scrolled up, or at the top)."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self._said: list[Text] = []
        self._wrapped_for = 0  # the width the lines were wrapped to (0: not yet known)

    def say(self, line: Text) -> None:
        self._said.append(line)
        self.write(line)

    def clear(self) -> Self:
        self._said = []
        return super().clear()

    def on_resize(self, event: events.Resize) -> None:
        super().on_resize(event)  # (the first size known: what was said meanwhile is written now)
        width = event.size.width
        if self._wrapped_for and width != self._wrapped_for and self._said:
            said = self._said
            super().clear()
            for line in said:
                self.write(line)
        self._wrapped_for = width
        self.call_after_refresh(self.scroll_end, animate=False, immediate=True)


class OptionButton(Button):
    """A menu or choice option; ``key`` is what pressing it answers."""

    def __init__(self, *, id: str) -> None:
        super().__init__("", id=id, classes="option", compact=True)
        self.key = ""
