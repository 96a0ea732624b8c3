"""The dialogue's narrowing state: what the answers so far have left, apart from the session.

Inquiry kinds change a :class:`Narrowing` and nothing else of a session; a snapshot
keeps its fields as they are, so a restored session narrows on from where it was. What only
one kind remembers (a location question's region, a menu's last key) is that kind's own slot
(``kinds``, by the kind's name): the narrowing resets the slots and never reads them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from ..scene import Scene

if TYPE_CHECKING:
    from .slots import KindState

__all__ = ["Guards", "Narrowing"]

#: The guards an answer sets: named booleans, and ``matched`` (a number).
Guards = dict[str, bool | int]


@dataclass(slots=True)
class Narrowing:
    """Candidates and what led to them.

    ``slots`` the attribute values heard (``{"shape": "square"}``),
    ``asked`` the keys of a policy's questions so far, ``history`` the candidates before
    each counted answer (for ``reset: last``), ``rejected`` objects the person said "no"
    to, ``corrected`` the candidates a correction at "is this it?" or a choice left ("no, I
    meant the blue one"): the next reset starts from them; ``kinds`` each kind's own slot (a
    location question's region, a menu's last key: ``InquiryKind.own_state``);
    ``notes`` what the engine says about the answer just applied (a description that did not
    fit as said), which the session says before its next prompt.
    """

    candidates: list[int]
    slots: dict[str, str] = field(default_factory=dict)
    asked: list[str] = field(default_factory=list)
    history: list[list[int]] = field(default_factory=list)
    rejected: list[int] = field(default_factory=list)
    corrected: list[int] | None = None
    kinds: dict[str, KindState] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)  # said before the next prompt, then dropped (no snapshot keeps them)

    @classmethod
    def of(cls, scene: Scene, rejected: list[int] | None = None) -> Narrowing:
        """A fresh inquiry over ``scene``: every object not ``rejected`` is a candidate."""
        out = cls([], rejected=list(rejected or []))
        out.reset(scene)
        return out

    def reset(self, scene: Scene) -> None:
        """Start the inquiry again; the rejections stay. After a correction, from what it left,
        with what was said kept (the corrected value replacing the old one)."""
        rejected = set(self.rejected)
        corrected = [i for i in self.corrected or () if i not in rejected]
        self.candidates = corrected or [i for i in scene.ids if i not in rejected]
        self.reset_kinds(scene)
        if not corrected:
            self.slots = {}
        self.asked = list(self.slots)
        self.history = []
        self.corrected = None

    def reset_kinds(self, scene: Scene) -> None:
        """Every kind's own slot starts again (a location halving asks from the whole scene)."""
        for slot in self.kinds.values():
            slot.reset(scene)

    def undo(self, scene: Scene) -> None:
        """Back to the candidates as they were before the last answer (a ``reset: last`` state)."""
        if not self.history:
            self.reset(scene)
            return
        rejected = set(self.rejected)
        self.candidates = [i for i in self.history.pop() if i not in rejected]
        if self.asked:
            self.asked.pop()

    def filter_to(self, matches: list[int]) -> Guards:
        """Narrow the candidates to ``matches`` unless that would leave none; the guards that hold."""
        if matches:
            self.candidates = list(matches)
        return {"matched": len(matches), "found": bool(matches), "none_found": not matches,
                "unique": len(matches) == 1, "ambiguous": len(matches) > 1}

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-able fields, shared with nothing; each kind's slot under its name, as the
        kind writes it (``notes`` are not kept)."""
        return {"candidates": list(self.candidates), "slots": dict(self.slots), "asked": list(self.asked),
                "history": [list(h) for h in self.history], "rejected": list(self.rejected),
                "corrected": list(self.corrected) if self.corrected is not None else None,
                "kinds": {name: slot.to_dict() for name, slot in self.kinds.items()}}
