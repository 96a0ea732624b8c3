"""The ROS tests: real ``itr ros`` processes and an rclpy client, with discovery kept on this
machine for the whole session (the packaged FastDDS profile allowing only 127.0.0.1,
``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST``, ``RMW_IMPLEMENTATION=rmw_fastrtps_cpp``) in a ROS
domain chosen per run, and a namespace per node, so parallel runs never see each other.
Skipped, with the reason, where rclpy is not installed (CI installs the ``ros`` extra)."""

from __future__ import annotations

import importlib.util
import os
import random
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from ..conftest import TEST_HOME
from ..helpers import RosNode

HAVE_RCLPY = importlib.util.find_spec("rclpy") is not None
NO_RCLPY = "rclpy is not installed (pip install '.[ros]'; make setup installs it)"
DOMAIN = random.SystemRandom().randint(1, 101)  # one per run; 0 is everyone's default


@pytest.fixture(scope="session")
def ros_env(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, str]]:
    """The loopback-only ROS environment, set in this process too (the client reads it)."""
    if not HAVE_RCLPY:
        pytest.skip(NO_RCLPY)
    from itr_engine.ros.client import localhost_env

    env = localhost_env(DOMAIN)
    # a state folder of the ROS tests' own, inside the run's home (tests/conftest.py): the rest of
    # the session sees it too, and must still find its state in the run's home
    env["XDG_STATE_HOME"] = str(TEST_HOME / "ros-state")
    saved = dict(os.environ)
    os.environ.clear()
    os.environ.update(env)
    yield env
    os.environ.clear()
    os.environ.update(saved)


@pytest.fixture(scope="module")
def ros_node(request: pytest.FixtureRequest, ros_env: dict[str, str], tmp_path_factory: pytest.TempPathFactory
             ) -> Iterator[RosNode]:
    """One node per test module, its parameters from the module's ``NODE_PARAMS``."""
    tag = request.module.__name__.rsplit(".", 1)[-1]
    params = {"store": str(Path(tmp_path_factory.mktemp(tag)) / "sessions.db"),
              **getattr(request.module, "NODE_PARAMS", {})}
    node = RosNode(ros_env, tag, params)
    yield node
    node.stop()


@pytest.fixture
def client(ros_node: RosNode) -> Iterator[Any]:
    """The module's node's client, with nothing queued and no dialogue left running."""
    ros_node.client.drain()
    yield ros_node.client
    ok, _ = ros_node.client.call("cancel")
    if ok:  # its result is on its way: take it, so the next test starts with nothing queued
        ros_node.client.next("result")
    ros_node.client.drain()
