"""The engine as a ROS 2 node (``itr ros``, extra ``ros``): topics and services under one
namespace, the JSON-lines protocol's objects as the payloads (docs/ros.md is the contract).

Only ``itr ros`` imports this package, and only :mod:`.node` imports rclpy: the engine without
the extra imports nothing of ROS. :mod:`.frames` turns sensor_msgs/Image fields into a BGR
array, :mod:`.payloads` reads and makes the JSON messages, :mod:`.dialogue` is the node's state
(no ROS in it, so it is tested and benchmarked without a ROS graph too).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy import exports

if TYPE_CHECKING:
    from .dialogue import Dialogue as Dialogue
    from .dialogue import Settings as Settings
    from .frames import to_bgr as to_bgr
    from .node import run as run

__getattr__, __dir__ = exports(__name__, globals())
