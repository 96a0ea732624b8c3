"""The rclpy node ``itr`` (the only module that imports ROS): parameters, QoS, topics and
services wired to a :class:`~itr_engine.ros.dialogue.Dialogue` (docs/ros.md has the table).

Every callback catches the engine's errors: a bad message gets one ``error`` message (or a
``start`` that says why not) and the node goes on. Callbacks run one at a time (rclpy's
single-threaded executor), so the dialogue needs no lock.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, TextIO

from ..defaults import default_store
from ..errors import ItrError, RequestError
from ..serve import open_store
from . import payloads
from .dialogue import Dialogue, Out, Settings
from .frames import to_bgr

__all__ = ["LATCHED", "NODE_NAME", "TOPICS_OUT", "run"]

NODE_NAME = "itr"
TOPICS_OUT = ("prompt", "result", "candidates", "workload", "error")
LATCHED = ("prompt", "result", "candidates", "workload")  # transient-local: a late subscriber gets the last one
#: Seconds the node's spin waits at most before it looks whether it has been stopped.
SPIN_WAKE = 0.25


def _settings(node: Any) -> tuple[Settings, str]:
    """The parameters, declared with their defaults (``-p flow:=kitchen`` sets one), and the store."""
    from rclpy.exceptions import InvalidParameterTypeException

    base = Settings()
    values: dict[str, Any] = {}
    for name in ("flow", "locale", "policy", "backend", "min_score", "nms", "max_lag", "store"):
        default = getattr(base, name, "")
        try:
            values[name] = node.declare_parameter(name, default).value
        except InvalidParameterTypeException as exc:
            kind = "a number (0.5, not 1: write 1.0)" if isinstance(default, float) else "a string"
            raise ItrError(f"parameter {name} is {kind}") from exc
    for name, high in (("min_score", 1.0), ("nms", 1.0), ("max_lag", 1e6)):
        if not 0.0 <= values[name] <= high:
            raise ItrError(f"parameter {name} is from 0 to {high:g}, got {values[name]}")
    store = values.pop("store")
    return Settings(**values), str(store)


def _typed_detections(msg: Any) -> dict[str, Any]:
    """A vision_msgs/Detection2DArray as its JSON layout (the fields itr perceive --detections reads)."""
    def box(d: Any) -> dict[str, Any]:
        c = d.bbox.center
        return {"center": {"position": {"x": c.position.x, "y": c.position.y}, "theta": c.theta},
                "size_x": d.bbox.size_x, "size_y": d.bbox.size_y}

    return {"header": {"stamp": {"sec": msg.header.stamp.sec, "nanosec": msg.header.stamp.nanosec}},
            "detections": [{"id": d.id, "bbox": box(d), "results": [
                {"hypothesis": {"class_id": r.hypothesis.class_id, "score": r.hypothesis.score}} for r in d.results]}
                for d in msg.detections]}


def _make_node(namespace: str, err: TextIO) -> tuple[Any, Any]:
    """The node and its store (closed by the caller)."""
    from rclpy.node import Node
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
    from sensor_msgs.msg import Image
    from std_msgs.msg import String
    from std_srvs.srv import Trigger


    node = Node(NODE_NAME, namespace=namespace)
    settings, store = _settings(node)
    if not store:
        default_store().parent.mkdir(parents=True, exist_ok=True)
    spec = store or str(default_store())
    opened = open_store(spec)
    dialogue = Dialogue(opened, settings, node=node.get_fully_qualified_name())
    latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    pubs = {t: node.create_publisher(String, t, latched if t in LATCHED else 10) for t in TOPICS_OUT}

    def publish(messages: list[Out]) -> None:
        for topic, payload in messages:
            pubs[topic].publish(String(data=payloads.dumps(payload)))

    def guarded(topic: str, handle: Callable[[Any], list[Out] | None]) -> Callable[[Any], None]:
        def callback(msg: Any) -> None:
            try:
                publish(handle(msg) or [])
            except ItrError as exc:
                publish([("error", payloads.error(exc, topic))])
            except Exception as exc:  # a bug must not end the node; it is reported, not hidden
                publish([("error", payloads.error(RequestError("internal", f"{type(exc).__name__}: {exc}"), topic))])
        return callback

    def frame(msg: Any) -> None:
        image = to_bgr(msg.width, msg.height, msg.encoding, msg.step, msg.data, source="image")
        dialogue.frame(image, payloads.stamp_of(msg))

    def service(handle: Callable[[], list[Out]]) -> Callable[[Any, Any], Any]:
        def callback(request: Any, response: Any) -> Any:
            try:
                messages = handle()
            except ItrError as exc:
                response.success, response.message = False, str(exc)
                return response
            except Exception as exc:  # reported in the reply, and the node goes on
                response.success, response.message = False, f"internal: {type(exc).__name__}: {exc}"
                return response
            publish(messages)
            sid = next((p.get("session") for _, p in messages if "session" in p), "")
            response.success, response.message = True, str(sid)
            return response
        return callback

    node.create_subscription(Image, "image", guarded("image", frame), qos_profile_sensor_data)
    node.create_subscription(String, "detections/json", guarded("detections/json",
                                                                lambda m: dialogue.detections(m.data)), 10)
    node.create_subscription(String, "answer", guarded("answer", lambda m: dialogue.answer(m.data)), 10)
    try:  # typed detections only where vision_msgs is installed (a ROS installation; not on PyPI)
        from vision_msgs.msg import Detection2DArray
    except ImportError:
        pass
    else:
        node.create_subscription(Detection2DArray, "detections", guarded(
            "detections", lambda m: dialogue.detections_typed(_typed_detections(m))), qos_profile_sensor_data)
    node.create_service(Trigger, "start", service(dialogue.start))
    node.create_service(Trigger, "cancel", service(dialogue.cancel))
    try:
        publish(dialogue.resume())
    except ItrError as exc:
        publish([("error", payloads.error(exc, "store"))])
    where = f"dialogue {dialogue.running.sid} resumed at turn {dialogue.running.turn}" if dialogue.running else \
        "waiting for frames and a start"
    print(f"itr ros: node {node.get_fully_qualified_name()} ready (flow {settings.flow}, store {spec}); {where}",
          file=err, flush=True)
    return node, opened


def run(namespace: str, ros_args: list[str], err: TextIO) -> int:
    """``itr ros``: the node under ``namespace`` until Ctrl+C or SIGTERM; 0 on a clean stop."""
    import rclpy
    from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions

    # SIGINT and SIGTERM both end the spin (rclpy's handlers), so a stop closes the store cleanly
    rclpy.init(args=["itr", "--ros-args", *ros_args] if ros_args else ["itr"],
               signal_handler_options=SignalHandlerOptions.ALL)
    node = opened = None
    try:
        node, opened = _make_node(namespace, err)
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        # not rclpy.spin: its wait has no timeout, and a SIGTERM whose wake-up of that wait was
        # missed left the node waiting for ever (1 stop in about 12 in the tests; a second
        # signal ended it); woken each SPIN_WAKE s, the loop sees the context shut down
        while rclpy.ok():
            executor.spin_once(timeout_sec=SPIN_WAKE)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception:
        if rclpy.ok():
            raise
        # stopped while it was starting: rclpy refuses to make anything once the context is shut down
    finally:
        if node is not None:
            node.destroy_node()
        if opened is not None:
            opened.close()
        rclpy.try_shutdown()
    return 0
