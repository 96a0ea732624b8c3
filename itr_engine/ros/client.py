"""An rclpy client of an ``itr ros`` node, and the node as a child process on loopback: what
the tests, ``itr bench ros`` and CI drive the real node with.

:func:`localhost_env` is the environment that keeps DDS discovery and data on this machine
(the packaged FastDDS profile allowing only 127.0.0.1, ``ROS_AUTOMATIC_DISCOVERY_RANGE=
LOCALHOST``, a domain id of the caller's choosing). :class:`NodeClient` publishes frames,
detections and answers, calls ``start`` and ``cancel``, and queues every message the node
publishes, parsed.
"""

from __future__ import annotations

import contextlib
import json
import os
import queue
import subprocess
import sys
import threading
import time
from collections import Counter
from pathlib import Path
from typing import Any

from ..errors import ItrError
from .node import LATCHED, TOPICS_OUT

__all__ = ["PROFILE", "NodeClient", "localhost_env", "spawn_node"]

#: The FastDDS profile: one UDPv4 transport on 127.0.0.1 only, no built-in transports.
PROFILE = Path(__file__).resolve().parent.parent / "data" / "fastdds_localhost.xml"
READY = "ready"  # the word of the node's first line on stderr once its topics and services exist


def localhost_env(domain: int, base: dict[str, str] | None = None) -> dict[str, str]:
    """``base`` (the process's environment) with ROS 2 kept on loopback, in ROS domain ``domain``."""
    env = dict(os.environ if base is None else base)
    env.update({"RMW_IMPLEMENTATION": "rmw_fastrtps_cpp", "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
                "FASTDDS_DEFAULT_PROFILES_FILE": str(PROFILE), "ROS_DOMAIN_ID": str(domain)})
    env.pop("FASTRTPS_DEFAULT_PROFILES_FILE", None)  # the old name would win over ours
    env.pop("ROS_LOCALHOST_ONLY", None)
    return env


def spawn_node(namespace: str, params: dict[str, Any], env: dict[str, str], *, timeout: float = 60.0
               ) -> subprocess.Popen[str]:
    """``itr ros`` as a child process, once it says it is ready (its stderr is read on by a thread)."""
    args = [sys.executable, "-m", "itr_engine.cli", "ros", "--namespace", namespace]
    if params:
        args += ["--ros-args", *[a for k, v in params.items() for a in ("-p", f"{k}:={v}")]]
    proc = subprocess.Popen(args, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    assert proc.stderr is not None
    lines: queue.Queue[str] = queue.Queue()
    def read() -> None:  # on until the node ends (it logs there), then the pipe is closed
        assert proc.stderr is not None
        with proc.stderr:
            for line in proc.stderr:
                lines.put(line)

    threading.Thread(target=read, daemon=True).start()
    seen = []
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        try:
            line = lines.get(timeout=0.1)
        except queue.Empty:
            if proc.poll() is not None:
                break
            continue
        seen.append(line)
        if READY in line:
            return proc
    proc.kill()
    proc.wait()
    raise ItrError(f"itr ros did not start (exit {proc.returncode}): {''.join(seen)[-2000:]}")


class NodeClient:
    """A client of the node under ``namespace`` in its own rclpy context, spun by a thread."""

    def __init__(self, namespace: str, *, name: str = "itr_client") -> None:
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from sensor_msgs.msg import Image
        from std_msgs.msg import String
        from std_srvs.srv import Trigger

        self._Image, self._String, self._Trigger = Image, String, Trigger
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node(name, namespace=namespace, context=self.context)
        latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.inbox: dict[str, queue.Queue[tuple[float, dict[str, Any]]]] = {t: queue.Queue() for t in TOPICS_OUT}
        self._subs = [self.node.create_subscription(String, t, self._keeper(t),
                                                    latched if t in LATCHED else 10) for t in TOPICS_OUT]
        self.pubs = {"image": self.node.create_publisher(Image, "image", 10),
                     "detections/json": self.node.create_publisher(String, "detections/json", 10),
                     "answer": self.node.create_publisher(String, "answer", 10)}
        self.services: dict[str, Any] = {s: self.node.create_client(Trigger, s) for s in ("start", "cancel")}
        self._executor = SingleThreadedExecutor(context=self.context)
        self._executor.add_node(self.node)
        self._thread = threading.Thread(target=self._spin, daemon=True)
        self._thread.start()

    def _spin(self) -> None:
        from rclpy.executors import ExternalShutdownException

        with contextlib.suppress(ExternalShutdownException):
            self._executor.spin()

    def _keeper(self, topic: str) -> Any:
        def keep(msg: Any) -> None:
            self.inbox[topic].put((time.perf_counter(), json.loads(msg.data)))
        return keep

    def wait_ready(self, timeout: float = 60.0) -> None:
        """Until every publisher has the node subscribed and both services are there."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if all(p.get_subscription_count() for p in self.pubs.values()) and \
                    all(c.service_is_ready() for c in self.services.values()):
                return
            time.sleep(0.02)
        raise ItrError(f"no itr node answered under {self.node.get_namespace()} within {timeout:g} s")

    def wait_gone(self, timeout: float = 20.0) -> None:
        """Until no node is left under the namespace (one killed is forgotten when its lease ends)."""
        ns = self.node.get_namespace()
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if not any(space == ns and name != self.node.get_name()
                       for name, space in self.node.get_node_names_and_namespaces()):
                return
            time.sleep(0.05)
        raise ItrError(f"the node under {ns} is still there after {timeout:g} s")

    # -- in -----------------------------------------------------------------------------------
    def image(self, width: int, height: int, encoding: str, step: int, data: bytes,
              stamp: tuple[int, int] = (0, 0)) -> None:
        msg = self._Image(width=width, height=height, encoding=encoding, step=step)
        msg.header.stamp.sec, msg.header.stamp.nanosec = stamp
        msg.data = data
        self.pubs["image"].publish(msg)

    def frame(self, bgr: Any, stamp: tuple[int, int] = (0, 0)) -> None:
        """A BGR array as a bgr8 frame."""
        h, w = bgr.shape[:2]
        self.image(w, h, "bgr8", w * 3, bgr.tobytes(), stamp)

    def detections(self, text: str) -> None:
        self.pubs["detections/json"].publish(self._String(data=text))

    def answer(self, text: str) -> None:
        self.pubs["answer"].publish(self._String(data=text))

    def call(self, service: str, timeout: float = 30.0) -> tuple[bool, str]:
        """``start`` or ``cancel``: (success, message)."""
        done = threading.Event()
        future = self.services[service].call_async(self._Trigger.Request())
        future.add_done_callback(lambda _: done.set())
        if not done.wait(timeout):
            raise ItrError(f"{service}: no reply within {timeout:g} s")
        reply: Any = future.result()
        return bool(reply.success), str(reply.message)

    def start_on(self, bgr: Any, stamp: tuple[int, int], detections: str | None = None, *,
                 then: tuple[Any, tuple[int, int]] | None = None, within: float = 60.0
                 ) -> tuple[dict[str, Any], dict[str, Any], float]:
        """Publish ``bgr`` stamped ``stamp`` (then the frame ``then``, if given) and ``detections``,
        and start a dialogue: its workload, first prompt, and the seconds from the publishing to
        the prompt. A frame goes best-effort and ``start`` is another channel, so the start is
        checked (by the workload's ``frame_stamp``) to have used this very frame, and the
        detections if any, and is made again if not; a failure says what each try got."""
        end = time.monotonic() + within
        tries: list[str] = []
        while time.monotonic() < end:
            t0 = time.perf_counter()
            self.frame(bgr, stamp)
            if then is not None:
                self.frame(*then)
            if detections is not None:
                self.detections(detections)
            ok, why = self.call("start")
            if ok:
                work = self.next("workload")
                arrived, prompt = self.timed("prompt")
                detected = any(o["detection_id"] is not None for o in work["objects"])
                if work["frame_stamp"] == list(stamp) and detected == (detections is not None):
                    return work, prompt, arrived - t0
                tries.append(f"frame {work['frame_stamp']}, detections {detected}")
                self.call("cancel")
                self.next("result")
                self.drain()
            elif "no camera frame" not in why:
                raise ItrError(f"start: {why}")
            else:
                tries.append("no frame")
            time.sleep(0.05)
        seen = "; ".join(f"{n} x {t}" for t, n in Counter(tries).most_common(4))
        raise ItrError(f"the node never started on the frame stamped {stamp} within {within:g} s "
                       f"({len(tries)} tries: {seen})")

    # -- out ----------------------------------------------------------------------------------
    def next(self, topic: str, timeout: float = 20.0) -> dict[str, Any]:
        try:
            return self.inbox[topic].get(timeout=timeout)[1]
        except queue.Empty:
            raise ItrError(f"nothing on {topic} within {timeout:g} s") from None

    def timed(self, topic: str, timeout: float = 20.0) -> tuple[float, dict[str, Any]]:
        """The next message on ``topic`` and when it came (``time.perf_counter()``)."""
        try:
            return self.inbox[topic].get(timeout=timeout)
        except queue.Empty:
            raise ItrError(f"nothing on {topic} within {timeout:g} s") from None

    def drain(self, topic: str | None = None) -> dict[str, list[dict[str, Any]]]:
        """Every message queued (on ``topic``, or on all), taken out."""
        out: dict[str, list[dict[str, Any]]] = {}
        for t in [topic] if topic else TOPICS_OUT:
            box, out[t] = self.inbox[t], []
            while not box.empty():
                out[t].append(box.get()[1])
        return out

    def close(self) -> None:
        self._executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()
        self.context.try_shutdown()
        self._thread.join(timeout=2.0)
