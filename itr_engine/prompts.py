"""What a session shows: ``Prompt``, ``Option`` and ``Result`` (public API types)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, NewType

from .checked import Fields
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

    @classmethod
    def from_dict(cls, data: Any, where: str = "an option") -> Option:
        """The inverse of :meth:`to_dict`, checked: an :class:`~itr_engine.ItrError` names the field."""
        f = Fields(data, where, ("key", "label"))
        detection = f.data.get("detection_id")
        if isinstance(detection, bool) or not isinstance(detection, str | int | None):
            raise f.bad(f"detection_id must be text, a whole number or null, not {str(detection)[:40]!r}")
        return cls(f.text("key"), f.text("label"), f.integer("object_id", default=None, optional=True), detection)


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
    def from_dict(cls, data: Any, where: str = "a prompt") -> Prompt:
        """The inverse of :meth:`to_dict` (e.g. a prompt that came over the JSON-lines protocol),
        checked: ``kind`` and ``text`` must be there, the rest may be left out (their defaults);
        a value of the wrong type, a number that is not finite, ``None`` where none may be, is an
        :class:`~itr_engine.ItrError` naming the field. Keys it does not know are left out."""
        f = Fields(data, where, ("kind", "text"))
        region = f.numbers("region", 4, default=None, optional=True)
        options = [Option.from_dict(o, f"{where}: options[{i}]") for i, o in enumerate(f.items("options", default=[]))]
        return cls(KindName(f.text("kind")), f.text("text"), options,
                   (int(region[0]), int(region[1]), int(region[2]), int(region[3])) if region else None,
                   f.integers("candidates", default=[]), list(f.texts("messages", default=[])),
                   f.text("state", default=""), f.integer("highlight", default=None, optional=True),
                   f.flag("reprompt", default=False), f.texts("known", default=()))

@dataclass(frozen=True)
class Result:
    """How a finished dialogue ended. ``questions`` is the thesis' NOQ."""

    outcome: str
    object: SceneObject | None
    questions: int

    def to_dict(self) -> dict[str, Any]:
        return {"outcome": self.outcome, "object": self.object.to_dict() if self.object else None,
                "questions": self.questions}

    @classmethod
    def from_dict(cls, data: Any, where: str = "a result") -> Result:
        """The inverse of :meth:`to_dict`, checked (the object as :meth:`SceneObject.from_dict`
        checks one): an :class:`~itr_engine.ItrError` names the field."""
        f = Fields(data, where, ("outcome", "object", "questions"))
        obj = f.data["object"]
        return cls(f.text("outcome"), None if obj is None else SceneObject.from_dict(obj, source=f"{where}: object"),
                   f.integer("questions", 0))
