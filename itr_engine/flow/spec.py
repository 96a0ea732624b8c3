"""The parsed form of a flow file: plain dataclasses, positions kept for messages."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TypeVar

from ..errors import Problem
from ..prompts import KindName
from .expr import Expr
from .source import Path, Source

__all__ = ["FlowSpec", "KindOptions", "MenuOption", "Retries", "StateSpec", "Text", "TransitionSpec"]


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


@dataclass(frozen=True)
class KindOptions:
    """What a state's inquiry kind read from its own keys (``split``, ``options``, ``prompts``,
    ...): each kind subclasses it, with a default for every field, and reads it in
    :meth:`~itr_engine.inquiry.base.InquiryKind.read_options`. The flow's checks, its graph and
    its machine see a kind's options only through these three methods."""

    def texts(self) -> tuple[Text, ...]:
        """The flow texts among the options (each checked for its placeholders and locales)."""
        return ()

    def branches(self) -> tuple[MenuOption, ...]:
        """Keyed targets (a menu's options): a transition each, taken when its key is chosen."""
        return ()

    def retarget(self, prefix: str) -> KindOptions:
        """The options with every target prefixed (a subflow's states copied into its parent)."""
        return self


_O = TypeVar("_O", bound=KindOptions)


@dataclass
class StateSpec:
    name: str
    kind: KindName  # an inquiry kind's name (itr_engine.inquiry), or "final"
    path: Path
    prompt: Text | None = None
    outcome: str | None = None  # for final states
    back: str | None = None
    transitions: list[TransitionSpec] = field(default_factory=list)
    counted: bool = False
    retries: Retries | None = None
    subflow: str | None = None
    exits: dict[str, str] = field(default_factory=dict)  # nomatch / quit / max_questions targets
    flow_file: str = ""
    kind_options: KindOptions | None = None  # what its kind read from its own keys (KindOptions)
    waits: bool = False  # asks and waits for an answer (so retries and exits apply); set by the loader
    broken: bool = False  # had a problem already reported; skip checks that would only echo it

    @property
    def final(self) -> bool:
        return self.kind == "final"  # states.FINAL

    @property
    def options(self) -> tuple[MenuOption, ...]:
        """Keyed targets (a menu's options), as its kind's options give them."""
        return self.kind_options.branches() if self.kind_options is not None else ()

    def own(self, cls: type[_O]) -> _O:
        """The state's kind options if they are a ``cls``, else ``cls``'s defaults."""
        return self.kind_options if isinstance(self.kind_options, cls) else cls()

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
