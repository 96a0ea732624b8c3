"""The one table of inquiry kinds. Adding a kind: one module with its object, one line here
(or :func:`register` from a host's code), and its tests."""

from __future__ import annotations

from ..errors import PluginError
from .attribute import COLOR, SHAPE
from .base import InquiryKind, KindName
from .best import BestKind
from .choices import CHOOSE, MENU
from .location import LOCATION
from .simple import CONFIRM, SAY, SUBFLOW

__all__ = ["BEST_ASKS", "GROUP", "KINDS", "kind_of", "register"]

GROUP = "inquiry kinds"

#: What the policy of a ``best`` state may ask, each with its own prompt.
BEST_ASKS: dict[str, InquiryKind] = {"shape": SHAPE, "color": COLOR, "location": LOCATION}

KINDS: dict[str, InquiryKind] = {k.name: k for k in (
    SHAPE, COLOR, LOCATION, BestKind(KindName("best"), asks=BEST_ASKS), CHOOSE, CONFIRM, MENU, SAY, SUBFLOW)}


def register(kind: InquiryKind) -> InquiryKind:
    """Add ``kind`` to the table (flows may then name it in ``inquiry:``); returns it."""
    if not isinstance(kind, InquiryKind):
        raise PluginError(f"is a {type(kind).__name__}, not an InquiryKind", group=GROUP, plugin=repr(kind))
    KINDS[kind.name] = kind
    return kind


def kind_of(name: str) -> InquiryKind:
    """The kind named ``name``."""
    try:
        return KINDS[name]
    except KeyError:
        raise PluginError(f"no such inquiry kind (known: {', '.join(KINDS)})", group=GROUP, plugin=name) from None
