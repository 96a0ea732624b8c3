"""Understanding a whole description: a rule-based reference parser and its resolution.

``parse_reference(text, lexicons)`` reads "the red mug next to the plate" into a
:class:`Reference`; ``resolve(ref, scene, candidates)`` finds the objects it fits.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..lazy import exports

if TYPE_CHECKING:
    from .parse import Reference as Reference
    from .parse import parse_reference as parse_reference
    from .resolution import resolve as resolve

__getattr__, __dir__ = exports(__name__, globals())
