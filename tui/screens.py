"""The modal screens: open another image (a file picker) and help."""

from __future__ import annotations

from pathlib import Path

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.screen import ModalScreen
from textual.widgets import Button, DirectoryTree, Input, Label, Static

__all__ = ["HelpScreen", "OpenScreen"]

HELP = """\
[b]Finding an object[/b]
The robot asks short questions. Answer in a word: a shape (circle, square, rectangle,
triangle), a colour, yes or no, left or right, or the number of a choice. Misspellings
are fine. [b]repeat[/b] asks again, [b]back[/b] goes back in a menu, [b]quit[/b] stops.

[b]Keys[/b] (Esc leaves the answer box; Ctrl works from anywhere)
  r / Ctrl+R   start the dialogue again        o / Ctrl+O   open another image
  c            take a camera frame (--camera)  t / Ctrl+T   save the transcript
  ? / F1       this help                       q q / Ctrl+Q quit
  Tab          accept the suggested word       1-9          pick a numbered option

[b]The screen[/b]
Left: the scene, candidates outlined and numbered as in the list, others dimmed, the
object found outlined in green. Below it: how cluttered the scene is, and how many
questions are still expected. Right: the candidates with their workload W (thesis
Equations 1-5), the questions this dialogue would ask for each, and the category.
"""


class HelpScreen(ModalScreen[None]):
    BINDINGS = [Binding("escape,q,question_mark", "dismiss", "Close")]
    DEFAULT_CSS = """
    HelpScreen { align: center middle; }
    HelpScreen > Vertical { width: 90; max-width: 100%; height: auto; max-height: 100%;
                            border: round $accent; background: $surface; padding: 0 1; }
    """

    def compose(self) -> ComposeResult:
        with Vertical():
            yield Static(HELP)
            yield Button("Close", id="close", variant="primary")

    def on_button_pressed(self, event: Button.Pressed) -> None:
        self.dismiss(None)


class OpenScreen(ModalScreen[str | None]):
    """Pick an image (or a scene JSON) to open; the app checks it and keeps the current scene if it fails."""

    BINDINGS = [Binding("escape", "cancel", "Cancel")]
    AUTO_FOCUS = "#path"  # typing goes to the path box first; Tab moves to the tree
    DEFAULT_CSS = """
    OpenScreen { align: center middle; }
    OpenScreen > Vertical { width: 90; max-width: 100%; height: 80%; border: round $accent;
                            background: $surface; padding: 0 1; }
    OpenScreen DirectoryTree { height: 1fr; }
    OpenScreen Horizontal { height: auto; }
    """

    def __init__(self, start: Path) -> None:
        super().__init__()
        self.start = start

    def compose(self) -> ComposeResult:
        with Vertical():
            yield Label("Open an image (PNG, JPEG, ...) or a scene JSON: type a path, or Tab to pick a file.")
            yield Input(placeholder=f"path/to/image.jpg (relative to {self.start})", id="path")
            yield DirectoryTree(str(self.start), id="tree")
            with Horizontal():
                yield Button("Open", id="open", variant="primary")
                yield Button("Cancel", id="cancel")

    def on_directory_tree_file_selected(self, event: DirectoryTree.FileSelected) -> None:
        self.dismiss(str(event.path))

    def _chosen(self, value: str) -> str | None:
        value = value.strip()
        if not value:
            return None
        path = Path(value).expanduser()
        return str(path if path.is_absolute() or path.exists() else self.start / path)

    def on_input_submitted(self, event: Input.Submitted) -> None:
        chosen = self._chosen(event.value)
        if chosen:
            self.dismiss(chosen)

    def on_button_pressed(self, event: Button.Pressed) -> None:
        if event.button.id == "open":
            self.dismiss(self._chosen(self.query_one("#path", Input).value))
        else:
            self.dismiss(None)

    def action_cancel(self) -> None:
        self.dismiss(None)
