"""What the remote app shows of a server's session, made from its ``view`` (remote.py's helpers):
the thumbnail's picture, the indicator without the flow, and an image file as the server takes
it inline (the workload report is the server's, decoded: ``WorkloadReport.from_dict``)."""

from __future__ import annotations

import base64
from pathlib import Path
from typing import Any

from itr_engine import ImageError, ItrError

from .model import Loaded, Outlook
from .picture import Picture

__all__ = ["MAX_DRAWN", "MAX_SENT", "image_data", "outlook_unknown", "picture"]

#: Bytes of an image file sent as it is (the server takes at most 768 KiB inline; larger ones are
#: sent shrunk, as a JPEG).
MAX_SENT = 700 * 1024
#: Pixels of the largest scene drawn (its picture is made at the scene's own size).
MAX_DRAWN = 16_000_000


def image_data(path: Path) -> str:
    """An image file as the server takes it inline: as it is, or shrunk to a JPEG if too large."""
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise ItrError(f"{path}: cannot read it ({exc.strerror or exc})") from exc
    if len(data) > MAX_SENT:
        import cv2

        from itr_engine.perception import load_frame

        image = load_frame(str(path))
        scale = min(1.0, 1600 / max(image.shape[:2]))
        small = cv2.resize(image, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA) if scale < 1 else image
        ok, encoded = cv2.imencode(".jpg", small, [cv2.IMWRITE_JPEG_QUALITY, 85])
        if not ok or len(encoded) > MAX_SENT:
            raise ItrError(f"{path}: too large to send to the server, even shrunk")
        data = encoded.tobytes()
    return base64.b64encode(data).decode("ascii")


def picture(view: dict[str, Any]) -> tuple[Picture, str | None]:
    """The thumbnail's picture: the server's frame, scaled to the scene's own size (the marks
    are drawn in the scene's coordinates), and a note when it cannot be: a frame this app does
    not read (a tiny scene's frame is a few pixels) gives a blank picture with the scene's
    objects marked on it, and a scene too large to draw no picture at all. The session is shown
    and answered either way."""
    import cv2
    import numpy as np

    from itr_engine.perception import decode_image

    size = (max(int(view["scene"]["width"]), 1), max(int(view["scene"]["height"]), 1))
    if size[0] * size[1] > MAX_DRAWN:
        return (Picture(np.zeros((8, 8, 3), np.uint8)),
                f"The scene is {size[0]}x{size[1]}, too large to draw here: no picture (the list has its objects).")
    try:
        frame = decode_image(base64.b64decode(view["frame"]["jpeg"]), "the server's frame")
    except (ImageError, KeyError, TypeError, ValueError) as exc:  # (no frame, or one not read here)
        why = str(exc) if isinstance(exc, ImageError) else "the server sent no frame"
        return (Picture(np.full((size[1], size[0], 3), 48, np.uint8)),
                f"No picture ({why}): the scene's objects are marked on a blank one.")
    return Picture(np.ascontiguousarray(cv2.resize(frame, size, interpolation=cv2.INTER_LINEAR))), None


def outlook_unknown(loaded: Loaded, locale: str | None = None) -> Outlook:
    """The indicator when the flow is not here to look ahead with: the scene's clutter only (its
    category as the server sent it, in ``locale``'s words)."""
    from itr_engine.metrics import category

    sc = loaded.workload.scene_clutter
    scat = sc.category.localized(locale) if sc else category(1, locale)
    return Outlook(sc.value if sc else 0.0, scat.level, 0.0, 1, "not known here (the server's flow)",
                   category(1).color, scat.color, scat.words if sc else "no objects")
