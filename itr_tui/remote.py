"""The app as a front end of a running robot: a session on an ``itr serve``, driven like a local one.

``itr tui --connect tcp://HOST:PORT|unix:PATH`` attaches to a session the robot started
(``--session ID|newest``) or starts one on the server with an image or scene file. The app
drives a :class:`RemoteSession` as it drives a local ``Session`` (``prompt``, ``finished``,
``result``, ``answer``, ``to_dict``, ``close``), always from a worker thread: every call is a
request over the protocol (docs/protocol.md, ops ``view``, ``sessions``, ``answer``).

- **Answers** carry ``turn``, so an answer resent after a lost reply is applied once; an
  answer the server could not be sent is kept and sent again, with the same turn, when the
  server is back (one that another client's answer overtook is dropped: the app shows theirs).
- **Other clients** are seen by polling: every :data:`POLL_EVERY` seconds the app asks for
  a ``view`` ``since`` the turn it shows; the server answers ``unchanged`` until someone answers.
- **A server that goes away**: the link says so in one line (``on_link``), the screen keeps
  what it shows, and every poll tries to connect again; the store is the truth, so the
  session goes on where the server left it.

No Textual here (the app in ``app.py`` shows what this gives).
"""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from itr_engine import Engine, ItrError, Prompt, ProtocolError, Result, Scene, Session
from itr_engine.metrics import WorkloadReport
from itr_engine.serve import Client

from .model import Loaded
from .remote_view import image_data, picture

__all__ = ["ATTACH", "POLL_EVERY", "REFUSED", "Link", "Remote", "RemoteSession", "parse_url"]

POLL_EVERY = 1.0  # seconds between two looks at the session (and between two tries to reconnect)
CONNECT_TIMEOUT = 10.0  # seconds a connection or a reply may take
#: What the person is told when the server refuses the token (or its absence).
REFUSED = "the robot's server refused the token: give --token-file or ITR_TOKEN"
#: The source the app loads to attach to the session named with ``--session``.
ATTACH = "(the robot's session)"


def parse_url(url: str) -> tuple[str, str, int]:
    """``tcp://HOST:PORT`` -> ("tcp", HOST, PORT); ``unix:PATH`` -> ("unix", PATH, 0)."""
    if url.startswith("unix:"):
        path = url.removeprefix("unix:").removeprefix("//")
        if not path:
            raise ItrError(f"--connect {url}: a Unix socket URL is unix:PATH")
        return "unix", path, 0
    if url.startswith("tcp://"):
        host, _, port = url.removeprefix("tcp://").rstrip("/").rpartition(":")
        if host and port.isdigit() and 0 < int(port) < 65536:
            return "tcp", host.strip("[]"), int(port)
    raise ItrError(f"--connect {url!r}: give tcp://HOST:PORT or unix:PATH (where itr serve listens)")


class Link:
    """One connection to the server, made again after it is lost; thread-safe."""

    def __init__(self, url: str, token: str | None = None) -> None:
        self.url = url
        self.where = parse_url(url)
        self.token = token
        self.lost: str | None = None  # why the server cannot be reached, while it cannot
        self._closed = False
        #: whether the app is still running (set by the app): once it is not, the link is closed
        #: whatever ended it, and a worker waiting for the server gives up (the process can end)
        self.alive: Callable[[], bool] = lambda: True
        #: called with a one-line sentence when the server is lost, and with None when it is back
        self.on_change: Callable[[str | None], None] = lambda _: None
        self._client: Client | None = None
        self._lock = threading.Lock()

    @property
    def closed(self) -> bool:
        """The app has ended (or is ending): nothing waits for the server any more."""
        return self._closed or not self.alive()

    def request(self, op: str, **fields: Any) -> dict[str, Any]:
        """One request; ``ProtocolError("closed")`` if the server cannot be reached now."""
        with self._lock:
            if self.closed:  # (a worker still running as the app ends opens nothing more)
                raise ProtocolError("closed", "the app has ended")
            try:
                if self._client is None:
                    self._client = self._connect()
                reply = self._client.request(op, **fields)
            except ProtocolError as exc:
                if exc.code == "unauthorized":  # (the server's words are for programmers)
                    self._back()
                    raise ItrError(REFUSED) from exc
                if exc.code not in ("closed", "stopping"):
                    self._back()
                    raise
                self._gone(str(exc.message))
                raise
            except (OSError, ValueError) as exc:  # refused, reset, timed out, a reply cut off
                self._gone(exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc) or "no reply")
                raise ProtocolError("closed", f"the server at {self.url} cannot be reached") from exc
            finally:
                if self.closed:  # the app ended meanwhile
                    self._drop()
            self._back()
            return reply

    def _connect(self) -> Client:
        kind, address, port = self.where
        if kind == "unix":
            return Client.connect_unix(address, timeout=CONNECT_TIMEOUT, token=self.token)
        return Client.connect(port, address, timeout=CONNECT_TIMEOUT, token=self.token)

    def _gone(self, why: str) -> None:
        self._drop()
        if self.lost is None and not self.closed:  # (after the end there is no screen to tell)
            self.lost = why
            self.on_change(f"Lost the robot's server {self.url}, trying again ({why})")

    def _back(self) -> None:
        if self.lost is not None:
            self.lost = None
            self.on_change(None)

    def close(self) -> None:
        """The app has ended: the connection is closed now, or by the request in progress as it
        ends (the app never waits for the network)."""
        self._closed = True
        if self._lock.acquire(blocking=False):
            try:
                self._drop()
            finally:
                self._lock.release()

    def _drop(self) -> None:
        if self._client is not None:
            with contextlib.suppress(OSError):  # broken already: nothing to close cleanly
                self._client.close()
            self._client = None


def _result(data: dict[str, Any] | None) -> Result | None:
    return Result.from_dict(data, "the server's result") if data else None


@dataclass
class RemoteSession:
    """A session on the server, driven as the app drives a local ``Session``."""

    link: Link
    sid: str
    view: dict[str, Any]
    #: the turns this screen answered (the others' answers are shown as theirs)
    mine: set[int] = field(default_factory=set)
    #: an answer not sent yet (the server was lost): (turn, text), sent again when it is back
    pending: tuple[int, str] | None = None
    shown: int = 0  # entries of the history already in the app's dialogue log
    shown_turn: int = -1  # the turn the app shows
    note: str | None = None  # something to tell the person at the next look (an answer overtaken)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    @property
    def prompt(self) -> Prompt:
        return Prompt.from_dict(self.view["prompt"])

    @property
    def finished(self) -> bool:
        return bool(self.view["finished"])

    @property
    def result(self) -> Result | None:
        return _result(self.view.get("result"))

    @property
    def turn(self) -> int:
        return int(self.view["turn"])

    def answer(self, text: str) -> Prompt:
        """Send one answer (turn = the next one) and read the session back. The server lost:
        the answer is kept and sent when it is back (``ProtocolError("closed")`` raised)."""
        with self._lock:
            turn = self.turn + 1
            self.mine.add(turn)
            self.pending = (turn, text)
            self._send()
        return self.prompt

    def _send(self) -> None:
        assert self.pending is not None
        turn, text = self.pending
        try:
            reply = self.link.request("answer", session=self.sid, text=text, turn=turn)
        except ProtocolError as exc:
            if exc.code == "closed":
                raise  # kept in pending
            self.pending = None
            self.mine.discard(turn)
            if exc.code != "turn_mismatch":
                raise
            reply = {}
        self.pending = None
        self._refresh(None)
        # the reply stored for this turn (``repeated``): this answer sent before, or another
        # client's answer of the same turn, which the history tells
        said = [e["text"] for e in self.view.get("history", []) if e["role"] == "person"]
        back = self.turn - turn + 1  # (the history may have lost its oldest entries: counted from the end)
        theirs = reply.get("repeated") and 0 < back <= len(said) and said[-back] != text
        if not reply or theirs:
            self.mine.discard(turn)
            self.note = f"Another screen answered first, so your {text!r} was not applied."

    def poll(self) -> bool:
        """Send an answer kept while the server was lost, then look whether the session moved
        on (another client answered); True if it did."""
        with self._lock:
            before = self.turn
            if self.pending is not None:
                self._send()
                return True
            return self._refresh(before)

    def _refresh(self, since: int | None) -> bool:
        reply = self.link.request("view", session=self.sid, frame=False, snapshot=True,
                                  **({} if since is None else {"since": since}))
        if reply.get("unchanged"):
            return False
        self.view = {**reply, "frame": self.view.get("frame")}
        return True

    def new_lines(self) -> list[tuple[str, str]]:
        """What was said since the app last asked, as (who, text): ``robot``, ``other`` (another
        client's answers) or ``note``; this screen's own answers are left out (the app wrote
        them as they were typed), and so is the current prompt (the app shows it). Empty once
        this turn has been shown."""
        if self.shown_turn == self.turn:
            return []
        self.shown_turn = self.turn
        history = self.view.get("history", [])
        if len(history) < self.shown:  # the server keeps the newest 1000 entries only
            self.shown = 0
        person = sum(1 for e in history[: self.shown] if e["role"] == "person")
        current = len(history) - 1 if history and history[-1]["text"] == self.prompt.text else len(history)
        out: list[tuple[str, str]] = [("note", self.note)] if self.note else []
        self.note = None
        for entry in history[self.shown:current]:
            if entry["role"] == "person":
                person += 1
                if person not in self.mine:
                    out.append(("other", entry["text"]))
            else:
                out.append(("robot", entry["text"]))
        self.shown = len(history)  # (the current prompt included: the app writes it)
        return out

    def to_dict(self) -> dict[str, Any]:
        """The session's snapshot, as the server had it at the last look (the look-ahead's copy)."""
        snapshot: dict[str, Any] = self.view.get("snapshot") or {}
        return snapshot

    def close(self) -> None:
        """Nothing on the server: the session is the robot's, and goes on without this screen."""


class Remote:
    """What ``itr tui --connect`` shows: the session it attaches to (``attach``: an id or
    ``newest``), or those it starts on the server from files the person opens."""

    def __init__(self, link: Link, *, attach: str | None = None, flow: str | None = None,
                 locale: str | None = None) -> None:
        self.link = link
        self.attach = attach
        self.flow = flow
        self.locale = locale
        self.session: RemoteSession | None = None
        self.engine: Engine | None = None  # the flow's engine here, for the look-ahead; None if not the same
        self.started_from: str | None = None  # the file the session on screen was started with
        #: called with a sentence to show in the app's status line (None: nothing to say)
        self.on_status: Callable[[str | None], None] = lambda _: None

    def load(self, source: str | int) -> Loaded:
        """Attach (the first time, with ``attach``) or start a session on the server with
        ``source``; what the app shows of it. Waits while the server is lost, trying again."""
        if isinstance(source, int):
            raise ItrError("a camera is the robot's: --connect shows the robot's sessions and opens files")
        while True:
            try:
                return self._load(source)
            except ProtocolError as exc:
                if exc.code not in ("closed", "stopping") or self.link.closed:
                    raise
            time.sleep(POLL_EVERY)  # the link has said the server is lost; the app keeps its screen

    def _load(self, source: str) -> Loaded:
        if source == ATTACH and self.attach is not None:
            sid = self._resolve(self.attach)
            self.started_from = None
        else:
            sid = str(self._start(source)["session"])
            self.started_from = source
        view = self.link.request("view", session=sid, frame=True, snapshot=True)
        session = RemoteSession(self.link, sid, view)
        self.session = session
        self.engine = _same_engine(view)
        scene = Scene.from_dict(view["scene"], source="server")
        shown, note = picture(view)
        self.on_status(note)  # (None: nothing to say; a note for the last session said is cleared)
        return Loaded(f"session {sid[:8]}", shown, scene, _workload(view, scene))

    def _resolve(self, wanted: str) -> str:
        """The session to attach to: ``wanted``, or with ``newest`` the open session written
        last, waited for (``on_status`` says so) while the robot has none going on."""
        if wanted != "newest":
            return wanted
        waiting = False
        while (sid := self.newest_open()) is None and not self.link.closed:
            if not waiting:
                waiting = True
                self.on_status(f"No dialogue going on at {self.link.url}: waiting for the robot to start one")
            time.sleep(POLL_EVERY)
        if sid is None:  # (before anything is said: the app is ending, its screen is gone)
            raise ItrError("the app ended before the robot started a dialogue")
        if waiting:
            self.on_status(None)
        return sid

    def newest_open(self) -> str | None:
        """The id of the open session written last on the server, if it has one."""
        found = self.link.request("sessions", open=True, limit=1)["sessions"]
        return str(found[0]["session"]) if found else None

    def _start(self, source: str) -> dict[str, Any]:
        fields: dict[str, Any] = {k: v for k, v in (("flow", self.flow), ("locale", self.locale)) if v}
        path = Path(source)
        if path.suffix.lower() == ".json":
            return self.link.request("start", scene=Scene.load(path).to_dict(), **fields)
        return self.link.request("start", image_data=image_data(path), **fields)

    def again(self) -> str:
        """What to load to start the dialogue on screen again: the file it was started with."""
        if self.started_from is None:
            raise ItrError("this dialogue is the robot's: it starts its own dialogues (press o to start one here "
                           "with an image or a scene file)")
        return self.started_from


def _workload(view: dict[str, Any], scene: Scene) -> WorkloadReport:
    """The server's workload report of ``scene``, decoded (an ItrError if it is not one, or
    not of this scene's objects)."""
    report = WorkloadReport.from_dict(view.get("workload"), "the server's workload report")
    if sorted(o.id for o in report.objects) != sorted(o.id for o in scene.objects):
        raise ItrError("the server's workload report is not of the objects of its scene")
    return report


def _same_engine(view: dict[str, Any]) -> Engine | None:
    """The session's flow loaded here, if it is the server's very flow (the look-ahead plays the
    dialogue on a copy); None if this machine lacks it or has another version."""
    try:
        engine = Engine.from_yaml(str(view["flow"]))
        copy: Session = engine.resume(view["snapshot"])
    except (ItrError, OSError, KeyError):
        return None
    copy.close()
    return engine
