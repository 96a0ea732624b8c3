"""Serving other robot stacks: the JSON-lines server, its session stores, a Python client.

Names are imported on first use (:mod:`itr_engine.lazy`): the server pulls in asyncio and
the engine, a client needs neither.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy import exports

if TYPE_CHECKING:
    from .client import Client
    from .server import Server, serve_stdio, serve_tcp
    from .store import MemoryStore, RedisStore, SessionStore, SQLiteStore, open_store

_HOMES = {"Client": "client", "Server": "server", "serve_stdio": "server", "serve_tcp": "server",
          "MemoryStore": "store", "RedisStore": "store", "SQLiteStore": "store", "SessionStore": "store",
          "open_store": "store"}

__all__ = ["Client", "MemoryStore", "RedisStore", "SQLiteStore", "Server", "SessionStore", "open_store",
           "serve_stdio", "serve_tcp"]

__getattr__, __dir__ = exports(__name__, globals(), _HOMES)
