"""A Python client of the JSON-lines protocol: over TCP, or to an ``itr serve --stdio`` child."""

from __future__ import annotations

import itertools
import json
import socket
import subprocess
from collections.abc import Sequence
from typing import IO, Any

from ..errors import ProtocolError

__all__ = ["RESEND", "Client", "ProtocolError"]

#: Error codes after which a request may be sent again as it was, to this server or another:
#: nothing was applied (``closed``: the connection went; ``stopping``: the server is stopping;
#: ``store``: the store refused or could not be reached), or a ``turn`` makes the resent answer
#: apply once (``conflict``, ``timeout``, ``store_unknown``: it may have been applied; resend
#: an answer only with its ``turn``).
RESEND = frozenset({"closed", "store", "store_unknown", "conflict", "timeout", "stopping"})


class Client:
    """``Client.connect(port)`` or ``Client.spawn()``; then ``request(op, **fields)``."""

    def __init__(self, reader: IO[str], writer: IO[str], *, closer: Any = None) -> None:
        self._reader = reader
        self._writer = writer
        self._closer = closer
        self._ids = itertools.count(1)
        #: the ``itr serve --stdio`` child of a spawned client
        self.process: subprocess.Popen[str] | None = None

    @classmethod
    def connect(cls, port: int, host: str = "127.0.0.1", *, timeout: float = 30.0, token: str | None = None
                ) -> Client:
        """A client over TCP; ``token`` for a server started with ``--token-file``."""
        return cls._over(socket.create_connection((host, port), timeout=timeout), token)

    @classmethod
    def connect_unix(cls, path: str, *, timeout: float = 30.0, token: str | None = None) -> Client:
        """A client over the Unix-domain socket of ``itr serve --unix PATH``."""
        sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        sock.settimeout(timeout)
        sock.connect(path)
        return cls._over(sock, token)

    @classmethod
    def _over(cls, sock: socket.socket, token: str | None) -> Client:
        stream = sock.makefile("rw", encoding="utf-8", newline="\n")

        def close() -> None:
            stream.close()
            sock.close()

        client = cls(stream, stream, closer=close)
        if token is not None:
            try:
                client.request("auth", token=token)
            except BaseException:
                client.close()
                raise
        return client

    @classmethod
    def spawn(cls, args: Sequence[str] = ("itr", "serve", "--stdio")) -> Client:
        proc = subprocess.Popen(list(args), stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)
        assert proc.stdin is not None and proc.stdout is not None

        def close() -> None:
            assert proc.stdin is not None and proc.stdout is not None
            proc.stdin.close()
            proc.wait(timeout=30)
            proc.stdout.close()

        client = cls(proc.stdout, proc.stdin, closer=close)
        client.process = proc
        return client

    def send_raw(self, line: str) -> dict[str, Any]:
        """Send one line as it is (for tests of bad requests); the reply, parsed."""
        self._writer.write(line.rstrip("\n") + "\n")
        self._writer.flush()
        reply = self._reader.readline()
        if not reply:
            raise ProtocolError("closed", "the server closed the connection")
        data: dict[str, Any] = json.loads(reply)
        return data

    def send_many(self, lines: Sequence[str]) -> list[dict[str, Any]]:
        """Send several lines before reading their replies (pipelining); the replies, in order."""
        self._writer.write("".join(line.rstrip("\n") + "\n" for line in lines))
        self._writer.flush()
        replies = []
        for _ in lines:
            reply = self._reader.readline()
            if not reply:
                raise ProtocolError("closed", "the server closed the connection")
            replies.append(json.loads(reply))
        return replies

    def request(self, op: str, **fields: Any) -> dict[str, Any]:
        """One request; the reply, or a :class:`ProtocolError` if the server refused it."""
        rid = next(self._ids)
        reply = self.send_raw(json.dumps({"op": op, "id": rid, **fields}))
        if "error" in reply:
            raise ProtocolError(reply["error"]["code"], reply["error"]["message"])
        if reply.get("id") != rid:
            raise ProtocolError("out_of_order", f"reply {reply.get('id')} to request {rid}")
        return reply

    def close(self) -> None:
        if self._closer is not None:
            self._closer()
            self._closer = None

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
