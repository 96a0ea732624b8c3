"""Front ends use the core through its public API only (docs/api.md).

Each front end (the Textual app ``itr_tui/``, the command line ``itr_engine/cli/``, the
JSON-lines server ``itr_engine/serve/``, the ROS node ``itr_engine/ros/``) may import its own
modules, the public modules of the core (:data:`PUBLIC`) and the few core modules pinned for it
in :data:`PINNED`, each with the reason it is not behind the public API. Every import counts:
at the top, under ``TYPE_CHECKING`` and inside functions (read with ``ast``, never imported).
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

import pytest

from .helpers import ROOT

#: The core's public modules: the package and its public subpackages' ``__init__``
#: (each a lazy table of names), the exception tree, the defaults every front end shares and the
#: plug-in registry (its groups, ``Registry``; docs/plugins.md).
PUBLIC = frozenset({
    "itr_engine", "itr_engine.errors", "itr_engine.defaults", "itr_engine.plugins", "itr_engine.metrics",
    "itr_engine.perception",
    "itr_engine.policies", "itr_engine.reference", "itr_engine.inquiry", "itr_engine.serve", "itr_engine.ros",
})

#: Where each front end lives: (folder, its own package).
FRONT_ENDS = {
    "tui": ("itr_tui", "itr_tui"),
    "cli": ("itr_engine/cli", "itr_engine.cli"),
    "serve": ("itr_engine/serve", "itr_engine.serve"),
    "ros": ("itr_engine/ros", "itr_engine.ros"),
}

#: Core modules a front end may import beyond :data:`PUBLIC`, and why. Keep it short: a name a
#: front end needs belongs in the public API (docs/api.md says how to add one).
PINNED: dict[str, dict[str, str]] = {
    "tui": {},
    "ros": {
        "itr_engine.lazy": "the package's lazy __init__ table",
    },
    "serve": {
        "itr_engine.lazy": "the package's lazy __init__ table",
        "itr_engine.limits": "a request's time limit and share of image memory: the server's own machinery, "
                             "checked inside the engine's long loops",
        "itr_engine.phrases": "the sentences the server says in a session's locale (a session expired)",
        "itr_engine.flow.load": "the packaged flows the server lists (op 'flows')",
    },
    "cli": {
        "itr_engine.bench": "the benchmarks behind 'itr bench' (never imported by the engine)",
        "itr_engine.flow.load": "'itr flows check' reads a flow file with its positioned errors",
        "itr_engine.flow.graph": "'itr flows graph' draws a flow as Mermaid",
        "itr_engine.perception.generate": "'itr generate': the thesis' figure scenes and the scene colours",
        "itr_engine.progress": "the progress line of a long command",
        "itr_engine.phrases": "'itr chat' says its result in the session's locale ('3 questions')",
        "itr_engine.conversations": "'itr chat --script': the conversation transcripts",
        "itr_engine.serve.workers": "'itr serve' waits for the requests still at work when it stops",
    },
}


def _module_of(path: Path) -> str:
    rel = path.relative_to(ROOT).with_suffix("")
    parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
    return ".".join(parts)


def _imports(path: Path, source: str | None = None) -> Iterator[tuple[int, str]]:
    """(line, absolute module) of every import in ``path`` (read, or ``source``): ``from X import
    name`` counts X, and X.name when that is a module of its own (``from itr_engine import defaults``)."""
    here = _module_of(path)
    package = here if path.name == "__init__.py" else here.rpartition(".")[0]
    tree = ast.parse(source if source is not None else path.read_text("utf-8"), str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node.lineno, alias.name
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                module = ".".join([*base, *([node.module] if node.module else [])])
            else:
                module = node.module or ""
            yield node.lineno, module
            for alias in node.names:
                sub = ROOT.joinpath(*f"{module}.{alias.name}".split("."))
                if sub.with_suffix(".py").is_file() or (sub / "__init__.py").is_file():
                    yield node.lineno, f"{module}.{alias.name}"


def _core_imports(front: str) -> Iterator[tuple[str, int, str]]:
    folder, own = FRONT_ENDS[front]
    for path in sorted((ROOT / folder).rglob("*.py")):
        for line, module in _imports(path):
            if module.split(".")[0] != "itr_engine" or module == own or module.startswith(own + "."):
                continue
            yield str(path.relative_to(ROOT)), line, module


def _allowed(front: str, module: str) -> bool:
    return module in PUBLIC or any(module == m or module.startswith(m + ".") for m in PINNED[front])


@pytest.mark.parametrize("front", sorted(FRONT_ENDS))
def test_a_front_end_imports_only_the_public_api(front: str) -> None:
    private = [f"{path}:{line} imports {module}" for path, line, module in _core_imports(front)
               if not _allowed(front, module)]
    assert not private, (
        f"the {front} front end imports private modules of the core:\n  " + "\n  ".join(private) +
        "\nUse the public API (itr_engine, its subpackages' __init__, itr_engine.errors). If it lacks what you "
        "need, export the name in the package's __init__ (a 'from .module import name as name' line in its "
        "TYPE_CHECKING block), document it in docs/api.md and pin it in tests/test_public_api.py; only machinery "
        f"no other program should use goes in PINNED[{front!r}] here, with the reason.")


@pytest.mark.parametrize("front", sorted(FRONT_ENDS))
def test_every_pinned_module_is_still_used(front: str) -> None:
    """The pinned list shrinks when a front end stops needing a module (it never just grows)."""
    used = {module for _, _, module in _core_imports(front)}
    stale = [m for m in PINNED[front] if not any(u == m or u.startswith(m + ".") for u in used)]
    assert not stale, f"PINNED[{front!r}] lists modules the {front} front end no longer imports: {stale}"


def test_the_check_sees_every_kind_of_import() -> None:
    """A private import at the top, under TYPE_CHECKING, inside a function or relative is found."""
    source = ("from typing import TYPE_CHECKING\nfrom itr_engine.defaults import DEFAULT_DIALOG\n"
              "if TYPE_CHECKING:\n    from itr_engine.session import Session\n"
              "def f():\n    from itr_engine.answers import hear_command\n    import itr_engine.scene\n"
              "from itr_engine import Engine, defaults\nfrom ..metrics import report\nfrom .. import sources\n")
    found = {m for _, m in _imports(ROOT / "itr_engine" / "ros" / "probe.py", source)}
    assert {"itr_engine.defaults", "itr_engine.session", "itr_engine.answers", "itr_engine.scene",
            "itr_engine.metrics", "itr_engine.metrics.report", "itr_engine.sources"} <= found
    private = {m for m in found if m.startswith("itr_engine") and not _allowed("ros", m)}
    assert private == {"itr_engine.session", "itr_engine.answers", "itr_engine.scene", "itr_engine.metrics.report",
                       "itr_engine.sources"}
