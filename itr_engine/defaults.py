"""Defaults every front end shares (the TUI, ``itr chat``, ``itr serve``), named once, and where
the engine keeps state on this machine.

State follows the XDG base directory specification: ``$XDG_STATE_HOME/itr`` when that
variable holds an absolute path, else ``~/.local/state/itr``. Nothing is ever written to
the current directory unless a command is told so.
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["DEFAULT_DIALOG", "DEFAULT_EXPIRE", "DEFAULT_PERCEPTION", "DETECTION_MIN_SCORE", "DETECTION_NMS_IOU", "IDLE",
           "MAX_CONNECTIONS", "REQUEST_TIMEOUT", "STOP_GRACE", "default_store", "state_dir"]

#: The flow a front end runs when none is named: fewest questions (``--dialog thesis`` gives
#: the thesis method).
DEFAULT_DIALOG = "adaptive"

#: The perception backend used when none is named.
DEFAULT_PERCEPTION = "blocks"

#: A scene from a detector's boxes (``Scene.from_detections``, the ROS node's ``min_score`` and
#: ``nms_iou``): boxes scored below the first are dropped, boxes of one category overlapping by
#: more than the second (intersection over union) are one object.
DETECTION_MIN_SCORE = 0.3
DETECTION_NMS_IOU = 0.5

#: ``itr serve``: seconds one request may take before its client gets a 'timeout' reply, and
#: seconds the requests in progress get to finish when the server is stopped.
REQUEST_TIMEOUT = 30.0
STOP_GRACE = 10.0

#: ``itr serve`` over TCP or a Unix socket: connections kept at once (the process' file limit
#: is commonly 1024, and the store, images and flows need some too), and seconds a connection
#: may go without sending a whole request before it is closed.
MAX_CONNECTIONS = 512
IDLE = 300.0

#: Seconds a stored session may go without an answer before every store forgets it (``itr
#: serve --expire``; 0: never): a dialogue takes minutes, a robot that comes back the next day
#: starts a new one.
DEFAULT_EXPIRE = 86_400.0


def state_dir() -> Path:
    """``$XDG_STATE_HOME/itr`` (if absolute), else ``~/.local/state/itr``; not created here."""
    base = os.environ.get("XDG_STATE_HOME", "")
    root = Path(base) if base and Path(base).is_absolute() else Path.home() / ".local" / "state"
    return root / "itr"


def default_store() -> Path:
    """The SQLite session store ``itr serve`` uses when no ``--store`` is given."""
    return state_dir() / "sessions.db"
