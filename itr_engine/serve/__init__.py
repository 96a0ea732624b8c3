"""Serving other robot stacks: the JSON-lines server, its session stores, a Python client.

Names are imported on first use (:mod:`itr_engine.lazy`): the server pulls in asyncio and
the engine, a client needs neither.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy import exports

if TYPE_CHECKING:
    from .client import RESEND, Client
    from .lines import Limits
    from .server import Server
    from .store import MemoryStore, RedisStore, SessionStore, SQLiteStore, open_store
    from .transport import read_token, serve_stdio, serve_tcp, serve_unix

_HOMES = {"Client": "client", "RESEND": "client", "Server": "server", "read_token": "transport",
          "serve_stdio": "transport", "serve_tcp": "transport",
          "serve_unix": "transport",
          "MemoryStore": "store", "RedisStore": "store", "SQLiteStore": "store", "SessionStore": "store",
          "open_store": "store", "Limits": "lines"}

__all__ = ["RESEND", "Client", "Limits", "MemoryStore", "RedisStore", "SQLiteStore", "Server", "SessionStore",
           "open_store", "read_token", "serve_stdio", "serve_tcp", "serve_unix"]

__getattr__, __dir__ = exports(__name__, globals(), _HOMES)
