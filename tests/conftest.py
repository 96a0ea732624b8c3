from __future__ import annotations

import io
from pathlib import Path

import pytest

from itr_engine import Scene
from itr_engine.cli.main import main

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "examples" / "scenes"
DETECTED = ROOT / "examples" / "detections"  # a detector's boxes (vision_msgs JSON) with their image
DIALOGS = ROOT / "dialogs"


def run(*argv: str, stdin: str = "") -> tuple[int, str, str]:
    """The ``itr`` command in this process: (exit status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    code = main(list(argv), stdin=io.StringIO(stdin), stdout=out, stderr=err)
    return code, out.getvalue(), err.getvalue()


@pytest.fixture
def fig6() -> Scene:
    return Scene.load(SCENES / "figure6.json")


@pytest.fixture
def thesis_text() -> str:
    return (DIALOGS / "thesis.yaml").read_text("utf-8")
