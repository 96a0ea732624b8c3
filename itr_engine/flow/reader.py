"""Reading a flow file's data: every problem collected with its position, not the first only."""

from __future__ import annotations

import string
from typing import Any

from ..errors import Problem
from ..suggest import suggest
from .source import Path, Source
from .spec import Text

__all__ = ["Reader", "typename"]


class Reader:
    """Reads one file's data; appends problems instead of stopping at the first."""

    def __init__(self, source: Source, problems: list[Problem]) -> None:
        self.src = source
        self.problems = problems

    def fail(self, path: Path, message: str, *, key: bool = False, offset: int = 0) -> None:
        self.problems.append(self.src.problem(path, message, key=key, offset=offset))

    def mapping(self, value: Any, path: Path, what: str, allowed: tuple[str, ...]) -> dict[str, Any]:
        if not isinstance(value, dict):
            self.fail(path, f"{what} must be a mapping, got {typename(value)}")
            return {}
        for key in value:
            if key not in allowed:
                self.fail((*path, key), f"unknown key {key!r} in {what}{suggest(key, allowed)}", key=True)
        return value

    def string(self, data: dict[str, Any], key: str, path: Path, *, required: bool = False,
               default: str | None = None, choices: tuple[str, ...] = ()) -> str | None:
        if key not in data:
            if required:
                self.fail(path, f"missing {key!r}")
            return default
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, (str, int)) or str(value).strip() == "":
            self.fail((*path, key), f"{key!r} must be a non-empty string, got {typename(value)}")
            return default
        text = str(value)
        if choices and text not in choices:
            self.fail((*path, key), f"{key!r} must be one of {', '.join(choices)}, got {text!r}"
                      f"{suggest(text, choices)}")
            return default
        return text

    def integer(self, data: dict[str, Any], key: str, path: Path, default: int, low: int, high: int) -> int:
        if key not in data:
            return default
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
            self.fail((*path, key), f"{key!r} must be an integer from {low} to {high}, got {value!r}")
            return default
        return value

    def text(self, value: Any, path: Path, allowed: frozenset[str], locales: set[str]) -> Text | None:
        if isinstance(value, str):
            by_locale = {"": value}
        elif isinstance(value, dict) and value and all(isinstance(v, str) for v in value.values()):
            by_locale = dict(value)
            locales.update(by_locale)
        else:
            self.fail(path, f"a prompt must be text, or a mapping of locale to text; got {typename(value)}")
            return None
        for locale, text in by_locale.items():
            where = (*path, locale) if locale else path
            if not text.strip():
                self.fail(where, "prompt text is empty")
            self.placeholders(text, where, allowed)
        return Text(by_locale, path)

    def placeholders(self, text: str, path: Path, allowed: frozenset[str]) -> None:
        try:
            fields = list(string.Formatter().parse(text))
        except ValueError as exc:
            self.fail(path, f"bad braces in prompt ({exc}); write {{{{ and }}}} for literal braces")
            return
        for _, name, spec, conversion in fields:
            if name is None:
                continue
            if spec or conversion or not name.isidentifier():
                self.fail(path, f"placeholder {{{name}{'!' + conversion if conversion else ''}"
                                f"{':' + spec if spec else ''}}} must be a plain name like {{count}}")
            elif name not in allowed:
                self.fail(path, f"unknown placeholder {{{name}}} (known here: "
                                f"{', '.join(sorted(allowed))}){suggest(name, sorted(allowed))}")


def typename(value: Any) -> str:
    return {dict: "a mapping", list: "a list", str: "text", bool: "true/false", type(None): "nothing"}.get(
        type(value), type(value).__name__)


