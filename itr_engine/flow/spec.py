"""The parsed form of a flow file: plain dataclasses, positions kept for messages."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..errors import Problem
from ..prompts import KindName
from .expr import Expr
from .source import Path, Source

__all__ = ["FlowSpec", "MenuOption", "Retries", "StateSpec", "Text", "TransitionSpec"]


@dataclass(frozen=True)
class Text:
    """A prompt in one or more locales."""

    by_locale: dict[str, str]
    path: Path

    def get(self, locale: str, default_locale: str) -> str:
        if locale in self.by_locale:
            return self.by_locale[locale]
        if default_locale in self.by_locale:
            return self.by_locale[default_locale]
        return next(iter(self.by_locale.values()))


@dataclass(frozen=True)
class TransitionSpec:
    guard: Expr
    target: str
    path: Path


@dataclass(frozen=True)
class MenuOption:
    key: str
    label: Text
    target: str
    path: Path


@dataclass(frozen=True)
class Retries:
    max: int
    nomatch: tuple[Text, ...]
    noinput: tuple[Text, ...]


@dataclass
class StateSpec:
    name: str
    kind: KindName  # an inquiry kind's name (itr_engine.inquiry), or "final"
    path: Path
    prompt: Text | None = None
    outcome: str | None = None  # for final states
    scope: str = "candidates"
    split: tuple[str, ...] = ("x", "y")
    options: list[MenuOption] = field(default_factory=list)
    back: str | None = None
    transitions: list[TransitionSpec] = field(default_factory=list)
    counted: bool = False
    retries: Retries | None = None
    subflow: str | None = None
    exits: dict[str, str] = field(default_factory=dict)  # nomatch / quit / max_questions targets
    flow_file: str = ""
    prompts: dict[str, Text] = field(default_factory=dict)  # best: a prompt per kind of question
    choose_when: Expr | None = None  # best: when to offer a numbered choice instead of a question
    order: tuple[str, ...] = ("attributes", "location")  # best: what its policy may ask, in order
    reset: str | None = None  # say: reset the inquiry (all / last)
    waits: bool = False  # asks and waits for an answer (so retries and exits apply); set by the loader
    broken: bool = False  # had a problem already reported; skip checks that would only echo it

    @property
    def final(self) -> bool:
        return self.kind == "final"  # states.FINAL

    def targets(self) -> list[str]:
        out = [t.target for t in self.transitions] + [o.target for o in self.options]
        if self.back:
            out.append(self.back)
        return out


@dataclass
class FlowSpec:
    name: str
    file: str
    digest: str
    version: int
    description: str
    locale: str
    max_questions: int
    policy: str
    start: str
    states: dict[str, StateSpec]
    locales: tuple[str, ...] = ()
    sources: dict[str, Source] = field(default_factory=dict)
    on_flow_change: str = "refuse"  # a snapshot of an older version of this flow: refuse it, or restart
    vocabulary: dict[str, dict[str, dict[str, tuple[str, ...]]]] = field(default_factory=dict)  # flow/words.py
    descriptions: bool = False  # an attribute or best question takes a whole description (mixed initiative)
    parser: str = "rules"  # the reference parser (an itr_engine.parsers entry point) that reads one
    announce: str | None = None  # "workload": the first prompt begins with how hard the task is

    def problem(self, file: str, path: Path, message: str, *, key: bool = False) -> Problem:
        source = self.sources.get(file) or Source(file, None)
        return source.problem(path, message, key=key)
