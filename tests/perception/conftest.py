from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from itr_engine.perception.generate import GeneratedScene, generate_scene
from itr_engine.plugins import PERCEPTION, load_plugins

DATA = Path(__file__).resolve().parent.parent / "data"
FC = DATA / "fc_reference"
BACKENDS = load_plugins(PERCEPTION).names


@pytest.fixture(scope="session")
def scene7() -> GeneratedScene:
    return generate_scene(7, border=0.1)


@pytest.fixture
def png(tmp_path: Path):  # type: ignore[no-untyped-def]
    def write(name: str, img: np.ndarray) -> Path:
        path = tmp_path / name
        assert cv2.imwrite(str(path), img)
        return path
    return write
