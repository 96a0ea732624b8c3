"""The ROS node's state, without ROS: the latest frames and detections, the running dialogue,
and the messages each event makes (``(topic, payload)`` pairs the node publishes).

Dialogues run through the JSON-lines protocol's :class:`~itr_engine.serve.Server` in this
process, so the prompt and result objects are the protocol's, every turn is written to the
session store before it is published, and an answer is applied once (its ``turn`` is named).
The store also keeps which session this node is running (a record under :func:`pointer_id`):
a node started again on the same store takes the dialogue up where it was and publishes its
prompt again. Nothing here raises but :class:`~itr_engine.errors.ItrError`; the node turns
each into one ``error`` message (or a ``start`` that says why not).
"""

from __future__ import annotations

import json
import re
import time
from collections import deque
from dataclasses import dataclass
from typing import Any

from .. import Scene
from ..defaults import DEFAULT_DIALOG, DEFAULT_PERCEPTION, DETECTION_MIN_SCORE, DETECTION_NMS_IOU
from ..errors import RequestError
from ..serve import Server, SessionStore
from . import payloads
from .payloads import Stamp

__all__ = ["FRAMES_KEPT", "Dialogue", "Out", "Settings", "pointer_id"]

#: Frames kept to match detections to by stamp (a detector's boxes arrive after their frame):
#: this many at most, and at most FRAMES_BYTES of pixels (the oldest go first).
FRAMES_KEPT = 30
FRAMES_BYTES = 256 * 2**20
#: The answer a ``cancel`` gives: every locale hears it as "quit", so the flow ends ``abandoned``.
QUIT = "quit"
#: A scene goes to the protocol inline; the line holds it whole (contours and all).
MAX_LINE = 256 * 2**20

Out = tuple[str, dict[str, Any]]


@dataclass(frozen=True)
class Settings:
    """The node's parameters (docs/ros.md)."""

    flow: str = DEFAULT_DIALOG
    locale: str = ""  # the flow's own when empty
    policy: str = ""  # the flow's own when empty
    backend: str = DEFAULT_PERCEPTION
    min_score: float = DETECTION_MIN_SCORE
    nms: float = DETECTION_NMS_IOU
    #: seconds detections may lag the latest frame (by stamps; without them, since they came) and
    #: still be used: older ones are a detector's that stopped, and the frame is perceived alone
    max_lag: float = 1.0


def pointer_id(node: str) -> str:
    """The store key under which the node ``node`` (its full name, ``/itr/itr``) keeps its session."""
    return "ros-" + (re.sub(r"[^A-Za-z0-9_-]", "_", node.strip("/")) or "node")[:56]


@dataclass
class _Running:
    sid: str
    turn: int
    scene: Scene


class Dialogue:
    """One node's dialogues (see the module's docstring)."""

    def __init__(self, store: SessionStore, settings: Settings, *, node: str = "/itr/itr") -> None:
        self.settings = settings
        self.server = Server(store, default_flow=settings.flow, max_line=MAX_LINE)
        self.engine = self.server.engine(settings.flow)  # an unknown flow fails here, at the node's start
        if settings.policy:
            self.engine.use_policy(settings.policy)
        self._pointer = pointer_id(node)
        self._frames: deque[tuple[Stamp | None, Any]] = deque(maxlen=FRAMES_KEPT)
        self._detections: tuple[Any, Stamp | None, float] | None = None  # parsed, stamp, when it came
        self.running: _Running | None = None

    # -- the protocol, in this process ---------------------------------------------------------
    def _ask(self, **request: Any) -> dict[str, Any]:
        reply: dict[str, Any] = json.loads(self.server.handle(payloads.dumps({"id": 0, **request})))
        if "error" in reply:
            raise RequestError(reply["error"]["code"], reply["error"]["message"])
        return reply

    # -- what comes in -------------------------------------------------------------------------
    def frame(self, image: Any, stamp: Stamp | None = None) -> None:
        """A camera frame (BGR) and its stamp; the latest few are kept."""
        self._frames.append((stamp, image))
        while len(self._frames) > 1 and sum(f[1].nbytes for f in self._frames) > FRAMES_BYTES:
            self._frames.popleft()

    def detections(self, text: str) -> None:
        """A ``detections/json`` message: checked now (a bad one is an error now, not at ``start``)."""
        self._detections = (*payloads.read_detections_json(text), time.monotonic())

    def detections_typed(self, data: dict[str, Any]) -> None:
        """A typed vision_msgs/Detection2DArray, as the JSON layout (the node converts it)."""
        self.detections(payloads.dumps(data))

    def _picture(self) -> tuple[Any, Stamp | None, Any, Stamp | None]:
        """The frame to perceive and its stamp, the detections for it (or None) and theirs: the
        latest detections unless they lag the latest frame by more than ``max_lag``, with their
        own frame when both have a stamp and it is kept, else with the latest frame."""
        if not self._frames:
            raise RequestError("no_frame", "no camera frame yet: publish a sensor_msgs/Image on the image topic")
        stamp, image = self._frames[-1]
        if self._detections is None:
            return image, stamp, None, None
        data, det_stamp, came = self._detections
        if stamp is not None and det_stamp is not None:
            lag = (stamp[0] - det_stamp[0]) + (stamp[1] - det_stamp[1]) / 1e9
        else:
            lag = time.monotonic() - came
        if lag > self.settings.max_lag:
            return image, stamp, None, None
        if det_stamp is not None:
            stamp, image = next(((s, img) for s, img in reversed(self._frames) if s == det_stamp), (stamp, image))
        return image, stamp, data, det_stamp

    def _perceive(self) -> tuple[Scene, dict[str, Any]]:
        """The scene, and which frame and detections it was made from (their stamps)."""
        image, stamp, data, det_stamp = self._picture()
        used = {"frame_stamp": list(stamp) if stamp else None, "detections_stamp": list(det_stamp) if det_stamp
                else None}
        s = self.settings
        if data is not None:
            return Scene.from_detections(data, image=image, min_score=s.min_score, nms_iou=s.nms,
                                         source="detections"), used
        from ..perception import perceive

        return perceive(image, backend=s.backend), used

    # -- services and answers ------------------------------------------------------------------
    def start(self) -> list[Out]:
        """A dialogue on the latest frame (and its detections); RequestError says why not."""
        if self.running is not None:
            raise RequestError("busy", f"a dialogue is running (session {self.running.sid}, turn "
                               f"{self.running.turn}); call cancel first")
        scene, used = self._perceive()
        request: dict[str, Any] = {"op": "start", "flow": self.settings.flow, "scene": scene.to_dict()}
        if self.settings.locale:
            request["locale"] = self.settings.locale
        state = self._ask(**request)
        self.running = _Running(state["session"], 0, scene)
        self._point(state["session"])
        from ..metrics import flow_attributes

        attributes = flow_attributes(self.engine.flow.spec, scene)
        return [("workload", {**payloads.workload(state["session"], scene, attributes), **used}), *self._turn(state)]

    def answer(self, text: str) -> list[Out]:
        if self.running is None:
            raise RequestError("no_dialogue", "no dialogue is running: call the start service first")
        run = self.running
        state = self._ask(op="answer", session=run.sid, text=text, turn=run.turn + 1)
        run.turn = int(state.get("turn", run.turn + 1))
        return self._turn(state)

    def cancel(self) -> list[Out]:
        """End the running dialogue (``abandoned``); RequestError when none is running."""
        if self.running is None:
            raise RequestError("no_dialogue", "no dialogue is running")
        return self.answer(QUIT)

    def resume(self) -> list[Out]:
        """At the node's start: the dialogue this node was running (in the store), its prompt again."""
        stored = self.server.store.get(self._pointer)
        sid = stored.record.get("bookmark") if stored is not None else None
        if not isinstance(sid, str):
            return []
        try:
            state = self._ask(op="prompt", session=sid)
            snapshot = self._ask(op="snapshot", session=sid)["snapshot"]
        except RequestError as exc:
            if exc.code != "unknown_session":
                raise
            self._unpoint()
            return []
        if state["finished"]:
            self._unpoint()
            return []
        self.running = _Running(sid, int(state.get("turn", 0)), Scene.from_dict(snapshot["scene"], source="store"))
        return self._turn(state)

    # -- what goes out -------------------------------------------------------------------------
    def _turn(self, state: dict[str, Any]) -> list[Out]:
        run = self.running
        assert run is not None
        out = [("prompt", payloads.prompt(state, run.turn)), ("candidates", payloads.candidates(state, run.turn,
                                                                                                run.scene))]
        if state["finished"]:
            out.append(("result", payloads.result(state, run.scene, self.settings.locale or None)))
            self.running = None
            self._ask(op="close", session=run.sid)
            self._unpoint()
        return out

    def _point(self, sid: str) -> None:
        stored = self.server.store.get(self._pointer)
        self.server.store.put(self._pointer, {"bookmark": sid, "ros_node": self._pointer},
                              version=stored.version if stored is not None else None)

    def _unpoint(self) -> None:
        self.server.store.delete(self._pointer)
