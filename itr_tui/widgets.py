"""The app's own small widgets: the answer box, the candidate list, the dialogue log, the option
buttons, and the indicator's text."""

from __future__ import annotations

from typing import Any, Self

from rich.cells import cell_len
from rich.text import Text
from textual import events
from textual.binding import Binding
from textual.widgets import Button, DataTable, Input, RichLog

from itr_engine.metrics import category, format_w

from .model import Labels, Outlook, Row

__all__ = ["AnswerBox", "CandidateList", "DialogueLog", "OptionButton", "indicator", "mini_indicator"]

PENDING = "…"  # an "asks" not worked out yet


class AnswerBox(Input):
    """The answer box: Tab (as →) takes the suggested word, and never moves the focus out of the
    box (what is typed next would go nowhere, or be read as a key)."""

    BINDINGS = [Binding("tab", "accept_suggestion", "Take the suggestion", show=False)]

    def __init__(self, **kwargs: Any) -> None:
        # a focus given back must not select what is there: the next letter would replace it
        super().__init__(select_on_focus=False, **kwargs)

    def action_accept_suggestion(self) -> None:
        if self._suggestion and self.cursor_at_end:
            self.value = self._suggestion
            self.cursor_position = len(self.value)


class CandidateList(DataTable[str | Text]):
    """The candidates: number, what and where, workload W, the questions the dialogue would
    ask for it, and how hard it is to single out (its workload category, in words said of an
    object); one row per object, keyed by its id. "What and where" is cut (…) where the list
    is too narrow for it, so the other columns always show whole; the rows are laid out again
    at every new width."""

    ASKS = 3  # the column of the questions each would take
    WHAT = 1

    def __init__(self, labels: Labels, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.labels = labels
        self._rows: list[Row] = []
        self._predicted: dict[int, int] = {}

    def on_mount(self) -> None:
        self._headed()

    def _headed(self) -> None:
        if not self.columns:
            c = self.labels.table("columns")
            self.add_columns(c["number"], c["what"], c["w"], c["asks"], category(1, self.labels.locale).single_out)

    def show(self, rows: list[Row]) -> None:
        self._rows = rows
        self.clear(columns=True)  # the columns too: each keeps the width of the widest cell it ever had
        self._headed()
        cells = []
        for row in rows:
            known = row.asks if row.asks is not None else self._predicted.get(row.object_id)
            cells.append([str(row.number), f"{row.what}, {row.where}", format_w(row.w),
                          PENDING if known is None else str(known), f" {row.level} {row.words} "])
        room = self._room(cells)
        for row, (number, what, w, asks, badge) in zip(rows, cells, strict=True):
            if room is not None and cell_len(what) > room:
                what = what[:room - 1].rstrip() + "…"
            self.add_row(number, what, w, asks, Text(badge, style=f"bold black on {row.color}"),
                         key=str(row.object_id))

    def _room(self, cells: list[list[str]]) -> int | None:
        """The cells "what and where" may take, the other columns whole (None: no width known yet)."""
        width = self.scrollable_content_region.width
        if not width:
            return None
        headers = [str(c.label) for c in self.columns.values()]
        others = sum(max([cell_len(h)] + [cell_len(row[i]) for row in cells]) for i, h in enumerate(headers)
                     if i != self.WHAT)
        return max(12, width - others - 2 * self.cell_padding * len(headers))

    def on_resize(self, event: events.Resize) -> None:
        if self._rows:
            self.show(self._rows)

    def fill_asks(self, predicted: dict[int, int]) -> None:
        """The "asks" still pending, now that they are worked out."""
        self._predicted = predicted
        asks = list(self.columns)[self.ASKS]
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


def indicator(labels: Labels, objects: int, o: Outlook, clutter: float | None, pending: bool) -> Text:
    """The indicator: the scene's clutter and its category, Feature Congestion, what is to come."""
    text = Text()
    text.append(labels["scene"], style="bold")
    text.append(labels.count("objects", objects, value=f"{o.scene_value:.4f}") + " ")
    text.append(f" {o.scene_level} {o.scene_words} ", style=f"bold black on {o.scene_color}")
    fc = labels["measuring"] if clutter is None else f"{clutter:.2f}"
    text.append(f"\n{labels['feature_congestion']}{fc}\n")
    text.append(labels["to_come"], style="bold")
    text.append(f" {labels['working'] if pending else o.sentence} ", style=f"bold black on {o.color}")
    return text


def mini_indicator(labels: Labels, left: int, objects: int, o: Outlook, pending: bool) -> Text:
    """The indicator in one line, for small terminals: candidates left, the scene's category, what is to come."""
    mini = Text()
    mini.append(f" {left}/{objects} ")
    mini.append(f" {o.scene_words} ", style=f"bold black on {o.scene_color}")
    mini.append(" ")
    mini.append(f" {labels['working'] if pending else o.sentence} ", style=f"bold black on {o.color}")
    return mini
