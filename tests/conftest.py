from __future__ import annotations

from pathlib import Path

import pytest

from itr_engine import Scene

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "examples" / "scenes"
DIALOGS = ROOT / "dialogs"


@pytest.fixture
def fig6() -> Scene:
    return Scene.load(SCENES / "figure6.json")


@pytest.fixture
def thesis_text() -> str:
    return (DIALOGS / "thesis.yaml").read_text("utf-8")
