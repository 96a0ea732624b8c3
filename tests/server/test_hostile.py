"""Hostile requests to a real ``itr serve``, each answered with a clear error and the server
going on (issue 27's smaller items, and a relative image path taken from ``--images``)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from itr_engine.errors import ProtocolError

from ..helpers import SCENES, TcpServer


@pytest.fixture
def images(tmp_path: Path) -> Path:
    folder = tmp_path / "images"
    folder.mkdir()
    shutil.copy(SCENES / "figure23.jpg", folder / "figure23.jpg")
    os.mkfifo(folder / "fifo.mp4")
    (tmp_path / "secret.jpg").write_bytes((SCENES / "figure23.jpg").read_bytes())
    (folder / "link.jpg").symlink_to(tmp_path / "secret.jpg")
    return folder


@pytest.fixture
def served(images: Path) -> TcpServer:
    return TcpServer("memory", "--images", str(images), "--timeout", "5").start()


def test_a_fifo_named_as_a_video_is_refused_at_once_and_the_server_goes_on(served: TcpServer) -> None:
    try:
        with served.client() as c:
            for _ in range(3):
                t0 = time.monotonic()
                with pytest.raises(ProtocolError) as err:
                    c.request("perceive", video="fifo.mp4")
                assert err.value.code == "bad_image" and "not a regular file" in err.value.message
                assert time.monotonic() - t0 < 4  # before: the worker hung for ever (then 'timeout')
            assert c.request("ping")["pong"] is True
    finally:
        served.kill()


def test_itr_chat_refuses_a_fifo_as_a_video(images: Path) -> None:
    done = subprocess.run([sys.executable, "-m", "itr_engine.cli", "chat", str(images / "fifo.mp4")],
                          stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=30)
    assert done.returncode != 0 and "not a regular file" in done.stderr


def test_a_relative_image_path_is_taken_from_the_images_folders_and_never_leads_out(served: TcpServer) -> None:
    try:
        with served.client() as c:
            scene = c.request("perceive", image="figure23.jpg")["scene"]  # before: bad_image
            assert scene["objects"]
            for escape in ("../secret.jpg", "link.jpg", "../../etc/passwd", "/etc/passwd"):
                with pytest.raises(ProtocolError) as err:
                    c.request("perceive", image=escape)
                assert err.value.code == "bad_image" and "--images" in err.value.message, escape
    finally:
        served.kill()
