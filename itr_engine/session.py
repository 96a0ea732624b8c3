"""One dialogue: its candidates, counters and transcript, driven by the flow's machine."""

from __future__ import annotations

import copy
import re
import string
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from .answers import hear_command
from .descriptions import describe, distinct_count, inventory
from .errors import AnswerError, FlowRuntimeError, ItrError, PluginError, SessionError
from .flow.compile import ADVANCE, BACK, EXIT_TRIGGERS
from .flow.kinds import KINDS
from .flow.spec import FlowSpec, StateSpec, Text
from .inquiries import Question, apply, asked_kind, question, read
from .phrases import count_of, phrase
from .policies.base import Inquiry
from .prompts import Prompt, Result
from .scene import Scene

if TYPE_CHECKING:
    from .engine import Engine

__all__ = ["Session"]

SNAPSHOT_FORMAT = 1
EVENTS = ("prompt", "candidates", "result", "error")
MAX_ANSWER = 500
MAX_AUTO_MOVES = 200
#: Entries a session's transcript keeps (the newest): "repeat" for ever must not grow a session,
#: its snapshot or the time of each answer without bound.
MAX_TRANSCRIPT = 1000
_ESCAPES = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]|\x1b.")
_FIELDS = ("candidates", "split_step", "slots", "questions", "retries", "menu_choice", "messages", "transcript",
           "asked", "rejected", "history")


def render(template: str, values: dict[str, str]) -> str:
    """Fill ``{name}`` placeholders (validated when the flow loaded); no attribute access, no eval."""
    out = []
    for literal, name, _, _ in string.Formatter().parse(template):
        out.append(literal)
        if name is not None:
            out.append(values.get(name, ""))
    return "".join(out)


def _check_prior(prior: dict[int, float] | None, scene: Scene) -> dict[int, float] | None:
    """A host's prior over the scene's objects: non-negative weights by object id."""
    if prior is None:
        return None
    if not isinstance(prior, dict):
        raise SessionError(f"a prior is a mapping of object id to weight, got {type(prior).__name__}")
    out = {}
    for key, weight in prior.items():
        try:
            scene.by_id(int(key))  # JSON gives ids as strings
        except (TypeError, ValueError) as exc:
            raise SessionError(f"prior keys are object ids, got {key!r}") from exc
        if not isinstance(weight, (int, float)) or isinstance(weight, bool) or weight < 0 or weight != weight:
            raise SessionError(f"prior weight of object {key} must be a number >= 0, got {weight!r}")
        out[int(key)] = float(weight)
    return out


def _check_locale(locale: str | None, spec: FlowSpec) -> str:
    """The session's locale: one the flow has prompts in (never a silent fallback)."""
    if locale is None:
        return spec.locale
    if not isinstance(locale, str) or locale not in spec.locales:
        raise SessionError(f"flow {spec.name!r} has no locale {locale!r} (it has: {', '.join(spec.locales)})")
    return locale


class Session:
    """A dialogue in progress. Create with ``Engine.start(scene)``."""

    # set on the instance by the transitions machine
    state: str
    trigger: Callable[..., bool]

    def __init__(self, engine: Engine, scene: Scene, *, locale: str | None = None,
                 prior: dict[int, float] | None = None, _snapshot: dict[str, Any] | None = None) -> None:
        self._engine = engine
        self._flow = engine.flow
        self.scene = scene
        self.locale = _check_locale(locale, self._flow.spec)
        self.prior = _check_prior(prior, scene)
        self.menu_choice: str | None = None
        self.guard_env: dict[str, Any] = {}
        self.rejected: list[int] = []
        self._listeners: dict[str, list[Callable[[Any], None]]] = {}
        self._pending: tuple[tuple[Any, ...], Inquiry | None] | None = None
        self._reset_inquiry()
        self.questions = 0
        self.retries = 0
        self.messages: list[str] = []
        self.transcript: list[dict[str, Any]] = []
        self._reprompt: str | None = None
        self._result: Result | None = None
        self._prompt: Prompt | None = None
        self._moves = 0
        self._moves_since_answer = 0
        if _snapshot is None:
            self._flow.add(self, self._flow.spec.start)
            self._arrive()
        else:
            self._restore(_snapshot)

    # -- public API ------------------------------------------------------------------------------
    @property
    def finished(self) -> bool:
        return self._result is not None

    @property
    def result(self) -> Result | None:
        return self._result

    @property
    def prompt(self) -> Prompt:
        if self._prompt is None:
            raise FlowRuntimeError("the flow stopped in a state that neither asks nor ends "
                                   "(no transition held)", flow=self._flow.spec.name, state=self.state)
        return self._prompt

    def notice(self, text: str) -> Prompt:
        """Put ``text`` before the current prompt's messages (a host's notice, e.g. "the dialogue
        has changed, so I start again"); returns the prompt as it now reads."""
        self.messages.insert(0, text)
        if not self.finished:
            self._prompt = self._build_prompt()
        return self.prompt

    def on(self, event: str, callback: Callable[[Any], None]) -> None:
        """Call ``callback`` on ``prompt`` (a new Prompt), ``candidates`` (the ids, when they
        change), ``result`` (the Result, once) or ``error`` (the ItrError an answer raised)."""
        if event not in EVENTS:
            raise SessionError(f"unknown event {event!r} (known: {', '.join(EVENTS)})")
        self._listeners.setdefault(event, []).append(callback)

    def _emit(self, event: str, value: Any) -> None:
        for callback in self._listeners.get(event, ()):
            callback(value)

    def answer(self, text: str) -> Prompt:
        """Give the person's answer (free text); returns the next prompt. Thread-safe: the
        sessions of one engine take turns on its machine."""
        before = list(self.candidates)
        try:
            with self._engine.lock:
                prompt = self._answer(text)
        except ItrError as exc:
            self._emit("error", exc)
            raise
        self._emit("prompt", prompt)
        if prompt.candidates != before:
            self._emit("candidates", list(prompt.candidates))
        if self._result is not None:
            self._emit("result", self._result)
        return prompt

    def _answer(self, text: str) -> Prompt:
        if self.finished:
            raise AnswerError(f"the dialogue has finished ({self.result.outcome if self.result else ''}); "
                              "start a new session")
        if not isinstance(text, str):
            raise AnswerError(f"an answer is text, got {type(text).__name__}")
        # terminal escape sequences and control characters are not part of what a person said
        text = _ESCAPES.sub("", text[:MAX_ANSWER])
        text = "".join(ch for ch in text if ch.isprintable())
        self.messages = []
        self._moves_since_answer = 0
        self._log("person", text)
        state = self._spec
        stripped = text.strip()
        command = hear_command(text) if stripped else None
        if not stripped:
            self._retry("noinput", text)
        elif command == "quit":
            self._fire(EXIT_TRIGGERS["quit"])
        elif command == "repeat" or (state.kind == "menu" and stripped == "0"):
            self._reprompt = None
            self._present()
        elif command == "back" or (state.kind == "menu" and stripped == "*"):
            if state.back:
                self._fire(BACK)
            else:
                self._retry("nomatch", text)
        else:
            self._understand(state, text)
        return self.prompt

    def close(self) -> None:
        """Detach from the flow's machine (done by itself when the dialogue ends)."""
        with self._engine.lock:
            self._flow.remove(self)

    def to_dict(self) -> dict[str, Any]:
        """A JSON-able snapshot; ``Session.from_dict(engine, data)`` continues it."""
        spec = self._flow.spec
        data: dict[str, Any] = {"format": SNAPSHOT_FORMAT, "flow": spec.name, "digest": spec.digest,
                                "state": self.state, "locale": self.locale, "scene": self.scene.to_dict(),
                                "region": list(self.region), "reprompt": self._reprompt,
                                "result": self._result.to_dict() if self._result else None}
        data.update({k: copy.deepcopy(getattr(self, k)) for k in _FIELDS})  # a snapshot shares nothing
        data["prior"] = [[i, w] for i, w in self.prior.items()] if self.prior is not None else None
        return data

    @classmethod
    def from_dict(cls, engine: Engine, data: dict[str, Any]) -> Session:
        """Continue a session from ``to_dict()`` output, on an engine with the same flow."""
        if not isinstance(data, dict) or data.get("format") != SNAPSHOT_FORMAT:
            raise SessionError("not a session snapshot (missing or unknown 'format')")
        spec = engine.flow.spec
        if data.get("flow") != spec.name or data.get("digest") != spec.digest:
            raise SessionError(f"snapshot is of flow {data.get('flow')!r} ({data.get('digest')}), but this engine "
                               f"runs {spec.name!r} ({spec.digest}); the flow has changed",
                               flow_changed=data.get("flow") == spec.name)
        if data.get("state") not in spec.states:
            raise SessionError(f"snapshot state {data.get('state')!r} is not in flow {spec.name!r}")
        try:
            prior = {int(i): float(w) for i, w in data["prior"]} if data.get("prior") else None
        except (TypeError, ValueError) as exc:
            raise SessionError(f"malformed prior in snapshot: {exc}") from exc
        return cls(engine, Scene.from_dict(data["scene"], source="snapshot"), locale=data.get("locale"),
                   prior=prior, _snapshot=data)

    # -- machine callbacks -----------------------------------------------------------------------
    def entered(self) -> None:
        """Called by the machine after every transition."""
        self._moves += 1
        self._moves_since_answer += 1
        if self._moves_since_answer > MAX_AUTO_MOVES:
            raise FlowRuntimeError("too many moves without an answer (a loop of say states?)",
                                   flow=self._flow.spec.name, state=self.state)
        self._arrive()

    # -- internals -------------------------------------------------------------------------------
    @property
    def _spec(self) -> StateSpec:
        return self._flow.spec.states[self.state]

    def text(self, text: Text) -> str:
        return text.get(self.locale, self._flow.spec.locale)

    def _reset_inquiry(self) -> None:
        rejected = set(self.rejected)
        self.candidates: list[int] = [i for i in self.scene.ids if i not in rejected]
        self.region: tuple[float, float, float, float] = (0.0, 0.0, float(self.scene.width),
                                                          float(self.scene.height))
        self.split_step = 0
        self.slots: dict[str, str] = {}
        self.asked: list[str] = []
        self.history: list[list[int]] = []

    def _undo(self) -> None:
        """Back to the candidates as they were before the last answer (a ``reset: last`` state)."""
        if self.history:
            rejected = set(self.rejected)
            self.candidates = [i for i in self.history.pop() if i not in rejected]
            if self.asked:
                self.asked.pop()
        else:
            self._reset_inquiry()

    def pending_inquiry(self) -> Inquiry | None:
        """The question a ``best`` state asks now, as its policy chooses it (cached per candidates)."""
        state = self._spec
        key = (state.name, tuple(self.candidates), tuple(self.asked))
        if self._pending is None or self._pending[0] != key:
            policy = self._engine.policy()
            objects = [self.scene.by_id(i) for i in self.candidates]
            try:
                choice = policy.choose(objects, prior=self.prior, asked=tuple(self.asked), order=state.order)
            except Exception as exc:  # a policy plug-in may raise anything; report it by name
                raise PluginError(f"raised {type(exc).__name__}: {exc}", group="itr_engine.policies",
                                  plugin=self._flow.spec.policy) from exc
            self._pending = (key, choice)
        return self._pending[1]

    def remember(self, key: str) -> None:
        self.asked.append(key)

    def filter_to(self, matches: list[int]) -> dict[str, bool]:
        """Narrow the candidates to ``matches`` unless that would leave none; the guards that hold."""
        self.guard_env["matched"] = len(matches)
        if matches:
            self.candidates = list(matches)
        return {"found": bool(matches), "none_found": not matches,
                "unique": len(matches) == 1, "ambiguous": len(matches) > 1}

    def _numbers(self) -> dict[str, Any]:
        return {"count": len(self.candidates), "questions": self.questions, "retries": self.retries,
                "max_questions": self._flow.spec.max_questions, "objects": len(self.scene.objects),
                "matched": 0, "always": True}

    def _fire(self, trigger: str) -> None:
        before = self._moves
        self.trigger(trigger)
        if self._moves == before and not self.finished:
            raise FlowRuntimeError(f"no transition of {trigger!r} held", flow=self._flow.spec.name,
                                   state=self.state)

    def _understand(self, state: StateSpec, text: str) -> None:
        q = question(self, state)
        value = read(self, state, q, text)
        if value is None:
            self._retry("nomatch", text)
            return
        self.retries = 0
        self._reprompt = None
        if state.counted:
            self.questions += 1
            self.history.append(list(self.candidates))
        self.guard_env = {**self._numbers(), **{g: False for g in KINDS[state.kind].guards}}
        self.guard_env.update(apply(self, state, q, value))
        self.guard_env["count"] = len(self.candidates)
        self.guard_env["always"] = True
        self._fire(ADVANCE)

    def _retry(self, why: str, text: str) -> None:
        self.retries += 1
        retries = self._spec.retries
        assert retries is not None
        if self.retries > retries.max:
            self.retries = 0
            self._reprompt = None
            self._fire(EXIT_TRIGGERS["nomatch"])
            return
        texts = retries.nomatch if why == "nomatch" else retries.noinput
        q = question(self, self._spec)
        base = self._values(q)
        prompt = self._prompt_text(self._spec)
        original = render(self.text(prompt), base) if prompt else ""
        template = self.text(texts[min(self.retries, len(texts)) - 1])
        self._reprompt = render(template, {**base, "known": q.known, "prompt": original, "heard": text.strip()})
        self._present()

    def _values(self, q: Question) -> dict[str, str]:
        first = self.candidates[0] if self.candidates else None
        values = {
            "count": str(len(self.candidates)), "questions": str(self.questions),
            "max_questions": str(self._flow.spec.max_questions), "objects": str(len(self.scene.objects)),
            "asked": count_of(self.questions, "question", self.locale),
            "shape": self.slots.get("shape", ""), "color": self.slots.get("color", ""),
            "candidates": inventory(self.scene, self.candidates), "inventory": inventory(self.scene),
            "distinct": str(distinct_count(self.scene)),
            "object": describe(self.scene.by_id(first), self.scene) if first is not None else "",
        }
        values.update(q.placeholders)
        return values

    def _prompt_text(self, state: StateSpec) -> Text | None:
        if state.kind == "best":
            return state.prompts.get(asked_kind(self, state))
        return state.prompt

    def _arrive(self) -> None:
        state = self._spec
        if state.kind == "subflow":
            self._reset_inquiry()
            self.questions = 0
        if state.reset == "everything":
            self.rejected = []
        if state.reset in ("all", "everything"):
            self._reset_inquiry()
        elif state.reset == "last":
            self._undo()
        if state.final or state.kind in ("say", "subflow"):
            if state.prompt:
                self.messages.append(render(self.text(state.prompt), self._values(Question())))
            self._prompt = None
            if state.final:
                self._finish(state)
            else:
                self.guard_env = self._numbers()
                self.trigger(ADVANCE)
            return
        if state.counted and self.questions >= self._flow.spec.max_questions:
            self._prompt = None
            self.trigger(EXIT_TRIGGERS["max_questions"])
            return
        if state.waits and KINDS[state.kind].needs_objects and not self.scene.objects:
            # nothing to ask about: the flow's ``empty`` exit says so; a flow without one gets
            # the engine's own sentence before its max_questions exit
            if "empty" not in state.exits:
                self.messages.append(phrase(self.locale, "no_objects"))
            self._prompt = None
            self.trigger(EXIT_TRIGGERS["empty"])
            return
        if state.kind == "best" and self._best_moves_on(state):
            return
        self._present()

    def _best_moves_on(self, state: StateSpec) -> bool:
        """A ``best`` state asks nothing when one candidate is left (``unique``), or none
        (``none_found``), or when its ``choose_when`` holds or no question can tell the
        candidates apart (``choose``); it then moves on at once."""
        n = len(self.candidates)
        numbers = self._numbers()
        if n == 1:
            env = {"found": True, "unique": True}
        elif n == 0:
            env = {"none_found": True}
        elif (state.choose_when is not None and state.choose_when.evaluate(numbers)) or \
                self.pending_inquiry() is None:
            env = {"choose": True}
        else:
            return False
        self._prompt = None
        self.guard_env = {**numbers, **{g: False for g in KINDS["best"].guards}, **env, "always": True}
        self.trigger(ADVANCE)
        return True

    def _present(self) -> None:
        self._prompt = self._build_prompt()
        self._log("engine", self._prompt.text)

    def _build_prompt(self) -> Prompt:
        state = self._spec
        if state.final:
            return Prompt("say", self.messages[-1] if self.messages else "", candidates=list(self.candidates),
                          messages=self.messages[:-1], state=state.name)
        q = question(self, state)
        prompt = self._prompt_text(state)
        assert prompt is not None
        text = self._reprompt or render(self.text(prompt), self._values(q))
        region = tuple(round(v) for v in q.region) if q.region else None
        return Prompt(asked_kind(self, state), text, options=list(q.options), region=region,  # type: ignore[arg-type]
                      candidates=list(self.candidates), messages=list(self.messages), state=state.name,
                      highlight=q.highlight, reprompt=self._reprompt is not None,
                      known=tuple(w.strip() for w in q.known.replace("(", ",").replace(")", "").split(",")
                                  if w.strip() and " " not in w.strip()))

    def _finish(self, state: StateSpec) -> None:
        outcome = state.outcome or "abandoned"
        obj = None
        if outcome == "identified":
            if len(self.candidates) != 1:
                raise FlowRuntimeError(f"reached 'identified' with {len(self.candidates)} candidates",
                                       flow=self._flow.spec.name, state=state.name)
            obj = self.scene.by_id(self.candidates[0])
        questions = self._flow.spec.max_questions if outcome == "not_identified" else self.questions
        self._result = Result(outcome, obj, questions)
        self._prompt = self._build_prompt()
        self._log("engine", self._prompt.text)
        self._flow.remove(self)

    def _log(self, role: str, text: str) -> None:
        self.transcript.append({"role": role, "state": self.state, "text": text})
        if len(self.transcript) > MAX_TRANSCRIPT:
            del self.transcript[: len(self.transcript) - MAX_TRANSCRIPT]

    def _restore(self, data: dict[str, Any]) -> None:
        try:
            for key in _FIELDS:
                if key in data:
                    setattr(self, key, copy.deepcopy(data[key]))
            self.region = tuple(float(v) for v in data["region"])  # type: ignore[assignment]
            self._reprompt = data.get("reprompt")
            self.candidates = [int(c) for c in self.candidates]
            for c in self.candidates:
                self.scene.by_id(c)
        except (KeyError, TypeError, ValueError) as exc:
            raise SessionError(f"malformed session snapshot: {exc}") from exc
        state = data["state"]
        result = data.get("result")
        if result:
            obj = result.get("object")
            self._result = Result(result["outcome"], self.scene.by_id(obj["id"]) if obj else None,
                                  int(result["questions"]))
            self.state = state
            self._prompt = self._build_prompt()
            return
        self._flow.add(self, state)
        spec = self._spec
        if not spec.waits:
            raise SessionError("snapshot stopped in a state that does not wait for an answer", state=state)
        self._prompt = self._build_prompt()
