"""Perception from ArUco markers: every marker found is an object, named by markers.yaml."""

from __future__ import annotations

from importlib import resources
from typing import Any

import cv2
import numpy as np
import yaml

from itr_engine import Scene, SceneObject

__all__ = ["ArucoPerceiver", "marker_image"]

DICTIONARY = cv2.aruco.DICT_4X4_50


def _table() -> dict[int, dict[str, str]]:
    text = resources.files("itr_plugin_example").joinpath("markers.yaml").read_text("utf-8")
    return {int(k): v for k, v in yaml.safe_load(text).items()}


def marker_image(marker_id: int, side: int = 120) -> np.ndarray:
    """A printable marker (grey-scale, with a white margin)."""
    d = cv2.aruco.getPredefinedDictionary(DICTIONARY)
    return cv2.copyMakeBorder(cv2.aruco.generateImageMarker(d, marker_id, side), 12, 12, 12, 12,
                              cv2.BORDER_CONSTANT, value=255)


class ArucoPerceiver:
    """A perception backend for the ``itr_engine.perception`` entry-point group."""

    name = "aruco"

    def __init__(self) -> None:
        self.table = _table()
        self.detector = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(DICTIONARY),
                                                cv2.aruco.DetectorParameters())

    def perceive(self, image: Any) -> Scene:
        grey = cv2.cvtColor(image, cv2.COLOR_BGR2GRAY)
        corners, ids, _ = self.detector.detectMarkers(grey)
        h, w = grey.shape
        objects = []
        for quad, marker in zip(corners, [] if ids is None else ids.ravel(), strict=False):
            info = self.table.get(int(marker))
            if info is None:
                continue  # a marker this table does not know is not one of our objects
            pts = quad.reshape(-1, 2)
            x, y, bw, bh = cv2.boundingRect(pts.astype(np.int32))
            objects.append(SceneObject(id=len(objects), shape=info["shape"], color=info["color"],
                                       bbox=(x, y, max(bw, 1), max(bh, 1)),
                                       centroid=(float(pts[:, 0].mean()), float(pts[:, 1].mean())),
                                       area=float(cv2.contourArea(pts.astype(np.float32)))))
        return Scene(width=w, height=h, objects=objects)
