"""One exception tree for everything itr_engine raises on purpose.

Every error carries the context a person needs to act on it: the file, line and
column of a flow problem, the state a session was in, the plug-in that failed.
Each class names its JSON-lines protocol error ``code`` (data on the class, read by the
server: no isinstance chain); a few errors carry their own code per instance.

The tree (protocol code in brackets; ``refused`` where a class names none)::

    ItrError [refused]
    ├── FlowError                  a flow file cannot be loaded; .problems, each file:line:col
    │   ├── FlowSyntaxError        not acceptable YAML
    │   └── FlowValidationError    parsed, but the flow it declares is not valid
    ├── ExprError                  a guard expression is not valid; .offset (flow/expr.py)
    ├── FlowRuntimeError           a valid flow reached a state with no way out; .flow, .state
    ├── SceneError [bad_scene]     a malformed scene; .source
    │   └── ImageError [bad_image] an image that cannot be read
    ├── SessionError [session]     finished, bad snapshot, changed flow; .state, .flow_changed
    ├── AnswerError                an answer the session cannot take
    ├── PluginError [plugin]       a plug-in failed to load or raised; .group, .plugin
    ├── LocaleError [locale]       a locale with no words, a locale file that cannot be used; .file, .line, .key
    ├── ScriptError                a scripted conversation went otherwise; .file, .line
    ├── StoreError [store]         a session store cannot be opened, read or written
    │   └── StoreConflict [conflict]  a versioned write lost the race
    └── (coded per instance)
        ├── RequestError           a request the server refuses; .code, .message
        └── ProtocolError          a refusal as a client sees it; .code, .message

``tests/test_public_api.py`` checks that every exception class the package defines is in it.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "AnswerError",
    "CategoriesError",
    "FlowError",
    "FlowRuntimeError",
    "FlowSyntaxError",
    "FlowValidationError",
    "ImageError",
    "ItrError",
    "LocaleError",
    "PluginError",
    "Problem",
    "ProtocolError",
    "RequestError",
    "SceneError",
    "ScriptError",
    "SessionError",
    "StoreConflict",
    "StoreError",
]


class ItrError(Exception):
    """Root of every error itr_engine raises on purpose."""

    #: The protocol's error code for this kind of error (``itr serve`` replies with it).
    code: str = "refused"


@dataclass(frozen=True)
class Problem:
    """One problem in a flow file, with the position it was found at (1-based)."""

    file: str
    line: int
    column: int
    message: str

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}: {self.message}"


class FlowError(ItrError):
    """A flow file cannot be loaded; ``problems`` lists every problem found."""

    def __init__(self, problems: list[Problem]) -> None:
        if not problems:
            raise ValueError("FlowError needs at least one problem")
        self.problems = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))

    @property
    def file(self) -> str:
        return self.problems[0].file

    @property
    def line(self) -> int:
        return self.problems[0].line

    @property
    def column(self) -> int:
        return self.problems[0].column


class FlowSyntaxError(FlowError):
    """The file is not acceptable YAML (bad syntax, forbidden tag, too big, alias bomb)."""


class FlowValidationError(FlowError):
    """The YAML parsed, but the flow it declares is not valid."""


class FlowRuntimeError(ItrError):
    """A valid flow reached a situation it declares no way out of."""

    def __init__(self, message: str, *, flow: str, state: str) -> None:
        self.flow = flow
        self.state = state
        super().__init__(f"flow {flow!r}, state {state!r}: {message}")


class SceneError(ItrError):
    """A scene (JSON or objects) is malformed."""

    code = "bad_scene"

    def __init__(self, message: str, *, source: str | None = None) -> None:
        self.source = source
        super().__init__(f"{source}: {message}" if source else message)


class ImageError(SceneError):
    """An image cannot be read: missing, empty, corrupt, too large, or an unsupported format."""

    code = "bad_image"


class SessionError(ItrError):
    """A session cannot do what was asked (finished, bad snapshot, changed flow).

    ``flow_changed`` is true when a snapshot was refused because its flow has changed since.
    """

    code = "session"

    def __init__(self, message: str, *, state: str | None = None, flow_changed: bool = False) -> None:
        self.state = state
        self.flow_changed = flow_changed
        super().__init__(f"state {state!r}: {message}" if state else message)


class AnswerError(ItrError):
    """An answer was given that the session cannot take (for example after the end)."""


class CategoriesError(ItrError):
    """A categories file (``itr calibrate``'s output, ``--categories FILE``) cannot be used, or a
    calibration cannot be made; ``file`` and ``line`` (0: unknown) say where."""

    code = "bad_categories"

    def __init__(self, message: str, *, file: str, line: int = 0) -> None:
        self.file = file
        self.line = line
        super().__init__(f"{file}:{line}: {message}" if line else f"{file}: {message}")


class LocaleError(ItrError):
    """A locale the engine has no words for (no ``<locale>.yaml``), or a locale file that cannot
    be used; ``file``, ``line`` (0: unknown) and ``key`` (its dotted path, "" for the whole
    file) say where."""

    code = "locale"

    def __init__(self, message: str, *, file: str = "", line: int = 0, key: str = "") -> None:
        self.file = file
        self.line = line
        self.key = key
        where = f"{file}:{line}" if line else file
        super().__init__(": ".join(part for part in (where, key, message) if part))


class PluginError(ItrError):
    """A plug-in could not be loaded or raised; ``plugin`` names it."""

    code = "plugin"

    def __init__(self, message: str, *, group: str, plugin: str) -> None:
        self.group = group
        self.plugin = plugin
        super().__init__(f"plug-in {plugin!r} ({group}): {message}")


class ScriptError(ItrError):
    """A scripted conversation did not go as written."""

    def __init__(self, message: str, *, file: str, line: int = 0, column: int = 0) -> None:
        self.file = file
        self.line = line
        self.column = column
        where = f"{file}:{line}:{column}" if line else file
        super().__init__(f"{where}: {message}")


class StoreError(ItrError):
    """A session store cannot be opened, read or written (protocol code ``store``)."""

    code = "store"


class StoreConflict(StoreError):
    """A write named a version that is no longer the stored one (another server wrote since),
    or created an id that is taken."""

    code = "conflict"


class _Coded(ItrError):
    """An error whose protocol code is given per instance."""

    def __init__(self, code: str, message: str) -> None:
        super().__init__(message)
        self.code = code  # per instance, shadowing the class's
        self.message = message


class RequestError(_Coded):
    """A request the server refuses; ``code`` is stable, ``message`` says what is wrong."""


class ProtocolError(_Coded):
    """The server refused a request (seen by a client); ``code`` is the protocol's error code."""

    def __str__(self) -> str:
        return f"{self.code}: {self.message}"
