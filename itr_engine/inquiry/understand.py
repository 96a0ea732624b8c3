"""What a session's ``understand`` does: a whole description read over every attribute the
scene's objects carry (their values' words, the flow's too), by the flow's reference parser
(a plug-in of the ``itr_engine.parsers`` group; ``rules`` by default)."""

from __future__ import annotations

from ..errors import PluginError
from ..plugins import guarded
from ..reference.parse import GROUP, Reference, ReferenceParser
from .attribute import scene_lexicons
from .base import Context

__all__ = ["understand"]


def understand(ctx: Context, text: str, parser: ReferenceParser, asked: str = "") -> Reference:
    """The reference ``text`` makes in ``ctx``'s scene, as ``parser`` reads it, at a question
    about ``asked`` (its lexicon first; a word with two meanings read as the scene and the
    question say: :func:`~.attribute.one_meaning`). A parser that raises or returns something
    else is a PluginError naming it."""
    lexicons = scene_lexicons(ctx, asked)
    name = getattr(parser, "name", type(parser).__name__)
    ref = guarded(lambda: parser.parse(text, lexicons, ctx.locale), group=GROUP, plugin=name)
    if not isinstance(ref, Reference):
        raise PluginError(f"returned {type(ref).__name__}, not a Reference", group=GROUP, plugin=name)
    return ref
