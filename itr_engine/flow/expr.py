"""A small, safe expression language for transition guards.

``unique``, ``not found``, ``count <= 4 and questions < 10``, ``(yes or unique)``.
Names are guard names (true/false) or numbers the session keeps; literals are
non-negative integers; operators are ``and or not == != < <= > >=`` and
parentheses. Expressions are parsed once when the flow loads into a small tree and
evaluated against a dictionary; nothing is ever passed to ``eval``.
"""

from __future__ import annotations

import operator
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from ..errors import ItrError
from ..suggest import suggest

__all__ = ["Expr", "ExprError", "parse"]

_TOKEN = re.compile(r"\s*(?:(?P<num>\d+)|(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<op><=|>=|==|!=|<|>|\(|\)))")
_COMPARE: dict[str, Callable[[int, int], bool]] = {
    "==": operator.eq, "!=": operator.ne, "<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge,
}
_KEYWORDS = {"and", "or", "not"}
MAX_LENGTH = 200


class ExprError(ItrError):
    """A guard expression is not valid; ``offset`` is the 0-based column in it."""

    def __init__(self, message: str, offset: int) -> None:
        self.offset = offset
        super().__init__(message)


@dataclass(frozen=True)
class Expr:
    """A parsed guard; ``names`` are the guard names and numbers it reads."""

    text: str
    tree: tuple[object, ...]
    names: frozenset[str]

    def evaluate(self, env: Mapping[str, bool | int]) -> bool:
        return bool(_eval(self.tree, env))


def _eval(node: tuple[Any, ...], env: Mapping[str, bool | int]) -> bool | int:
    tag = node[0]
    if tag == "name":
        return int(env[str(node[1])])
    if tag == "num":
        return int(str(node[1]))
    if tag == "not":
        return not _eval(node[1], env)
    if tag == "and":
        return all(_eval(child, env) for child in node[1:])
    if tag == "or":
        return any(_eval(child, env) for child in node[1:])
    left, right = _eval(node[1], env), _eval(node[2], env)
    return _COMPARE[str(tag)](int(left), int(right))


class _Parser:
    def __init__(self, text: str, guards: set[str], numbers: set[str]) -> None:
        self.text = text
        self.guards = guards
        self.numbers = numbers
        self.tokens: list[tuple[str, str, int]] = []
        self.names: set[str] = set()
        pos = 0
        while pos < len(text):
            if text[pos:].strip() == "":
                break
            m = _TOKEN.match(text, pos)
            if not m:
                col = pos + len(text[pos:]) - len(text[pos:].lstrip())
                raise ExprError(f"unexpected character {text[col]!r} in guard {text!r}", col)
            kind = str(m.lastgroup)
            value = m.group(kind)
            start = m.start(kind)
            if kind == "name" and value in _KEYWORDS:
                kind = value
            self.tokens.append((kind, value, start))
            pos = m.end()
        self.i = 0

    def peek(self) -> tuple[str, str, int]:
        return self.tokens[self.i] if self.i < len(self.tokens) else ("end", "", len(self.text))

    def take(self) -> tuple[str, str, int]:
        tok = self.peek()
        self.i += 1
        return tok

    def parse(self) -> tuple[object, ...]:
        if not self.tokens:
            raise ExprError("empty guard", 0)
        tree, typ = self.or_()
        kind, value, pos = self.peek()
        if kind != "end":
            raise ExprError(f"unexpected {value!r} in guard {self.text!r}", pos)
        if typ != "bool":
            raise ExprError(f"guard {self.text!r} is a number, not a condition (compare it: {self.text} > 0)", 0)
        return tree

    def or_(self) -> tuple[tuple[object, ...], str]:
        return self._chain("or", self.and_)

    def and_(self) -> tuple[tuple[object, ...], str]:
        return self._chain("and", self.not_)

    def _chain(self, word: str, sub: Callable[[], tuple[tuple[object, ...], str]]) -> tuple[tuple[object, ...], str]:
        start = self.peek()[2]
        first, typ = sub()
        parts = [first]
        while self.peek()[0] == word:
            self.take()
            nxt, ntyp = sub()
            if "num" in (typ, ntyp):
                raise ExprError(f"'{word}' joins conditions, not numbers", start)
            parts.append(nxt)
        return ((word, *parts), "bool") if len(parts) > 1 else (first, typ)

    def not_(self) -> tuple[tuple[object, ...], str]:
        if self.peek()[0] == "not":
            pos = self.take()[2]
            child, typ = self.not_()
            if typ != "bool":
                raise ExprError("'not' needs a condition, not a number", pos)
            return ("not", child), "bool"
        return self.compare()

    def compare(self) -> tuple[tuple[object, ...], str]:
        left, ltyp = self.atom()
        kind, value, pos = self.peek()
        if kind == "op" and value in _COMPARE:
            self.take()
            right, rtyp = self.atom()
            if ltyp != "num" or rtyp != "num":
                raise ExprError(f"'{value}' compares numbers ({', '.join(sorted(self.numbers))})", pos)
            return (value, left, right), "bool"
        return left, ltyp

    def atom(self) -> tuple[tuple[object, ...], str]:
        kind, value, pos = self.take()
        if kind == "num":
            return ("num", int(value)), "num"
        if kind == "name":
            if value in self.guards:
                self.names.add(value)
                return ("name", value), "bool"
            if value in self.numbers:
                self.names.add(value)
                return ("name", value), "num"
            names = sorted(self.guards | self.numbers)
            raise ExprError(f"unknown guard {value!r} (known here: {', '.join(names)}){suggest(value, names)}", pos)
        if kind == "op" and value == "(":
            inner = self.or_()
            closing = self.take()
            if closing[1] != ")":
                raise ExprError("missing ')'", closing[2])
            return inner
        raise ExprError(f"expected a guard name, number or '(' but found {value or 'the end'!r}", pos)


def parse(text: str, *, guards: set[str], numbers: set[str]) -> Expr:
    """Parse ``text``; names must be among ``guards`` (true/false) or ``numbers``."""
    if len(text) > MAX_LENGTH:
        raise ExprError(f"guard longer than {MAX_LENGTH} characters", 0)
    parser = _Parser(text, guards, numbers)
    tree = parser.parse()
    return Expr(text, tree, frozenset(parser.names))
