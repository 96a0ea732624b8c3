"""What a session's ``understand`` does: a whole description read over every attribute the
scene's objects carry (their values' words, the flow's too), by the reference parser."""

from __future__ import annotations

from ..policies.base import ANY_ATTRIBUTE, asked_attributes
from ..reference.parse import Reference, parse_reference
from .attribute import attribute_kind
from .base import Context

__all__ = ["understand"]


def understand(ctx: Context, text: str) -> Reference:
    """The reference ``text`` makes in ``ctx``'s scene."""
    names = asked_attributes(ctx.scene.objects, (ANY_ATTRIBUTE,))
    return parse_reference(text, {a: attribute_kind(a).values(ctx) for a in names})
