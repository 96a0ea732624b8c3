"""The app as the screen of a running robot (``itr tui --connect``): ``ItrApp`` driving a
:class:`~itr_tui.remote.RemoteSession` instead of a local session.

Everything the server does is a request, so every one runs in a worker thread (the screen
never waits for the network): attaching or starting a session, each answer, and the poll
every :data:`~itr_tui.remote.POLL_EVERY` seconds that shows what other clients answered.
The dialogue log is written from the server's history (``robot:``, ``you:`` for this
screen's answers, ``other:`` for another client's); the panes are ItrApp's own. A server
that goes away is said in one line above the dialogue, and the screen keeps what it showed
until the server is back.
"""

from __future__ import annotations

from functools import partial
from typing import Any, cast

from rich.text import Text
from textual import work
from textual.widgets import Static

from itr_engine import ItrError, Session
from itr_engine.serve import RESEND

from .app import ItrApp
from .model import Loaded
from .remote import POLL_EVERY, REFUSED, Remote, RemoteSession
from .remote_view import outlook_unknown
from .widgets import AnswerBox, DialogueLog

__all__ = ["RemoteApp"]

LABELS = {"robot": ("robot: ", "bold"), "you": ("you:   ", "cyan"), "other": ("other: ", "magenta"),
          "note": ("note:  ", "italic yellow")}


class RemoteApp(ItrApp):
    """``ItrApp`` on a session of an ``itr serve`` (see the module's docstring)."""

    def __init__(self, source: str | int | None, remote: Remote, **options: Any) -> None:
        super().__init__(source, **options)
        self.remote = remote
        self._polling = False
        self._gone: set[str] = set()  # sessions a poll found no longer answerable
        self._before: str | None = None  # how the dialogue the robot moved on from ended (said first)
        self._following = False  # loading the robot's next dialogue: no poll follows it a second time

    @property
    def remote_session(self) -> RemoteSession | None:
        return self.remote.session

    def on_mount(self) -> None:  # (after ItrApp.on_mount: Textual calls each class's handler)
        link = Static("", id="link")
        link.styles.height = 1  # one line, whatever the width (cut short with an ellipsis)
        link.display = False
        self.query_one("#right").mount(link, before=0)
        self.remote.link.on_change = lambda text: self.call_from_thread(self._link_said, text)
        self.remote.on_status = lambda text: self.call_from_thread(self._status, text)
        self.set_interval(POLL_EVERY, self._poll)

    def on_ready(self) -> None:
        # from now on a link whose app has stopped running is closed, whatever stopped it (a page
        # of itr web gone, SIGTERM): a worker waiting for the server ends, and so does the process
        self.remote.link.alive = lambda: self.is_running

    def on_unmount(self) -> None:
        self.remote.link.close()  # a load waiting for the server gives up

    def _link_said(self, text: str | None) -> None:
        """The one line saying the server is lost (None: it is back)."""
        self._status(text, "bold white on dark_red")
        if text is None:
            self.notify("The robot's server is back.", timeout=3)

    def _status(self, text: str | None, style: str = "bold black on yellow") -> None:
        link = self.query_one("#link", Static)
        link.update(Text(text or "", style=style, no_wrap=True, overflow="ellipsis"))
        link.display = text is not None

    # -- loading and starting: the server's session instead of one made here ---------------------
    def _read(self, source: str | int) -> Any:
        try:
            loaded = self.remote.load(source)
        except ItrError as exc:
            return partial(self._load_failed, source, exc)
        return partial(self._scene_ready, loaded)

    def _load_failed(self, source: str | int, exc: ItrError) -> None:
        self._following = False
        if str(exc) != REFUSED:
            super()._load_failed(source, exc)
            return
        # the token: nothing another file would mend (no "o to open another image")
        self.query_one("#thumb").loading = False
        self.notify(REFUSED, severity="error", timeout=8)
        self.query_one("#indicator", Static).update(Text(f"No session: {REFUSED}", style="bold red"))
        self._line("note", f"{REFUSED[0].upper()}{REFUSED[1:]}. Press q to quit.")
        self.query_one("#answer", AnswerBox).hint("q to quit")

    def _scene_ready(self, loaded: Loaded) -> None:
        self._following = False
        if self.remote.engine is not None:
            self.engine = self.remote.engine  # the session's own flow, for the look-ahead
        if self.remote.session is not None:  # the candidates in the session's own language
            self.locale = self.remote.session.view.get("locale") or self.locale
        super()._scene_ready(loaded)

    def _start(self) -> None:
        # driven like a local Session: it has every member ItrApp uses (remote.py)
        self.session = cast(Session, self.remote.session)
        answer = self.query_one("#answer", AnswerBox)
        answer.disabled = False
        answer.value = ""
        answer.hint(self.labels["answer"])  # (not the ended dialogue's "type r to start again", at any width)
        if self._before is not None:  # the robot moved on: how its last dialogue ended stays in the log
            self._line("note", f"The robot's last dialogue ended: {self._before}")
            self._before = None
        self._remote_moved()
        answer.focus()

    def look_ahead(self, loaded: Loaded, snapshot: dict[str, Any], turn: int) -> Any:
        if self.remote.engine is None:  # the server's flow is not here (or not this version of it)
            self._outlook_ready(turn, outlook_unknown(loaded, self.locale))
            return None
        return super().look_ahead(loaded, snapshot, turn)  # (ItrApp's worker)

    # -- answers and what others answer ------------------------------------------------------------
    def answer(self, text: str) -> None:
        session = self.remote_session
        if session is None or session.finished:
            super().answer(text)  # (after the end: r, o, q as in the local app)
            return
        if session.pending is not None:  # one answer at a time: the next one answers what the server says next
            self.notify(f"Your answer {session.pending[1]!r} is waiting for the robot's server; it is sent when "
                        "the server is back.", severity="warning")
            return
        self._line("you", text or "(nothing)")
        self.send_answer(session, text)

    @work(thread=True, group="remote")
    def send_answer(self, session: RemoteSession, text: str) -> None:
        try:
            session.answer(text)
        except ItrError as exc:
            if exc.code != "closed":  # (closed: kept, and sent when the server is back; the link says so)
                self.call_from_thread(self.notify, str(exc), severity="error")
            return
        self.call_from_thread(self._remote_moved)

    def _poll(self) -> None:
        session = self.remote_session
        if session is None or self._polling or self._following:
            return
        if not session.finished and session.sid not in self._gone:
            self._polling = True
            self.poll_remote(session)
        elif self.remote.attach == "newest" and self.remote.started_from is None:
            self._polling = True
            self.follow_newest(session)  # the robot's next dialogue, once it starts one

    @work(thread=True, group="remote")
    def follow_newest(self, session: RemoteSession) -> None:
        from .remote import ATTACH

        try:
            newest = self.remote.newest_open()
        except ItrError as exc:
            if exc.code not in RESEND:
                raise
            newest = None
        finally:
            self._polling = False
        if newest is not None and newest != session.sid:
            self.call_from_thread(self._follow, ATTACH)

    def _follow(self, source: str) -> None:
        if self._following:  # (a poll that began before the last one's load)
            return
        self._following = True  # until the load ends: a second load would start the screen again without the note
        self.notify("The robot has started another dialogue.", timeout=5)
        ended = self.remote_session
        self._before = ended.prompt.text if ended is not None and ended.finished else None
        self.query_one("#thumb").loading = True
        self.load(source)

    @work(thread=True, group="remote")
    def poll_remote(self, session: RemoteSession) -> None:
        try:
            moved = session.poll()
        except ItrError as exc:
            # closed: the link's line says so; a store busy a moment: the next poll tries again
            if exc.code not in RESEND:
                self._gone.add(session.sid)  # (the robot closed it, say): said once, and no more polls
                self.call_from_thread(self.notify, str(exc), severity="error", timeout=8)
            moved = False
        finally:
            self._polling = False
        if moved:
            self.call_from_thread(self._remote_moved)

    def _remote_moved(self) -> None:
        """Show what the session has become: the lines said since, then the prompt (its text and
        messages written by ItrApp._show, as in the local app)."""
        session = self.remote_session
        if session is None or cast(object, session) is not self.session:
            return  # another session is on screen by now
        if session.shown_turn == session.turn:
            return  # shown already (an answer's reply and a poll may both report one turn)
        for who, text in session.new_lines():
            self._line(who, text)
        self._show(session.prompt)

    def _line(self, who: str, text: str) -> None:
        label, style = LABELS[who]
        self.query_one("#dialogue", DialogueLog).say(Text(label + text, style=style))
        self.transcript.add({"robot": "engine", "you": "person"}.get(who, "other"), text)

    def action_restart(self) -> None:
        try:
            again = self.remote.again()
        except ItrError as exc:
            self.notify(str(exc), severity="warning", timeout=6)
            return
        self.query_one("#thumb").loading = True
        self.load(again)
