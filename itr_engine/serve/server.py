"""The JSON-lines protocol (``itr serve``): one JSON object per line each way, for robot stacks
that are not Python. Every message is documented in ``docs/protocol.md``.

``Server.handle(line)`` turns one request line into one reply line and never raises: bad
JSON, unknown ops, unknown sessions, oversized or deeply nested lines all get an error reply
and the server goes on. Sessions are kept in a :class:`~itr_engine.serve.store.SessionStore`
after every turn, so a server that is killed and started again continues them.
"""

from __future__ import annotations

import base64
import binascii
import json
import re
import threading
from pathlib import Path
from typing import Any

from .. import Engine, Scene, Session
from ..defaults import DEFAULT_DIALOG, DEFAULT_PERCEPTION
from ..errors import ItrError, RequestError
from ..flow.load import packaged_flow
from ..limits import big_call
from ..perception import perceive
from . import views
from .connection import MAX_PER_CONNECTION, Connection
from .sessions import Sessions
from .store import MemoryStore, SessionStore

__all__ = ["MAX_DEPTH", "MAX_LINE", "MAX_PER_CONNECTION", "Connection", "Server", "error_line", "request_id"]

MAX_LINE = 1 << 20  # bytes in one request line (an inline scene of many objects fits)
MAX_DEPTH = 32  # nesting of JSON arrays and objects
OPS = ("ping", "flows", "start", "answer", "prompt", "snapshot", "resume", "close", "perceive", "workload", "view",
       "sessions")
#: Ops answered at once, never waiting for a worker thread (a liveness check), in lines of at most QUICK_LINE bytes.
QUICK_OPS = ("ping",)
QUICK_LINE = 512


_FLOW_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]{0,63}$")


def _packaged_dir() -> Path:
    return packaged_flow("thesis").parent


#: Bytes of an inline image (base64 in the request; a request line is at most MAX_LINE anyway).
MAX_INLINE_IMAGE = 768 * 1024


#: The keys a request may give a scene or an image by.
IMAGE_KEYS = ("scene", "image", "image_data", "camera", "video")


def _white(request: dict[str, Any]) -> tuple[int, int] | None:
    """A request's ``white``: a pixel [x, y] of something white in its image, or none."""
    value = request.get("white")
    if value is None:
        return None
    if not (isinstance(value, list) and len(value) == 2
            and all(isinstance(v, int) and not isinstance(v, bool) and abs(v) < 10**7 for v in value)):
        raise RequestError("bad_request", "'white' is a pixel [x, y] of something white in the image")
    return int(value[0]), int(value[1])


def _inline_image(text: str) -> Any:
    """An image sent inline: base64 of a PNG, JPEG, ... file, decoded and checked like a file."""
    from ..perception import decode_image

    if len(text) > MAX_INLINE_IMAGE * 4 // 3 + 4:
        raise RequestError("too_large", f"an inline image is at most {MAX_INLINE_IMAGE} bytes")
    try:
        data = base64.b64decode(text, validate=True)
    except (binascii.Error, ValueError) as exc:
        raise RequestError("bad_request", f"'image_data' is not base64: {exc}") from exc
    return decode_image(data, "image_data")


def _refuse_constant(name: str) -> Any:
    """``json.loads`` hook: NaN, Infinity and -Infinity are not JSON, so a request holding one is refused."""
    raise RequestError("bad_json", f"{name} is not a JSON number (only finite numbers are)")


def _finite(value: Any) -> bool:
    try:
        json.dumps(value, allow_nan=False)
    except (ValueError, TypeError):
        return False
    return True


def _depth(value: Any, limit: int) -> int:
    """How deep ``value`` nests (a scalar is 1, ``[1]`` is 2), up to the first level past
    ``limit``; only arrays and objects are visited (a scene's numbers are not)."""
    if not isinstance(value, (dict, list)):
        return 1
    stack = [(value, 1)]
    deepest = 1
    while stack:
        v, d = stack.pop()
        children = v.values() if isinstance(v, dict) else v
        if children:
            deepest = max(deepest, d + 1)
            if deepest > limit:
                return deepest
            stack.extend((x, d + 1) for x in children if isinstance(x, (dict, list)))
    return deepest


class Server:
    """The protocol's state: loaded flows, live sessions and the store behind them."""

    def __init__(self, store: SessionStore | None = None, *, default_flow: str = DEFAULT_DIALOG,
                 flow_dirs: list[Path] | None = None, image_dirs: list[Path] | None = None, max_line: int = MAX_LINE,
                 max_depth: int = MAX_DEPTH) -> None:
        self.store = store if store is not None else MemoryStore()
        self.flow_dirs = [Path(d) for d in flow_dirs] if flow_dirs else [_packaged_dir()]
        self.image_dirs = [Path(d).resolve() for d in image_dirs or ()]
        self.default_flow = default_flow
        self.max_line = max_line
        self.max_depth = max_depth
        self._engines: dict[str, Engine] = {}
        self._engines_lock = threading.Lock()
        self.sessions = Sessions(self.store, self.engine)

    # -- one line in, one line out ----------------------------------------------------------
    def handle(self, line: bytes | str, connection: Connection | None = None) -> str:
        """One request line in, one reply line out; ``connection`` counts what one client made."""
        raw = line.encode("utf-8", "replace") if isinstance(line, str) else line
        request_id: Any = None
        try:
            if len(raw) > self.max_line:
                raise RequestError("too_large", f"a request line is at most {self.max_line} bytes, got {len(raw)}")
            try:
                with big_call(len(raw)):
                    request = json.loads(raw, parse_constant=_refuse_constant)
            except (ValueError, UnicodeDecodeError) as exc:  # ValueError: also a 5000-digit number
                raise RequestError("bad_json", f"not JSON: {str(exc)[:160]}") from exc
            except RecursionError as exc:
                raise RequestError("too_deep", f"nested more than {self.max_depth} levels") from exc
            if _depth(request, self.max_depth) > self.max_depth:
                raise RequestError("too_deep", f"nested more than {self.max_depth} levels")
            if not isinstance(request, dict):
                raise RequestError("bad_request", f"a request is a JSON object, got {type(request).__name__}")
            request_id = request.get("id")
            if connection is not None:
                connection.request_id = request_id if _finite(request_id) else None
            op = request.get("op")
            if op not in OPS:
                raise RequestError("unknown_op", f"unknown op {op!r} (known: {', '.join(OPS)})")
            if op in ("start", "resume") and connection is not None:
                connection.new_session(lambda sid: self.store.get(sid) is not None)
            reply = getattr(self, f"_op_{op}")(request)
            if connection is not None and op in ("start", "resume", "close"):
                (connection.closed if op == "close" else connection.opened)(reply["session"])
            reply = {"id": request_id, "ok": True, **reply}
        except ItrError as exc:  # each error class names its protocol code
            reply = {"id": request_id, "error": {"code": exc.code, "message": str(exc)}}
        except Exception as exc:  # a bug must not end the server; it is reported, not hidden
            reply = {"id": request_id, "error": {"code": "internal", "message": f"{type(exc).__name__}: {exc}"}}
        try:  # strict JSON out: NaN and Infinity are not JSON (Node's JSON.parse rejects them)
            return json.dumps(reply, allow_nan=False)
        except ValueError:
            return json.dumps({"id": request_id if _finite(request_id) else None, "error": {
                "code": "bad_request", "message": "the reply would hold a number that is not finite"}})

    def quick(self, line: bytes, connection: Connection | None = None) -> str | None:
        """The reply to a short ``ping`` line, made where it is called (the event loop), so a
        server whose workers are all busy still answers it; ``None`` for any other line."""
        if len(line) > QUICK_LINE or b"ping" not in line:
            return None
        try:
            request = json.loads(line)
        except ValueError:
            return None
        if not isinstance(request, dict) or request.get("op") not in QUICK_OPS:
            return None
        return self.handle(line, connection)

    # -- helpers ------------------------------------------------------------------------------
    def flow_names(self) -> list[str]:
        """The flows a client may name: ``NAME.yaml`` in the server's flow folders."""
        return sorted({p.stem for folder in self.flow_dirs for p in folder.glob("*.yaml")
                       if _FLOW_NAME.fullmatch(p.stem) and p.is_file()})

    def engine(self, flow: str) -> Engine:
        """The engine of the flow a client names. A client names a flow, never a path: only
        ``NAME.yaml`` in the folders the server was started with is loaded, so no request
        can make the server read another file (or echo its lines back in an error)."""
        with self._engines_lock:
            if flow not in self._engines:
                self._engines[flow] = Engine.from_yaml(self._flow_path(flow))
            return self._engines[flow]

    def _flow_path(self, flow: str) -> Path:
        """The file of the flow a client names, if the server serves one of that name."""
        path = next((folder / f"{flow}.yaml" for folder in self.flow_dirs
                     if _FLOW_NAME.fullmatch(flow) and (folder / f"{flow}.yaml").is_file()), None)
        if path is None:
            known = ", ".join(self.flow_names())
            raise RequestError("unknown_flow", f"unknown flow {flow[:64]!r} (known: {known}; a flow is named, "
                               "never given as a path)")
        return path

    def _field(self, request: dict[str, Any], name: str, kind: type | tuple[type, ...]) -> Any:
        if name not in request:
            raise RequestError("bad_request", f"{request.get('op')!r} needs {name!r}")
        value = request[name]
        if not isinstance(value, kind) or (isinstance(value, bool) and kind is not bool):
            raise RequestError("bad_request", f"{name!r} has the wrong type ({type(value).__name__})")
        return value

    def _sid(self, request: dict[str, Any]) -> str:
        return Sessions.check_id(self._field(request, "session", str))

    def _state(self, sid: str, session: Session) -> dict[str, Any]:
        result = session.result
        return {"session": sid, "prompt": session.prompt.to_dict(), "finished": session.finished,
                "result": result.to_dict() if result else None}

    def _scene(self, request: dict[str, Any], frames: list[Any] | None = None) -> Scene:
        """The scene a request gives: inline, perceived from an image, or a detector's output
        (``detections``, with the image to measure colours in, or ``width`` and ``height``);
        the image read is added to ``frames``, if given."""
        sources = [k for k in IMAGE_KEYS if k in request]
        if "detections" in request:
            return self._detected(request, sources, frames)
        if len(sources) != 1:
            raise RequestError("bad_request", "give exactly one of 'scene', 'image', 'image_data', 'camera' or "
                               "'video' (or 'detections')")
        key = sources[0]
        if key == "scene":
            return Scene.from_dict(request[key], source="request")
        ref = self._picture(request, key)
        if frames is not None:  # read once: perceived, and kept (a camera's next frame would differ)
            from ..perception import load_frame

            ref = load_frame(ref, frame=-1 if key == "video" else None)
            frames.append(ref)
        return perceive(ref, backend=str(request.get("backend", DEFAULT_PERCEPTION)),
                        frame=-1 if key == "video" else None,  # a video gives its latest frame
                        white=_white(request))

    def _picture(self, request: dict[str, Any], key: str) -> Any:
        """What ``perceive`` reads for the image key ``key``: an array, an allowed path, a camera."""
        value = request[key]
        if key == "camera":
            if not isinstance(value, int) or isinstance(value, bool):
                raise RequestError("bad_request", "'camera' is a camera index (0, 1, ...)")
            return value
        if not isinstance(value, str):
            raise RequestError("bad_request", f"{key!r} is a {'base64 string' if key == 'image_data' else 'file path'}")
        return _inline_image(value) if key == "image_data" else self._allowed(value)

    def _detected(self, request: dict[str, Any], sources: list[str], frames: list[Any] | None = None) -> Scene:
        data, labels = request["detections"], request.get("labels")
        if not isinstance(data, (dict, list)) or not isinstance(labels, (dict, list, type(None))):
            raise RequestError("bad_request", "'detections' is a vision_msgs/Detection2DArray or a list of COCO "
                               "results, inline; 'labels' a list of {id, name} or a mapping of id to name")
        if sources == ["scene"] or len(sources) > 1:
            raise RequestError("bad_request", "give 'detections' with at most one image ('image', 'image_data', "
                               "'camera' or 'video'), or with 'width' and 'height'")
        picture = None
        if sources:
            from ..perception import load_frame

            picture = load_frame(self._picture(request, sources[0]), frame=-1 if sources[0] == "video" else None)
            if frames is not None:
                frames.append(picture)
        size = {k: self._field(request, k, int) for k in ("width", "height") if k in request}
        return Scene.from_detections(data, labels, picture, **size, min_score=request.get("min_score"),
                                     nms_iou=request.get("nms"), source="request")

    def _allowed(self, value: str) -> str:
        """A client's image or video path, if it lies in one of the server's ``--images`` folders
        (a relative path is taken from each folder in turn; ``..`` or a symbolic link that leads
        out of them is refused). Every other path gets the same answer, whether it exists or
        not, so a client learns nothing about the server's files."""
        try:
            given = Path(value)
            tries = [given.resolve()] if given.is_absolute() else [(root / given).resolve() for root in self.image_dirs]
            inside = [p for p in tries if any(p.is_relative_to(root) for root in self.image_dirs)]
        except (OSError, ValueError, RuntimeError):  # (RuntimeError: a symbolic link loop)
            inside = []
        if not inside:
            roots = ", ".join(str(r) for r in self.image_dirs) or "none were given"
            raise RequestError("bad_image", f"images are read only from the server's --images folders ({roots}), "
                               "by a path inside one or relative to one, or sent inline as 'image_data' (base64)")
        return str(next((p for p in inside if p.exists()), inside[0]))

    # -- ops ----------------------------------------------------------------------------------
    def _op_ping(self, request: dict[str, Any]) -> dict[str, Any]:
        return {"pong": True, "sessions": self.sessions.live_count()}

    def _op_flows(self, request: dict[str, Any]) -> dict[str, Any]:
        return {"flows": self.flow_names()}

    def _op_start(self, request: dict[str, Any]) -> dict[str, Any]:
        flow = str(request.get("flow", self.default_flow))
        engine = self.engine(flow)
        frames: list[Any] = []
        scene = self.sessions.share(self._scene(request, frames))  # (one Scene for all sessions on it)
        prior = request.get("prior")
        if prior is not None and not isinstance(prior, dict):
            raise RequestError("bad_request", "'prior' maps object ids to weights")
        session = engine.start(scene, locale=request.get("locale"), prior=prior)
        kept = {"frame": views.frame_record(frames[0])} if frames else None  # for 'view'
        return self._state(self.sessions.create(flow, session, extra=kept), session)

    def _op_answer(self, request: dict[str, Any]) -> dict[str, Any]:
        sid = self._sid(request)
        text = self._field(request, "text", str)
        turn = request.get("turn")
        if turn is not None and (isinstance(turn, bool) or not isinstance(turn, int) or not 1 <= turn <= 10**9):
            raise RequestError("bad_request", "'turn' is the number of the answer (1 for the first)")
        with self.sessions.locked(sid):
            return self.sessions.answer(sid, text, turn, self._state)

    def _op_prompt(self, request: dict[str, Any]) -> dict[str, Any]:
        sid = self._sid(request)
        with self.sessions.locked(sid):
            live, record = self.sessions.current(sid)
            return {**self._state(sid, live.session), "turn": int(record.get("turns", 0))}

    def _op_snapshot(self, request: dict[str, Any]) -> dict[str, Any]:
        sid = self._sid(request)
        with self.sessions.locked(sid):
            live, _ = self.sessions.current(sid)
            return {"session": sid, "flow": live.flow, "snapshot": live.session.to_dict()}

    def _op_resume(self, request: dict[str, Any]) -> dict[str, Any]:
        snapshot = self._field(request, "snapshot", dict)
        flow = str(request.get("flow", snapshot.get("flow", self.default_flow)))
        sid = Sessions.check_id(request["session"]) if request.get("session") is not None else None
        live = self.sessions.revive({"flow": flow, "snapshot": snapshot})
        sid = self.sessions.create(flow, live.session, sid)
        return self._state(sid, live.session)

    def _op_close(self, request: dict[str, Any]) -> dict[str, Any]:
        sid = self._sid(request)
        with self.sessions.locked(sid):
            self.sessions.close(sid)
        return {"session": sid, "closed": True}

    def costly(self, request: dict[str, Any]) -> bool:
        """Whether a request, light by its line, is heavy by what it names (:func:`.views.costly`)."""
        return views.costly(self, request)

    def _op_view(self, request: dict[str, Any]) -> dict[str, Any]:
        return views.op_view(self, request)

    def _op_sessions(self, request: dict[str, Any]) -> dict[str, Any]:
        return views.op_sessions(self, request)

    def _op_perceive(self, request: dict[str, Any]) -> dict[str, Any]:
        self._flow_path(str(request.get("flow", self.default_flow)))  # a flow named must be one served
        return {"scene": self._scene(request).to_dict()}

    def _op_workload(self, request: dict[str, Any]) -> dict[str, Any]:
        from ..metrics import scene_workload

        self._flow_path(str(request.get("flow", self.default_flow)))  # a flow named must be one served
        names = request.get("attributes", ["shape", "color"])
        if not isinstance(names, list) or not 1 <= len(names) <= 32 or not all(
                isinstance(a, str) and a.replace("_", "a").isalnum() and len(a) <= 32 for a in names):
            raise RequestError("bad_request", "'attributes' is a list of attribute names (default shape, color)")
        return {"workload": scene_workload(self._scene(request), tuple(a.lower() for a in names))}


def request_id(line: bytes) -> Any:
    """The ``id`` of a request line, if it has a usable one (for a reply the server makes itself)."""
    try:
        data = json.loads(line, parse_constant=_refuse_constant)
    except (ValueError, RequestError, RecursionError):
        return None
    rid = data.get("id") if isinstance(data, dict) else None
    return rid if isinstance(rid, (str, int)) and not isinstance(rid, bool) and _finite(rid) else None


def error_line(rid: Any, code: str, message: str) -> str:
    """A reply line the transport makes (a time limit, an oversized line)."""
    return json.dumps({"id": rid, "error": {"code": code, "message": message}})
