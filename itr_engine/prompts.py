"""What a session shows: ``Prompt``, ``Option`` and ``Result`` (public API types)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, NewType

from .scene import SceneObject

__all__ = ["KindName", "Option", "Prompt", "Result"]

#: The name of an inquiry kind, as a flow's ``inquiry:`` and ``Prompt.kind`` give it. Not a
#: closed Literal: an attribute question's kind is the attribute's name, and a host may
#: register a kind of its own (:mod:`itr_engine.inquiry`).
KindName = NewType("KindName", str)


@dataclass(frozen=True)
class Option:
    """One numbered choice of a ``menu`` or ``choose`` prompt."""

    key: str
    label: str
    object_id: int | None = None
    detection_id: str | int | None = None  # the object's detection_id, when its scene came from detections

    def to_dict(self) -> dict[str, Any]:
        out = {"key": self.key, "label": self.label, "object_id": self.object_id}
        return out if self.detection_id is None else {**out, "detection_id": self.detection_id}


@dataclass(frozen=True)
class Prompt:
    """What the engine asks (or says) now.

    ``kind`` is one of shape, color, location, choose, confirm, menu, say;
    ``region`` is set for location questions ("is it inside this region?"),
    ``candidates`` are the ids still possible, ``messages`` are things said
    since the last answer (by ``say`` states or a reprompt's reason), to show
    before ``text``; ``highlight`` is the object a ``confirm`` asks about;
    ``known`` lists the answers it understands (synonyms and misspellings aside).
    """

    kind: KindName
    text: str
    options: list[Option] = field(default_factory=list)
    region: tuple[int, int, int, int] | None = None
    candidates: list[int] = field(default_factory=list)
    messages: list[str] = field(default_factory=list)
    state: str = ""
    highlight: int | None = None
    reprompt: bool = False
    known: tuple[str, ...] = ()  # the words an answer may be (for completion, or a speech grammar)

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind, "text": self.text, "options": [o.to_dict() for o in self.options],
            "region": list(self.region) if self.region else None, "candidates": list(self.candidates),
            "messages": list(self.messages), "state": self.state, "highlight": self.highlight,
            "reprompt": self.reprompt, "known": list(self.known),
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Prompt:
        """The inverse of :meth:`to_dict` (e.g. a prompt that came over the JSON-lines protocol)."""
        region = data.get("region")
        return cls(KindName(str(data["kind"])), data["text"], [Option(**o) for o in data.get("options", [])],
                   (int(region[0]), int(region[1]), int(region[2]), int(region[3])) if region else None,
                   list(data.get("candidates", [])), list(data.get("messages", [])), data.get("state", ""),
                   data.get("highlight"), bool(data.get("reprompt", False)), tuple(data.get("known", ())))


@dataclass(frozen=True)
class Result:
    """How a finished dialogue ended. ``questions`` is the thesis' NOQ."""

    outcome: str
    object: SceneObject | None
    questions: int

    def to_dict(self) -> dict[str, Any]:
        return {"outcome": self.outcome, "object": self.object.to_dict() if self.object else None,
                "questions": self.questions}
