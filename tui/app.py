"""The app: scene thumbnail, candidates, workload indicator and the dialogue."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from rich.text import Text
from textual import work
from textual.app import App, ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.suggester import SuggestFromList
from textual.widgets import Button, DataTable, Footer, Header, Input, RichLog, Static

from itr_engine import Engine, ItrError, Prompt, Session
from itr_engine.metrics import feature_congestion

from .model import Loaded, Outlook, Transcript, bundled_scene, load_source, outlook, rows_for
from .screens import HelpScreen, OpenScreen
from .thumbnail import Marks, Thumbnail

__all__ = ["ItrApp", "main"]

COMMANDS = ("repeat", "back", "quit", "none")


class ItrApp(App[None]):
    """Find an object by answering the robot's questions, with the scene and its workload in view."""

    TITLE = "itr: which one do you mean?"
    CSS_PATH = "app.tcss"
    BINDINGS = [
        Binding("r", "restart", "Restart", show=False),
        Binding("o", "open", "Open image", show=False),
        Binding("c", "camera", "Camera", show=False),
        Binding("t", "transcript", "Transcript", show=False),
        Binding("question_mark", "help", "Help", show=False),
        Binding("q", "quit", "Quit", show=False),
        Binding("ctrl+r", "restart", "Restart", priority=True),
        Binding("ctrl+o", "open", "Open", priority=True),
        Binding("ctrl+t", "transcript", "Transcript", priority=True),
        Binding("f1", "help", "Help", priority=True),
        Binding("ctrl+q", "quit", "Quit", priority=True),
        Binding("escape", "leave_input", show=False),
    ]

    def __init__(self, source: str | int | None = None, *, dialog: str = "adaptive", camera: str | int | None = None,
                 backend: str = "blocks", mode: str = "auto", measure: bool = True) -> None:
        super().__init__()
        self.source: str | int = source if source is not None else str(bundled_scene())
        self.dialog = dialog
        self.camera = camera
        self.backend = backend
        self.mode = mode
        self.measure = measure
        self.engine = Engine.from_yaml(dialog)
        self.loaded: Loaded | None = None
        self.session: Session | None = None
        self.transcript = Transcript()
        self.clutter: float | None = None
        self._outlook: Outlook | None = None

    # -- layout ----------------------------------------------------------------------------------
    def compose(self) -> ComposeResult:
        yield Header()
        with Horizontal(id="main"):
            with Vertical(id="left"):
                yield Thumbnail(mode=self.mode, id="thumb")
                yield Static("Reading the scene...", id="indicator")
            with Vertical(id="right"):
                yield Static("", id="mini")
                yield DataTable(id="candidates", zebra_stripes=True, cursor_type="row")
                yield RichLog(id="dialogue", wrap=True, markup=False, min_width=20)
                yield Horizontal(id="options")
                yield Input(placeholder="your answer", id="answer")
        yield Footer()

    def on_mount(self) -> None:
        table = self.query_one("#candidates", DataTable)
        table.add_columns("#", "object, where", "W", "asks", "category (W)")
        self.query_one("#thumb").loading = True
        self.sub_title = self.dialog
        self._fit()
        self.load(self.source)

    def on_resize(self) -> None:
        self._fit()

    def _fit(self) -> None:
        small = self.size.width < 70 or self.size.height < 18
        self.screen.set_class(small, "small")

    # -- loading (in a worker: perception and clutter never freeze the screen) ----------------------
    @work(thread=True, exclusive=True, group="load")
    def load(self, source: str | int) -> None:
        try:
            loaded = load_source(source, self.engine, backend=self.backend)
        except ItrError as exc:
            self.call_from_thread(self._load_failed, source, exc)
            return
        self.call_from_thread(self._scene_ready, loaded)

    @work(thread=True, exclusive=True, group="clutter")
    def measure_scene(self, loaded: Loaded) -> None:
        value = feature_congestion(loaded.image)
        self.call_from_thread(self._clutter_ready, loaded, value)

    def _load_failed(self, source: str | int, exc: ItrError) -> None:
        self.query_one("#thumb").loading = False
        self.notify(str(exc), title="Cannot open that", severity="error", timeout=8)
        if self.loaded is None:
            self.query_one("#indicator", Static).update(Text(f"No scene: {exc}", style="bold red"))
            self._say(f"I could not read {source}: {exc}. Press o to open another image.")

    def _scene_ready(self, loaded: Loaded) -> None:
        self.loaded = loaded
        self.clutter = None
        self.query_one("#thumb").loading = False
        self.sub_title = f"{Path(str(loaded.source)).name} · {len(loaded.scene.objects)} objects · {self.dialog}"
        self.query_one("#dialogue", RichLog).clear()
        self.transcript.add("app", f"opened {loaded.source}", objects=len(loaded.scene.objects))
        self._start()
        if self.measure:
            self.measure_scene(loaded)

    def _clutter_ready(self, loaded: Loaded, value: float) -> None:
        if loaded is self.loaded:
            self.clutter = value
            self._refresh_indicator()

    # -- the dialogue ----------------------------------------------------------------------------
    def _start(self) -> None:
        assert self.loaded is not None
        if self.session is not None:
            self.session.close()
        self.session = self.engine.start(self.loaded.scene)
        answer = self.query_one("#answer", Input)
        answer.disabled = False
        answer.value = ""
        self._show(self.session.prompt)
        answer.focus()

    def _say(self, text: str, *, robot: bool = True) -> None:
        log = self.query_one("#dialogue", RichLog)
        log.write(Text(("robot: " if robot else "you:   ") + text, style="bold" if robot else "cyan"))

    def _show(self, prompt: Prompt) -> None:
        for message in prompt.messages:
            self._say(message)
            self.transcript.add("engine", message)
        self._say(prompt.text)
        self.transcript.add("engine", prompt.text, kind=prompt.kind, candidates=list(prompt.candidates))
        answer = self.query_one("#answer", Input)
        words = [*prompt.known, *(o.key for o in prompt.options), *COMMANDS]
        answer.suggester = SuggestFromList(words, case_sensitive=False)
        self._show_options(prompt)
        self._refresh_candidates(prompt)
        self._refresh_thumb(prompt)
        assert self.loaded is not None and self.session is not None
        self._outlook = outlook(self.loaded, self.engine, self.session)
        self._refresh_indicator()
        if self.session is not None and self.session.finished:
            result = self.session.result
            assert result is not None
            self.transcript.add("result", result.outcome, questions=result.questions)
            answer.disabled = True
            answer.placeholder = "r: start again · o: open another image · q: quit"
            self.query_one("#candidates", DataTable).focus()

    def _show_options(self, prompt: Prompt) -> None:
        box = self.query_one("#options", Horizontal)
        box.remove_children()
        if prompt.kind in ("menu", "choose") and not (self.session and self.session.finished):
            buttons = [Button(f"{o.key}: {o.label.removeprefix('the ')}", id=f"opt-{o.key}", classes="option",
                              compact=True) for o in prompt.options]
            if prompt.kind == "choose":
                buttons.append(Button("none of these", id="opt-none", classes="option", compact=True))
            box.mount(*buttons)
        box.set_class(not box.children and prompt.kind not in ("menu", "choose"), "empty")

    def answer(self, text: str) -> None:
        if self.session is None or self.session.finished:
            return
        self._say(text or "(nothing)", robot=False)
        self.transcript.add("person", text)
        try:
            prompt = self.session.answer(text)
        except ItrError as exc:
            self.notify(str(exc), severity="error")
            return
        self._show(prompt)

    def on_input_submitted(self, event: Input.Submitted) -> None:
        if event.input.id == "answer":
            event.input.value = ""
            self.answer(event.value)

    def on_button_pressed(self, event: Button.Pressed) -> None:
        if event.button.id and event.button.id.startswith("opt-"):
            self.answer(event.button.id[4:])
            answer = self.query_one("#answer", Input)
            if not answer.disabled:
                answer.focus()

    # -- panes ---------------------------------------------------------------------------------
    def _refresh_candidates(self, prompt: Prompt) -> None:
        assert self.loaded is not None
        table = self.query_one("#candidates", DataTable)
        table.clear()
        ids = list(prompt.candidates)
        if self.session is not None and self.session.finished and self.session.result and self.session.result.object:
            ids = [self.session.result.object.id]
        for row in rows_for(self.loaded, ids):
            w = f"{row.w:.2f}" if row.w < 100 else f"{row.w:.0f}"
            badge = Text(f" {row.level} {row.words} ", style=f"bold black on {row.color}")
            table.add_row(str(row.number), f"{row.what}, {row.where}", w, str(row.asks), badge, key=str(row.object_id))

    def _refresh_thumb(self, prompt: Prompt) -> None:
        assert self.loaded is not None and self.session is not None
        found = None
        result = self.session.result
        if result is not None and result.outcome == "identified" and result.object is not None:
            found = result.object.id
        candidates = () if found is not None else tuple(prompt.candidates)
        self.query_one("#thumb", Thumbnail).show(self.loaded.image, self.loaded.scene,
                                                 Marks(candidates, prompt.highlight, found))

    def _refresh_indicator(self) -> None:
        o = self._outlook
        if self.loaded is None or self.session is None or o is None:
            return
        text = Text()
        text.append("Scene: ", style="bold")
        text.append(f"{len(self.loaded.scene.objects)} objects, clutter C {o.scene_value:.4f} ")
        text.append(f" {o.scene_level} {o.scene_words} ", style=f"bold black on {o.scene_color}")
        fc = "measuring..." if self.clutter is None else f"{self.clutter:.2f}"
        text.append(f"\nFeature Congestion: {fc}\n")
        text.append("Still to come: ", style="bold")
        text.append(f" {o.sentence} ", style=f"bold black on {o.color}")
        self.query_one("#indicator", Static).update(text)
        mini = Text()  # the indicator in one line, for small terminals
        mini.append(f" {len(self.session.prompt.candidates)}/{len(self.loaded.scene.objects)} ")
        mini.append(f" {o.scene_words} ", style=f"bold black on {o.scene_color}")
        mini.append(" ")
        mini.append(f" {o.sentence} ", style=f"bold black on {o.color}")
        self.query_one("#mini", Static).update(mini)

    # -- actions ----------------------------------------------------------------------------------
    def action_restart(self) -> None:
        if self.loaded is not None:
            self.query_one("#dialogue", RichLog).clear()
            self._say("Starting again.")
            self._start()

    def action_open(self) -> None:
        def chosen(path: str | None) -> None:
            if path:
                self.query_one("#thumb").loading = True
                self.load(path)

        start = Path(str(self.source)).parent if isinstance(self.source, str) else Path.cwd()
        self.push_screen(OpenScreen(start if start.is_dir() else Path.cwd()), chosen)

    def action_camera(self) -> None:
        if self.camera is None:
            self.notify("No camera was given (start with --camera N or --camera VIDEO).", severity="warning")
            return
        self.query_one("#thumb").loading = True
        self.load(self.camera)

    def action_transcript(self) -> None:
        try:
            path = self.transcript.save(Path.cwd())
        except OSError as exc:
            self.notify(f"Cannot save the transcript: {exc}", severity="error")
            return
        self.notify(f"Transcript saved: {path}")

    def action_help(self) -> None:
        self.push_screen(HelpScreen())

    def action_leave_input(self) -> None:
        self.query_one("#candidates", DataTable).focus()


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="itr tui", description="Find an object by answering the robot's questions.")
    p.add_argument("source", nargs="?", metavar="IMAGE|SCENE.json", help="default: the bundled scene (Figure 26)")
    p.add_argument("--dialog", default="adaptive", metavar="FLOW", help="flow file or packaged name (default adaptive)")
    p.add_argument("--camera", metavar="N|VIDEO", help="camera index or video file; c takes a frame")
    p.add_argument("--backend", default="blocks", help="perception backend (default blocks)")
    p.add_argument("--ascii", action="store_true", help="draw the scene in plain ASCII")
    args = p.parse_args(argv)
    camera: str | int | None = int(args.camera) if args.camera and args.camera.isdigit() else args.camera
    source: str | int | None = args.source if args.source else camera
    try:
        app = ItrApp(source, dialog=args.dialog, camera=camera, backend=args.backend,
                     mode="ascii" if args.ascii else "auto")
    except ItrError as exc:
        print(f"itr tui: {exc}", file=sys.stderr)
        return 1
    app.run()
    return 0
