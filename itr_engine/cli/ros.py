"""``itr ros``: the engine as a ROS 2 node (extra ``ros``; docs/ros.md). rclpy is imported only
when the command runs."""

from __future__ import annotations

import argparse
from typing import Any

from ..errors import ItrError

__all__ = ["add_commands"]


def add_commands(sub: Any) -> None:
    p = sub.add_parser("ros", help="the engine as a ROS 2 node: image and detections in, prompts and results out",
                       description="Start the ROS 2 node 'itr': sensor_msgs/Image on image, the detector's boxes "
                       "on detections/json, std_srvs/Trigger start and cancel, std_msgs/String answer in; prompt, "
                       "result, candidates, workload and error out (JSON). Parameters: flow, locale, policy, "
                       "backend, store, min_score, nms (docs/ros.md). Needs the extra: pip install 'itr_engine[ros]'.",
                       epilog="example: itr ros --namespace /kitchen_robot/itr --ros-args -p flow:=kitchen "
                       "-p store:=/var/lib/itr/ros.db")
    p.add_argument("--namespace", default="/itr", help="the node's namespace: the topics' prefix (default /itr)")
    p.add_argument("--ros-args", dest="ros_args", nargs=argparse.REMAINDER, default=[],
                   help="everything after it goes to rclpy (-p NAME:=VALUE, -r FROM:=TO, --log-level ...)")
    p.set_defaults(func=lambda args, io: cmd_ros(args, io.err))


def cmd_ros(args: argparse.Namespace, err: Any) -> int:
    if not args.namespace.startswith("/"):
        args.usage(f"--namespace is absolute (/itr, /robot/itr), got {args.namespace!r}")
    try:
        import rclpy  # noqa: F401  (the check only: the node module imports it where it runs)
    except ImportError as exc:
        raise ItrError(f"the ROS 2 client library is not installed ({exc}); pip install 'itr_engine[ros]'") from exc
    from ..ros import run

    return run(args.namespace, list(args.ros_args), err)
