"""The one table of inquiry kinds. Adding a kind: one module with its object, one line here
(or :func:`register` from a host's code), and its tests."""

from __future__ import annotations

from ..errors import ItrError, PluginError
from .attribute import COLOR, SHAPE, AttributeKind, attribute_kind
from .base import InquiryKind, KindName
from .best import BestKind
from .choices import CHOOSE, MENU
from .location import LOCATION
from .simple import CONFIRM, SAY, SUBFLOW

__all__ = ["ATTRIBUTE", "BEST_ASKS", "GROUP", "KINDS", "find", "is_attribute", "kind_of", "register"]

GROUP = "inquiry kinds"

#: ``inquiry: attribute`` (with ``attribute: NAME``) asks about any attribute; its kind is the
#: attribute's own (:func:`~.attribute.attribute_kind`), named as the attribute is.
ATTRIBUTE = "attribute"

#: What the policy of a ``best`` state may ask beyond the scene's attributes.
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
    """The kind named ``name`` (see :func:`find`)."""
    kind = find(name)
    if kind is None:
        raise PluginError(f"no such inquiry kind (known: {', '.join(KINDS)}, or an attribute's name)", group=GROUP,
                          plugin=name)
    return kind


def find(name: str) -> InquiryKind | None:
    """The kind a state or a prompt names: a registered kind, else the question about the
    attribute ``name``; ``None`` when it is neither (not a word an attribute may be named)."""
    kind = KINDS.get(name)
    if kind is not None or name == ATTRIBUTE:
        return kind
    try:
        return attribute_kind(name)
    except ItrError:
        return None


def is_attribute(name: object) -> bool:
    """Whether ``name`` names an attribute question (``shape``, ``category``, ...), not another
    kind of question nor a part of a flow."""
    return isinstance(name, str) and isinstance(find(name), AttributeKind)
