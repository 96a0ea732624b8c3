"""What the app shows, computed from itr_engine's public API, without any Textual."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

from itr_engine import Engine, Scene, SceneObject, Session, position
from itr_engine.defaults import DEFAULT_PERCEPTION
from itr_engine.descriptions import name_of, what_it_is, word
from itr_engine.metrics import (
    category,
    flow_attributes,
    mean_expected,
    noq_category,
    predict_questions,
    scene_workload,
)

if TYPE_CHECKING:
    from .picture import Picture

__all__ = ["Loaded", "Row", "bundled_scene", "load_source", "rows_for"]


def bundled_scene() -> Path:
    """The scene the app opens with no argument (thesis Figure 26, rendered)."""
    return Path(str(resources.files("itr_engine").joinpath("data/figure26.jpg")))


@dataclass
class Loaded:
    """A scene ready for a dialogue: its picture, its objects and their workload."""

    source: str
    picture: Picture
    scene: Scene
    workload: dict[str, Any]
    #: Questions the dialogue would ask for each object as the target: worked out with the
    #: look-ahead, after the first question is on screen (a dialogue played per object)
    predicted: dict[int, int] | None = None

    def predict(self, engine: Engine) -> dict[int, int]:
        if self.predicted is None:
            self.predicted = predict_questions(engine, self.scene)
        return self.predicted


def load_source(source: str | int, engine: Engine, *, backend: str = DEFAULT_PERCEPTION) -> Loaded:
    """Read an image, video frame, camera frame or scene JSON and work out what the app shows
    (in the app's worker thread: OpenCV is imported here, while the screen is being built)."""
    from . import prefetch

    started = prefetch.take(source, backend)
    picture, scene = started.result() if started is not None else prefetch.read(source, backend)
    workload = scene_workload(scene, flow_attributes(engine.flow.spec, scene), categories=engine.categories)
    return Loaded(str(source), picture, scene, workload)


@dataclass(frozen=True)
class Row:
    number: int
    object_id: int
    what: str
    where: str
    w: float
    asks: int | None  # None until it is worked out
    level: int
    words: str
    color: str


def _what(obj: SceneObject, locale: str) -> str:
    """What the object is, with what perception was unsure of: "grey/white rectangle" (short:
    the list is narrow); " (or white?)" after it where the word cannot be found to widen."""
    what = what_it_is(obj, locale)
    for attribute, values in obj.alternatives.items():
        seen = name_of(attribute, obj.attribute(attribute), locale)
        others = [name_of(attribute, v, locale) for v in values if v != obj.attribute(attribute)]
        if not others:
            continue
        words = what.split(" ")
        if seen in words:
            words[words.index(seen)] = "/".join([seen, *others])
            what = " ".join(words)
        else:
            what += f" ({word('or', locale)} {', '.join(others)}?)"
    return what


def rows_for(loaded: Loaded, candidates: list[int], locale: str = "en") -> list[Row]:
    """The candidate list: numbered in the order the dialogue holds them, in ``locale``'s words."""
    by_id = {o["id"]: o for o in loaded.workload["objects"]}
    rows = []
    for n, cid in enumerate(candidates, start=1):
        obj = loaded.scene.by_id(cid)
        info = by_id[cid]
        cat = info["category"]
        what = _what(obj, locale)
        asks = loaded.predicted.get(cid, 0) if loaded.predicted is not None else None
        rows.append(Row(n, cid, what, position(obj, loaded.scene, locale), info["W"], asks, cat["level"],
                        cat["words"], cat["color"]))
    return rows


@dataclass
class Outlook:
    """The indicator: how cluttered the scene is, and what is still to come."""

    scene_value: float
    scene_level: int
    remaining: float
    remaining_level: int
    sentence: str
    color: str
    scene_color: str
    scene_words: str


def outlook(loaded: Loaded, engine: Engine, session: Session) -> Outlook:
    remaining = mean_expected(engine, session) if not session.finished else 0.0
    cats = engine.categories  # the thesis' unless itr tui --categories FILE
    level = noq_category(max(1, round(remaining)), cats) if remaining > 0 else 1
    cat = category(level, cats)
    sentence = "done" if session.finished else (f"{remaining:.1f} more questions expected" if remaining else
                                                "no more questions: just confirm")
    sc = loaded.workload.get("scene_clutter")  # absent for a scene with no objects
    if sc is None:
        return Outlook(0.0, 1, remaining, level, sentence, cat.color, category(1, cats).color, "no objects")
    scat = category(sc["category"]["level"], cats)
    return Outlook(sc["value"], scat.level, remaining, level, sentence, cat.color, scat.color, scat.words)


@dataclass
class Transcript:
    lines: list[dict[str, Any]] = field(default_factory=list)

    def add(self, role: str, text: str, **extra: Any) -> None:
        self.lines.append({"time": round(time.time(), 3), "role": role, "text": text, **extra})

    def save(self, folder: Path) -> Path:
        path = folder / time.strftime("itr-transcript-%Y%m%d-%H%M%S.jsonl")
        with path.open("w", encoding="utf-8") as fh:
            for line in self.lines:
                fh.write(json.dumps(line) + "\n")
        return path
