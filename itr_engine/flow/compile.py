"""A checked flow compiled into one ``transitions`` machine, shared by its sessions.

The machine is built with ``model=None``; each session is added with
``add_model`` and removed when it ends, so thousands of sessions share one
machine and keep only their own counters and candidates. Guards are Python
callables made here from parsed expressions; no name from YAML is ever given to
``transitions`` as a string (it would try to import it).
"""

from __future__ import annotations

from typing import Any, Protocol, cast

from transitions import EventData, Machine

from .expr import Expr
from .spec import FlowSpec

__all__ = ["ADVANCE", "BACK", "EXIT_TRIGGERS", "OPTIONAL_EXITS", "CompiledFlow", "exit_target"]

ADVANCE = "itr_advance"
BACK = "itr_back"
EXIT_TRIGGERS = {"nomatch": "itr_exit_nomatch", "quit": "itr_exit_quit", "max_questions": "itr_exit_max_questions",
                 "empty": "itr_exit_empty"}
#: An exit a flow may leave out, and the one taken in its place.
OPTIONAL_EXITS = {"empty": "max_questions"}


class _Model(Protocol):
    guard_env: dict[str, Any]
    menu_choice: str | None

    def entered(self) -> None: ...


class _Guard:
    __slots__ = ("expr",)

    def __init__(self, expr: Expr) -> None:
        self.expr = expr

    def __call__(self, event: EventData) -> bool:
        model = cast(_Model, event.model)
        return self.expr.evaluate(model.guard_env)


class _MenuKey:
    __slots__ = ("key",)

    def __init__(self, key: str) -> None:
        self.key = key

    def __call__(self, event: EventData) -> bool:
        model = cast(_Model, event.model)
        return model.menu_choice == self.key


def _entered(event: EventData) -> None:
    model = cast(_Model, event.model)
    model.entered()


def exit_target(exits: dict[str, str], name: str) -> str:
    """Where exit ``name`` goes: the flow's own target, or that of the exit it falls back to."""
    return exits.get(name) or exits[OPTIONAL_EXITS[name]]


class CompiledFlow:
    """A flow spec and its machine."""

    def __init__(self, spec: FlowSpec) -> None:
        self.spec = spec
        self.machine = Machine(model=None, states=list(spec.states), initial=spec.start, auto_transitions=False,
                               queued=True, send_event=True, after_state_change=[_entered])
        for state in spec.states.values():
            for t in state.transitions:
                self.machine.add_transition(ADVANCE, state.name, t.target, conditions=[_Guard(t.guard)])
            for option in state.options:
                self.machine.add_transition(ADVANCE, state.name, option.target, conditions=[_MenuKey(option.key)])
            if state.back:
                self.machine.add_transition(BACK, state.name, state.back)
            if state.waits:
                for exit_name, trigger in EXIT_TRIGGERS.items():
                    self.machine.add_transition(trigger, state.name, exit_target(state.exits, exit_name))

    def add(self, model: object, state: str) -> None:
        self.machine.add_model(model, initial=state)

    def remove(self, model: object) -> None:
        if model in self.machine.models:
            self.machine.remove_model(model)

    @property
    def live_sessions(self) -> int:
        return len(self.machine.models)
