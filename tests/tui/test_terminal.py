"""``itr tui`` without a terminal says so and stops (it used to wait for keys for ever, at 90 % of a core)."""

from __future__ import annotations

import subprocess
import sys
from typing import Any

import pytest

from ..helpers import SCENES

ITR_TUI = [sys.executable, "-m", "itr_engine.cli", "tui"]


@pytest.mark.parametrize("given", [{"stdin": subprocess.DEVNULL}, {"input": "square\n"}], ids=["devnull", "pipe"])
def test_itr_tui_without_a_terminal_says_it_needs_one_and_exits_2(given: dict[str, Any]) -> None:
    done = subprocess.run([*ITR_TUI, str(SCENES / "figure6.json")], capture_output=True, text=True, timeout=60,
                          **given)
    assert done.returncode == 2 and "needs a terminal" in done.stderr and "itr chat" in done.stderr
    assert done.stderr.count("\n") == 1 and done.stdout == ""


def test_its_help_needs_no_terminal() -> None:
    done = subprocess.run([*ITR_TUI, "--help"], stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0 and "--locale" in done.stdout
