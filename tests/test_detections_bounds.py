"""Detections that cannot be objects of the image are refused with a SceneError naming them
(issue 27, item 12): a box wholly outside the image (before: ``internal: ValueError`` with an
image, a candidate without one, or a colour from pixel (0, 0)), and a label without a name
(before: the category "none")."""

from __future__ import annotations

import numpy as np
import pytest

from itr_engine.errors import SceneError
from itr_engine.scene import Scene


@pytest.mark.parametrize("box", [[5000, 5000, 10, 10], [-50, -50, 10, 10], [640, 0, 5, 5], [0, -20, 5, 20]])
@pytest.mark.parametrize("with_image", [True, False])
def test_a_box_wholly_outside_the_image_is_refused(box: list[int], with_image: bool) -> None:
    image = np.full((480, 640, 3), (0, 0, 255), np.uint8)
    size = {} if with_image else {"width": 640, "height": 480}
    with pytest.raises(SceneError, match="lies outside the 640x480 image"):
        Scene.from_detections([{"category_id": "cup", "bbox": box, "score": 0.9}], image=image if with_image else None,
                              **size)


def test_a_box_partly_outside_is_clipped_and_measured_inside() -> None:
    image = np.full((480, 640, 3), (0, 0, 255), np.uint8)
    image[0, 0] = (255, 0, 0)
    scene = Scene.from_detections([{"category_id": "cup", "bbox": [-50, -50, 100, 100], "score": 0.9}], image=image)
    assert scene.objects[0].bbox == (0, 0, 50, 50) and scene.objects[0].color == "red"


@pytest.mark.parametrize("labels", [[{"id": 1, "name": None}], {"1": None}, [{"id": 1, "name": " "}]])
def test_a_label_without_a_name_is_refused(labels: object) -> None:
    with pytest.raises(SceneError, match="labels are"):
        Scene.from_detections([{"category_id": 1, "bbox": [1, 1, 10, 10], "score": 0.9}], labels=labels,
                              width=640, height=480)
