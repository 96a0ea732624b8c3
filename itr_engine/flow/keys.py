"""What an inquiry kind reads its own state keys with (``split``, ``options``, ``prompts``, ...).

The loader reads the keys every state shares (``prompt``, ``next``, ``retries``, ``counted``,
``back``); a kind's own keys are the kind's to read (``InquiryKind.read_options``), through a
:class:`StateKeys`: the state's data, where it is, and the reader that collects problems.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from .reader import Reader
from .source import Path
from .spec import Text

__all__ = ["StateKeys"]


@dataclass(frozen=True)
class StateKeys:
    """One state's data as its kind reads it: ``allowed`` the placeholders its prompts may use,
    ``locales`` the flow's, ``is_attribute`` whether a name is an attribute question's (not
    another kind's). Problems go to the reader (each with its position), never raised."""

    r: Reader
    data: dict[str, Any]
    path: Path
    locales: set[str]
    allowed: frozenset[str]
    is_attribute: Callable[[object], bool]

    @property
    def name(self) -> str:
        """The state's name."""
        return str(self.path[-1])

    def at(self, *keys: str | int) -> Path:
        """The position of a key of the state (or deeper)."""
        return (*self.path, *keys)

    def fail(self, path: Path, message: str, *, key: bool = False, offset: int = 0) -> None:
        self.r.fail(path, message, key=key, offset=offset)

    def string(self, key: str, *, choices: tuple[str, ...] = ()) -> str | None:
        """The key's text (one of ``choices``, when given), ``None`` when absent or wrong (said)."""
        return self.r.string(self.data, key, self.path, choices=choices)

    def text(self, raw: Any, path: Path, allowed: frozenset[str] | None = None) -> Text | None:
        """A flow text (a prompt, a label) at ``path``, its placeholders checked against ``allowed``."""
        return self.r.text(raw, path, self.allowed if allowed is None else allowed, self.locales)
