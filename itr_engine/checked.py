"""Reading a typed value back from its JSON (``Prompt.from_dict``, ``WorkloadReport.from_dict``
and their parts): one JSON object's fields, each checked, every refusal an
:class:`~itr_engine.ItrError` that says where in the document it is
(``objects[2].category: level must be 1-5, not 7``). A number must be finite (JSON from Python
may carry NaN and Infinity).

Keys it does not ask for are left alone: ``itr workload --json`` adds its own
(``predicted_questions``), and a newer server may send more. A key a reader gives a
``default`` for may be absent; ``None`` is a value only where ``optional``.
"""

from __future__ import annotations

import math
from typing import Any

from .errors import ItrError

__all__ = ["Fields"]

_ABSENT: Any = object()


def _shown(value: Any) -> str:
    return repr(str(value)[:40])


class Fields:
    """The JSON object ``data`` at ``where`` (``"a workload report: objects[0]"``), with ``keys`` in it."""

    def __init__(self, data: Any, where: str, keys: tuple[str, ...]) -> None:
        self.where = where
        if not isinstance(data, dict):
            raise self.bad(f"must be a JSON object, not {type(data).__name__}")
        missing = [k for k in keys if k not in data]
        if missing:
            raise self.bad(f"is missing {', '.join(missing)}")
        self.data: dict[str, Any] = data

    def bad(self, why: str) -> ItrError:
        return ItrError(f"{self.where}: {why}")

    def _get(self, key: str, default: Any) -> Any:
        if key not in self.data:
            if default is _ABSENT:
                raise self.bad(f"is missing {key}")
            return default
        return self.data[key]

    def integer(self, key: str, low: int | None = None, high: int | None = None, *, default: Any = _ABSENT,
                optional: bool = False) -> Any:
        """A whole number from ``low`` to ``high`` (``None`` too when ``optional``)."""
        value = self._get(key, default)
        if value is None and optional:
            return None
        if isinstance(value, bool) or not isinstance(value, int) or (low is not None and value < low) or \
                (high is not None and value > high):
            span = f" from {low}" if low is not None else ""
            span += f" to {high}" if high is not None else ""
            raise self.bad(f"{key} must be a whole number{span}{' or null' if optional else ''}, not {_shown(value)}")
        return value

    def number(self, key: str) -> float:
        """A finite number."""
        value = self.data[key]
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise self.bad(f"{key} must be a finite number, not {_shown(value)}")
        return float(value)

    def numbers(self, key: str, length: int, *, default: Any = _ABSENT, optional: bool = False) -> Any:
        """A list of ``length`` finite numbers (``None`` too when ``optional``)."""
        value = self._get(key, default)
        if value is None and optional:
            return None
        if not isinstance(value, list) or len(value) != length or any(
                isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) for v in value):
            raise self.bad(f"{key} must be a list of {length} finite numbers{' or null' if optional else ''}, "
                           f"not {_shown(value)}")
        return value

    def flag(self, key: str, *, default: Any = _ABSENT) -> bool:
        value = self._get(key, default)
        if not isinstance(value, bool):
            raise self.bad(f"{key} must be true or false, not {_shown(value)}")
        return value

    def text(self, key: str, *, default: Any = _ABSENT) -> str:
        value = self._get(key, default)
        if not isinstance(value, str):
            raise self.bad(f"{key} must be text, not {type(value).__name__}")
        return value

    def texts(self, key: str, *, default: Any = _ABSENT) -> tuple[str, ...]:
        value = self._get(key, default)
        if not isinstance(value, list | tuple) or not all(isinstance(v, str) for v in value):
            raise self.bad(f"{key} must be a list of text")
        return tuple(value)

    def integers(self, key: str, *, default: Any = _ABSENT) -> list[int]:
        value = self._get(key, default)
        if not isinstance(value, list) or any(isinstance(v, bool) or not isinstance(v, int) for v in value):
            raise self.bad(f"{key} must be a list of whole numbers")
        return list(value)

    def items(self, key: str, *, default: Any = _ABSENT) -> list[Any]:
        value = self._get(key, default)
        if not isinstance(value, list):
            raise self.bad(f"{key} must be a list, not {type(value).__name__}")
        return value
