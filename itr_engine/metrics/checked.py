"""Reading a typed value back from its JSON (``WorkloadReport.from_dict`` and its parts): one
JSON object's fields, each checked, every refusal an :class:`~itr_engine.ItrError` that says
where in the document it is (``objects[2].category: level must be 1-5, not 7``).

Keys it does not ask for are left alone: ``itr workload --json`` adds its own
(``predicted_questions``), and a newer server may send more.
"""

from __future__ import annotations

import math
from typing import Any

from ..errors import ItrError

__all__ = ["Fields"]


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

    def integer(self, key: str, low: int | None = None, high: int | None = None) -> int:
        value = self.data[key]
        if isinstance(value, bool) or not isinstance(value, int) or (low is not None and value < low) or \
                (high is not None and value > high):
            span = f" from {low}" if low is not None else ""
            span += f" to {high}" if high is not None else ""
            raise self.bad(f"{key} must be a whole number{span}, not {str(value)[:40]!r}")
        return value

    def number(self, key: str) -> float:
        value = self.data[key]
        if isinstance(value, bool) or not isinstance(value, int | float) or math.isnan(value):
            raise self.bad(f"{key} must be a number, not {str(value)[:40]!r}")
        return float(value)

    def text(self, key: str) -> str:
        value = self.data[key]
        if not isinstance(value, str):
            raise self.bad(f"{key} must be text, not {type(value).__name__}")
        return value

    def texts(self, key: str) -> tuple[str, ...]:
        value = self.data[key]
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise self.bad(f"{key} must be a list of text")
        return tuple(value)

    def items(self, key: str) -> list[Any]:
        value = self.data[key]
        if not isinstance(value, list):
            raise self.bad(f"{key} must be a list, not {type(value).__name__}")
        return value
