"""Serving other robot stacks: the JSON-lines server, its session stores, a Python client.

Names are imported on first use (:mod:`itr_engine.lazy`): the server pulls in asyncio and
the engine, a client needs neither.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy import exports

if TYPE_CHECKING:
    from .client import RESEND as RESEND
    from .client import Client as Client
    from .lines import Limits as Limits
    from .records import DamagedRecord as DamagedRecord
    from .records import Stored as Stored
    from .server import Server as Server
    from .store import MemoryStore as MemoryStore
    from .store import RedisStore as RedisStore
    from .store import SessionStore as SessionStore
    from .store import SQLiteStore as SQLiteStore
    from .store import open_store as open_store
    from .store import sqlite_path as sqlite_path
    from .store import store_scheme as store_scheme
    from .transport import read_token as read_token
    from .transport import serve_stdio as serve_stdio
    from .transport import serve_tcp as serve_tcp
    from .transport import serve_unix as serve_unix

__getattr__, __dir__ = exports(__name__, globals())
