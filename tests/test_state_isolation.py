"""The test run has its own home (tests/conftest.py): what the engine keeps between runs (the
session store, the TUI's error log) goes there, for this process and the processes it starts,
and never into the user's state folder."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

from itr_engine.defaults import default_store, state_dir

from .conftest import TEST_HOME, USER_STATE, written_since
from .helpers import SCENES


def test_the_state_directory_is_the_runs_own() -> None:
    assert state_dir().is_relative_to(TEST_HOME) and default_store().is_relative_to(TEST_HOME)
    assert Path.home() == TEST_HOME
    assert not any(folder.is_relative_to(TEST_HOME) for folder in USER_STATE)


def test_a_process_a_test_starts_keeps_its_state_in_the_runs_home(tmp_path: Path) -> None:
    """``itr serve`` with no --store writes the default store: in the run's home, nowhere else."""
    before = time.time() - 1
    request = json.dumps({"op": "start", "id": 1, "scene": json.loads((SCENES / "figure6.json").read_text())})
    done = subprocess.run([sys.executable, "-m", "itr_engine.cli", "serve", "--stdio"], input=request + "\n",
                          capture_output=True, text=True, cwd=tmp_path, timeout=60, check=True, env=dict(os.environ))
    assert json.loads(done.stdout)["ok"] is True
    assert (Path(os.environ["XDG_STATE_HOME"]) / "itr" / "sessions.db").is_file()
    assert written_since(USER_STATE, before) == []
