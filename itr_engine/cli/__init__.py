"""The ``itr`` command: a front end apart from the core, one module per command group.

:mod:`.main` builds the parser from each group's ``add_commands`` and dispatches by
``set_defaults(func=...)``; the groups import the engine only inside their commands, so
``itr --help`` loads neither OpenCV nor the engine.
"""

from __future__ import annotations

from .main import main

__all__ = ["main"]
