"""The engine without the ``ros`` extra imports nothing of ROS; ``itr ros`` without rclpy says
how to install it (no ROS needed for these)."""

from __future__ import annotations

import subprocess
import sys


def _python(code: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, check=False)


def test_nothing_but_itr_ros_imports_the_node_and_only_its_node_and_client_import_rclpy() -> None:
    run = _python("import sys, itr_engine; from itr_engine.cli.main import _parser; _parser().format_help(); "
                  "from itr_engine import Engine, Scene; import itr_engine.serve.server; "
                  "print(sorted(m for m in sys.modules if m.startswith(('rclpy', 'itr_engine.ros'))))")
    assert run.stdout.strip() == "[]", run.stderr
    run = _python("import sys; import itr_engine.ros.dialogue, itr_engine.ros.payloads, itr_engine.ros.frames, "
                  "itr_engine.ros.node, itr_engine.ros.client; print('rclpy' in sys.modules)")
    assert run.stdout.strip() == "False", run.stderr


def test_itr_ros_without_rclpy_says_how_to_install_it() -> None:
    run = _python("import sys; sys.modules['rclpy'] = None; from itr_engine.cli.main import main; "
                  "sys.exit(main(['ros']))")
    assert run.returncode == 1
    assert "itr ros: the ROS 2 client library is not installed" in run.stderr and "itr_engine[ros]" in run.stderr
    assert "Traceback" not in run.stderr
