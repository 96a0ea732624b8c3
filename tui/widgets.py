"""The app's own small widgets: the dialogue log and the option buttons."""

from __future__ import annotations

from textual import events
from textual.widgets import Button, RichLog

__all__ = ["DialogueLog", "OptionButton"]


class DialogueLog(RichLog):
    """The dialogue: its newest line stays in view when the terminal is resized (a new size
    used to leave it scrolled up, or at the top)."""

    def on_resize(self, event: events.Resize) -> None:
        super().on_resize(event)
        self.call_after_refresh(self.scroll_end, animate=False, immediate=True)


class OptionButton(Button):
    """A menu or choice option; ``key`` is what pressing it answers."""

    def __init__(self, *, id: str) -> None:
        super().__init__("", id=id, classes="option", compact=True)
        self.key = ""
