"""``itr survey``: the thesis' clutter survey (Figure 10) in the terminal, one scene at a time.

The scene is drawn as ``itr tui`` draws it (:class:`~.thumbnail.Thumbnail`); the person answers
1-5 with Table 6's words (buttons, or the keys 1-5), ``b`` goes back, ``s`` skips, ``q`` quits.
Every answer is appended to the survey file at once, so a survey started again goes on at the
first scene this rater has not rated. With ``questions``, after a scene is rated the person picks
objects by their number and finds each with the identification dialogue; the questions it took
(the thesis' NOQ) are appended too.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path
from typing import ClassVar, TextIO

from rich.text import Text
from textual import on, work
from textual.app import App, ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.widgets import Button, Footer, Header, Input, RichLog, Static

from itr_engine import Engine, ItrError, Scene, Session, image_files
from itr_engine.defaults import DEFAULT_DIALOG, DEFAULT_PERCEPTION
from itr_engine.metrics import SurveyFile, thesis_categories

from .picture import Marks, Picture
from .thumbnail import Thumbnail

__all__ = ["SurveyApp", "run_survey", "survey_images"]

#: Figure 10's question, as the thesis' survey sheet put it.
QUESTION = "Please rank the following image on how cluttered you think it is."
PICK = "the number of an object to find, or Enter for the next scene"


def survey_images(paths: Sequence[str]) -> list[Path]:
    """The images named, a folder giving its images by name; none, or a name that is neither, is an error."""
    out: list[Path] = []
    for name in paths:
        p = Path(name)
        if p.is_dir():
            out += image_files(p)
        elif p.is_file():
            out.append(p)
        else:
            raise ItrError(f"{name}: no such image or folder")
    if not out:
        raise ItrError(f"no images in {', '.join(paths)}")
    return out


class SurveyApp(App[int]):
    """One scene at a time: its picture, "7 of 27", buttons 1-5; answers appended to ``answers``."""

    TITLE = "itr survey"
    CSS = """
    #progress { height: 1; padding: 0 1; text-style: bold; }
    #question { height: auto; padding: 0 1; }
    #scene { height: 1fr; }
    #answers { height: auto; }
    #buttons { height: 3; }
    #buttons Button { width: 1fr; min-width: 8; }
    #talk { height: 8; display: none; }
    #say { display: none; }
    .asking #talk, .asking #say { display: block; }
    .asking #buttons { display: none; }
    """
    BINDINGS: ClassVar[list[Binding | tuple[str, str] | tuple[str, str, str]]] = [
        *(Binding(str(k), f"rate({k})", f"{k}", show=False) for k in range(1, 6)),
        Binding("b,left", "previous", "back"), Binding("s,right", "skip", "skip"), Binding("q", "quit_survey", "quit")]

    def __init__(self, images: Sequence[Path], answers: SurveyFile, *, questions: bool = False,
                 dialog: str = DEFAULT_DIALOG, backend: str = DEFAULT_PERCEPTION) -> None:
        super().__init__()
        self.images = list(images)
        self.answers = answers
        self.questions = questions
        self.backend = backend
        self.engine = Engine.from_yaml(dialog) if questions else None
        self.index = self._unrated(0)
        self.scene: Scene | None = None
        self.session: Session | None = None
        self.target: tuple[int, str] | None = None  # the object looked for: its id, its number on the picture

    def compose(self) -> ComposeResult:
        yield Header()
        yield Static(id="progress")
        yield Static(QUESTION, id="question")
        yield Thumbnail(id="scene")
        with Vertical(id="answers"):
            with Horizontal(id="buttons"):
                for level in range(1, 6):
                    yield Button(f"{level} {thesis_categories().category(level).words}", id=f"rate-{level}")
            yield RichLog(id="talk", wrap=True, markup=False)
            yield Input(id="say", placeholder=PICK)
        yield Footer()

    def on_mount(self) -> None:
        self.show()

    def _unrated(self, start: int) -> int:
        """The first scene from ``start`` on this rater has not rated (after the last: the first
        before it; none left: the end)."""
        order = [*range(start, len(self.images)), *range(start)]
        return next((i for i in order if self.images[i].name not in self.answers.ratings), len(self.images))

    # -- what is on screen -----------------------------------------------------------------------
    def show(self) -> None:
        """The scene at ``index``, or the end."""
        self.session, self.target, self.scene = None, None, None  # no rating until the scene is shown
        self.screen.remove_class("asking")
        progress = self.query_one("#progress", Static)
        if self.index >= len(self.images):
            rated = sum(p.name in self.answers.ratings for p in self.images)
            progress.update(f"Done: {rated} of {len(self.images)} scenes rated, saved in {self.answers.path}. "
                            "b goes back, q quits.")
            self.query_one("#scene", Thumbnail).loading = False
            return
        path = self.images[self.index]
        said = self.answers.ratings.get(path.name)
        before = f" (you said {said} {thesis_categories().category(said).words})" if said else ""
        progress.update(f"{self.index + 1} of {len(self.images)}: {path.name}{before}")
        self.query_one("#scene", Thumbnail).loading = True
        self.load(path, self.index)

    @work(thread=True, exclusive=True, group="load")
    def load(self, path: Path, index: int) -> None:
        from itr_engine.perception import load_frame, perceive

        try:
            image = load_frame(str(path))
            scene = perceive(image, backend=self.backend) if self.questions else Scene(
                int(image.shape[1]), int(image.shape[0]), [])
        except ItrError as exc:
            self.call_from_thread(self._unreadable, index, exc)
            return
        self.call_from_thread(self._loaded, index, Picture(image), scene)

    def _loaded(self, index: int, picture: Picture, scene: Scene) -> None:
        if index != self.index:
            return  # the person has moved on
        self.scene = scene
        thumb = self.query_one("#scene", Thumbnail)
        thumb.loading, thumb.display = False, True
        thumb.show(picture, scene, Marks())

    def _unreadable(self, index: int, exc: ItrError) -> None:
        if index == self.index:
            thumb = self.query_one("#scene", Thumbnail)
            thumb.loading, thumb.display = False, False  # not the scene before it
            self.query_one("#progress", Static).update(f"{index + 1} of {len(self.images)}: "
                                                       f"{self.images[index].name} cannot be shown: s skips it")
            self.notify(str(exc), title="Cannot show this scene", severity="error")

    # -- answers ---------------------------------------------------------------------------------
    @on(Button.Pressed)
    def _pressed(self, event: Button.Pressed) -> None:
        if event.button.id and event.button.id.startswith("rate-"):
            self.action_rate(int(event.button.id.removeprefix("rate-")))

    def action_rate(self, level: int) -> None:
        if self.index >= len(self.images) or self.screen.has_class("asking") or self.scene is None:
            return  # the end, a search going on, or a scene not (yet) shown: nothing to rate
        try:
            self.answers.rate(self.images[self.index].name, level)
        except ItrError as exc:  # the file cannot be written: the person sees it, and the scene stays
            self.notify(str(exc), title="Not saved", severity="error")
            return
        if self.questions and self.scene is not None and self.scene.objects:
            self._pick()
            return
        self.index = self._unrated(self.index + 1)
        self.show()

    def action_previous(self) -> None:
        if self.index > 0:
            self.index -= 1
            self.show()

    def action_skip(self) -> None:
        if self.index < len(self.images):
            self.index += 1
            self.show()

    def action_quit_survey(self) -> None:
        self.exit(0)

    # -- questions: find objects by dialogue and count the questions (NOQ) ------------------------
    def _pick(self) -> None:
        assert self.scene is not None
        self.screen.add_class("asking")
        thumb = self.query_one("#scene", Thumbnail)
        if thumb.picture is not None:
            thumb.show(thumb.picture, self.scene, Marks(tuple(o.id for o in self.scene.objects)))
        n = len(self.scene.objects)
        self._say(f"Which object will you look for? Type its number (1-{n}), or press Enter for the next scene.")
        self.query_one("#say", Input).focus()

    def _say(self, text: str, style: str = "") -> None:
        self.query_one("#talk", RichLog).write(Text(text, style=style))

    @on(Input.Submitted, "#say")
    def _answered(self, event: Input.Submitted) -> None:
        text = event.value.strip()
        event.input.value = ""
        if self.session is None:
            self._choose(text)
            return
        self._say(f"you: {text}", "dim")
        try:
            prompt = self.session.answer(text)
        except ItrError as exc:
            self._say(str(exc), "red")
            return
        for line in [*prompt.messages, prompt.text]:
            self._say(line)
        thumb = self.query_one("#scene", Thumbnail)
        if thumb.picture is not None and self.scene is not None:
            found = self.session.result.object if self.session.result else None
            thumb.show(thumb.picture, self.scene, Marks(() if found else tuple(prompt.candidates), prompt.highlight,
                                                        found.id if found else None))
        if self.session.finished:
            self._found()

    def _choose(self, text: str) -> None:
        assert self.scene is not None and self.engine is not None
        ids = [o.id for o in self.scene.objects]
        if not text:
            self.query_one("#talk", RichLog).clear()
            self.index = self._unrated(self.index + 1)
            self.show()
            return
        if not text.isdigit() or not 1 <= int(text) <= len(ids):
            self._say(f"Type a number from 1 to {len(ids)}, or press Enter for the next scene.", "red")
            return
        self.target = (ids[int(text) - 1], text)
        self.session = self.engine.start(self.scene)
        self._say(f"Finding object {text}; answer the robot as you would.", "bold")
        self.query_one("#say", Input).placeholder = "your answer (quit stops this search)"
        for line in [*self.session.prompt.messages, self.session.prompt.text]:
            self._say(line)

    def _found(self) -> None:
        assert self.session is not None and self.session.result is not None and self.target is not None
        result = self.session.result
        if result.outcome == "abandoned":  # the person stopped: no number of questions to keep
            self._say(f"Not recorded: the search for object {self.target[1]} was stopped.", "yellow")
        else:  # not found counts the flow's max_questions, as the thesis counts 50
            try:
                self.answers.record_questions(self.images[self.index].name, self.target[0], result.questions)
                self._say(f"Recorded: {result.questions} questions for object {self.target[1]} ({result.outcome}).",
                          "bold green")
            except ItrError as exc:
                self._say(f"Not saved: {exc}", "red")
        self.session, self.target = None, None
        self.query_one("#say", Input).placeholder = PICK
        self._pick()


def run_survey(paths: Sequence[str], *, rater: str, out: str, questions: bool = False, dialog: str = DEFAULT_DIALOG,
               backend: str = DEFAULT_PERCEPTION, err: TextIO | None = None) -> int:
    """``itr survey``: the app over ``paths``; what was saved is said when it ends."""
    err = err or sys.stderr
    images = survey_images(paths)
    log = SurveyFile(out, rater)
    app = SurveyApp(images, log, questions=questions, dialog=dialog, backend=backend)
    status = app.run()
    rated = sum(p.name in log.ratings for p in images)
    print(f"itr survey: {rated} of {len(images)} scenes rated by {log.rater} in {log.path}"
          + (f", {len(log.questions)} objects' questions" if questions else "")
          + ("; run it again to go on" if rated < len(images) else "; next: itr calibrate "
             f"{log.path} --images DIR"), file=err)
    return status if isinstance(status, int) else 0
