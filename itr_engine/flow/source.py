"""Safe YAML loading with source positions.

Flow files may come from people we do not trust, so nothing here constructs a
Python object from a tag: the text is *composed* into PyYAML's node graph (no
construction), then walked by hand into plain ``dict``/``list``/scalars, with the
line and column of every key and value kept beside the data. Only the core tags
(str, int, float, bool, null, map, seq) are accepted; the text has a size limit,
the walk has a node budget (so ``&a [*a, *a, ...]`` alias bombs stop early) and a
depth limit. Booleans follow YAML 1.2 (``true``/``false`` only), so ``yes``/``no``
stay strings: they are guard names in flows.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from ..errors import FlowSyntaxError, Problem
from ..yaml12 import Yaml12Loader as _Loader

__all__ = ["MAX_BYTES", "MAX_DEPTH", "MAX_NODES", "Path", "Source", "load_source"]

MAX_BYTES = 256 * 1024
MAX_NODES = 20_000
MAX_DEPTH = 40
#: Characters of a number in a flow (a 5000-digit one cannot even be turned into text).
MAX_NUMBER = 32

Path = tuple[str | int, ...]

_CORE = "tag:yaml.org,2002:"
_SCALAR_TAGS = {f"{_CORE}{t}" for t in ("str", "int", "float", "bool", "null")}


@dataclass
class Source:
    """Plain data parsed from a YAML file, with the position of every part of it."""

    file: str
    data: Any
    values: dict[Path, tuple[int, int]] = field(default_factory=dict)
    keys: dict[Path, tuple[int, int]] = field(default_factory=dict)

    def at(self, path: Path, *, key: bool = False) -> tuple[int, int]:
        """(line, column), 1-based, of the value (or key) at ``path``, or of its nearest parent."""
        p = tuple(path)
        while True:
            table = self.keys if key else self.values
            if p in table:
                return table[p]
            if key and p in self.values:
                return self.values[p]
            if not p:
                return (1, 1)
            p = p[:-1]

    def problem(self, path: Path, message: str, *, key: bool = False, offset: int = 0) -> Problem:
        line, col = self.at(path, key=key)
        return Problem(self.file, line, col + offset, message)


def _pos(node: Node) -> tuple[int, int]:
    return (node.start_mark.line + 1, node.start_mark.column + 1)


class _Walker:
    def __init__(self, source: Source) -> None:
        self.source = source
        self.problems: list[Problem] = []
        self.nodes = 0
        self.active: set[int] = set()
        self.constructor = yaml.constructor.SafeConstructor()

    def fail(self, node: Node, message: str) -> None:
        line, col = _pos(node)
        self.problems.append(Problem(self.source.file, line, col, message))

    def walk(self, node: Node, path: Path, depth: int) -> Any:
        self.nodes += 1
        if self.nodes > MAX_NODES:
            raise _Budget(node)
        self.source.values.setdefault(path, _pos(node))
        if depth > MAX_DEPTH:
            self.fail(node, f"nesting deeper than {MAX_DEPTH} levels")
            return None
        if id(node) in self.active:
            self.fail(node, "recursive alias (a node that contains itself)")
            return None
        if isinstance(node, ScalarNode):
            return self.scalar(node)
        self.active.add(id(node))
        try:
            if isinstance(node, SequenceNode):
                if node.tag != f"{_CORE}seq":
                    self.fail(node, f"tag {node.tag!r} is not allowed (only plain YAML data)")
                    return None
                return [self.walk(child, (*path, i), depth + 1) for i, child in enumerate(node.value)]
            assert isinstance(node, MappingNode)
            return self.mapping(node, path, depth)
        finally:
            self.active.discard(id(node))

    def scalar(self, node: ScalarNode) -> Any:
        if node.tag == f"{_CORE}timestamp":
            return node.value
        if node.tag not in _SCALAR_TAGS:
            self.fail(node, f"tag {node.tag!r} is not allowed (only plain YAML data)")
            return None
        if node.tag == f"{_CORE}bool":
            return node.value.lower() == "true"
        if node.tag in (f"{_CORE}int", f"{_CORE}float") and len(node.value) > MAX_NUMBER:
            self.fail(node, f"a number of {len(node.value)} characters (at most {MAX_NUMBER})")
            return None
        return self.constructor.construct_object(node)

    def mapping(self, node: MappingNode, path: Path, depth: int) -> dict[str, Any] | None:
        if node.tag != f"{_CORE}map":
            self.fail(node, f"tag {node.tag!r} is not allowed (only plain YAML data)")
            return None
        out: dict[str, Any] = {}
        for key_node, value_node in node.value:
            if not isinstance(key_node, ScalarNode) or key_node.tag == f"{_CORE}merge":
                self.fail(key_node, "keys must be plain words (no merge keys, lists or maps as keys)")
                continue
            key = key_node.value
            if key in out:
                self.fail(key_node, f"duplicate key {key!r}")
                continue
            self.source.keys[(*path, key)] = _pos(key_node)
            out[key] = self.walk(value_node, (*path, key), depth + 1)
        return out


#: PyYAML's complaints in words a flow author understands: (part of PyYAML's message, what
#: probably happened, whether the opening mark (``context``) is where to look).
_YAML_HINTS: tuple[tuple[str, str, bool], ...] = (
    ("mapping values are not allowed here", "a ':' where no key can start: this line is probably indented "
     "further than the key above it (keys of one mapping line up), or a value holds ': ' and needs quotes", False),
    ("could not find expected ':'", "a line that is not 'key: value': a ':' is missing, or the line is indented "
     "differently from the keys around it", False),
    ("found character '\\t' that cannot start any token", "a tab character: YAML indents with spaces only", False),
    ("found unexpected end of stream", "a quote that is never closed (it opens here)", True),
    ("expected <block end>", "this line's indentation does not match the lines above it (a list item '- ' and a "
     "key mixed at one level, or a key indented less than its siblings)", False),
    ("did not find expected key", "this line's indentation does not match the keys above it (or a list item "
     "'- ' stands where a key was expected)", False),
    ("did not find expected '-' indicator", "the items of this list do not line up", False),
    ("found undefined alias", "a '*name' alias with no '&name' anchor before it", False),
)


def _syntax_problem(file: str, exc: yaml.MarkedYAMLError) -> Problem:
    """One problem for a YAML syntax error: where, what probably happened, and PyYAML's words."""
    raw = " ".join(part for part in (exc.context, exc.problem) if part)
    hint = next(((h, ctx) for fragment, h, ctx in _YAML_HINTS if fragment in raw), None)
    mark = (exc.context_mark if hint and hint[1] else None) or exc.problem_mark or exc.context_mark
    line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
    text = f"{hint[0]} (YAML: {raw})" if hint else f"YAML syntax: {raw}"
    return Problem(file, line, col, text)


class _Budget(Exception):
    def __init__(self, node: Node) -> None:
        self.node = node


def load_source(text: str | bytes, file: str, *, documents: bool = False) -> Source:
    """Parse YAML ``text`` (from ``file``, for messages) into a :class:`Source`. With
    ``documents``, the text may be a stream of documents separated by ``---``: the data is
    then the list of them (document ``i`` at path ``(i, ...)``)."""
    size = len(text.encode("utf-8") if isinstance(text, str) else text)
    if size > MAX_BYTES:
        raise FlowSyntaxError([Problem(file, 1, 1, f"file is {size} bytes; the limit is {MAX_BYTES}")])
    if isinstance(text, bytes):
        try:
            text = text.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise FlowSyntaxError([Problem(file, 1, exc.start + 1, "file is not UTF-8 text")]) from exc
    source = Source(file, None)
    loader: _Loader | None = None
    try:
        loader = _Loader(text)
        node: Node | None
        if documents:
            nodes: list[Node] = []
            while loader.check_node():
                doc = loader.get_node()
                if doc is not None:
                    nodes.append(doc)
            node = SequenceNode(f"{_CORE}seq", nodes, nodes[0].start_mark, nodes[-1].end_mark) if nodes else None
        else:
            node = loader.get_single_node()
    except yaml.reader.ReaderError as exc:
        before = text[: exc.position]
        line, col = before.count("\n") + 1, len(before) - (before.rfind("\n") + 1) + 1
        raise FlowSyntaxError([Problem(file, line, col, f"character {exc.character!r} is not allowed in YAML "
                                                        "(control characters)")]) from exc
    except yaml.MarkedYAMLError as exc:
        raise FlowSyntaxError([_syntax_problem(file, exc)]) from exc
    except yaml.YAMLError as exc:
        raise FlowSyntaxError([Problem(file, 1, 1, f"YAML syntax: {exc}")]) from exc
    except RecursionError as exc:
        raise FlowSyntaxError([Problem(file, 1, 1, "nesting too deep to parse")]) from exc
    finally:
        if loader is not None:
            loader.dispose()
    if node is None:
        raise FlowSyntaxError([Problem(file, 1, 1, "file is empty")])
    walker = _Walker(source)
    try:
        source.data = walker.walk(node, (), 0)
    except _Budget as exc:
        line, col = _pos(exc.node)
        raise FlowSyntaxError([Problem(file, line, col,
                                       f"more than {MAX_NODES} YAML nodes once aliases are expanded "
                                       "(alias bomb?)")]) from None
    if walker.problems:
        raise FlowSyntaxError(walker.problems)
    return source
