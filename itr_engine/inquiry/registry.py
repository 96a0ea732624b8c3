"""The one table of inquiry kinds. Adding a kind: one module with its object, one line here
(or :func:`register` from a host's code), and its tests.

The table is the registry's (:class:`itr_engine.plugins.Registry`), made from the built-ins
on first use: each engine's registry has its own, so a kind one host registers is not seen
by another engine, and a test registers into a ``Registry()`` of its own. The functions here
take ``registry=``; without it they use :func:`itr_engine.plugins.current`.
"""

from __future__ import annotations

import threading
from collections.abc import Iterator, Mapping

from ..errors import ItrError, PluginError
from ..plugins import Registry, current
from .attribute import COLOR, SHAPE, AttributeKind, attribute_kind
from .base import GROUP, InquiryKind, KindName
from .best import BestKind
from .choices import CHOOSE, MENU
from .location import LOCATION
from .simple import CONFIRM, SAY, SUBFLOW

__all__ = ["ATTRIBUTE", "BEST_ASKS", "GROUP", "KINDS", "find", "is_attribute", "kind_of", "kinds", "register"]

#: ``inquiry: attribute`` (with ``attribute: NAME``) asks about any attribute; its kind is the
#: attribute's own (:func:`~.attribute.attribute_kind`), named as the attribute is.
ATTRIBUTE = "attribute"

#: What the policy of a ``best`` state may ask beyond the scene's attributes.
BEST_ASKS: dict[str, InquiryKind] = {"shape": SHAPE, "color": COLOR, "location": LOCATION}

_LOCK = threading.Lock()  # a check and an add, one at a time


def _builtins() -> dict[str, InquiryKind]:
    return {k.name: k for k in (SHAPE, COLOR, LOCATION, BestKind(KindName("best"), asks=BEST_ASKS), CHOOSE, CONFIRM,
                                MENU, SAY, SUBFLOW)}


def _table(registry: Registry | None) -> dict[str, InquiryKind]:
    return (registry or current()).table(GROUP, _builtins)


def kinds(registry: Registry | None = None) -> Mapping[str, InquiryKind]:
    """The kinds of ``registry`` (default: the current one), by name."""
    return dict(_table(registry))


class _Kinds(Mapping[str, InquiryKind]):
    """The current registry's kinds, read-only (:func:`register` adds one)."""

    def __getitem__(self, name: str) -> InquiryKind:
        return _table(None)[name]

    def __iter__(self) -> Iterator[str]:
        return iter(list(_table(None)))

    def __len__(self) -> int:
        return len(_table(None))


#: The kinds of the current registry, by name (a read-only view).
KINDS: Mapping[str, InquiryKind] = _Kinds()


def register(kind: InquiryKind, *, registry: Registry | None = None, replace: bool = False) -> InquiryKind:
    """Add ``kind`` to ``registry``'s table (default: the current one; flows loaded with it
    may then name it in ``inquiry:``); returns it. A name the table holds already (a built-in
    such as ``say``, or a kind registered before) is a PluginError unless ``replace=True``,
    which puts ``kind`` in its place for flows loaded afterwards."""
    if not isinstance(kind, InquiryKind):
        raise PluginError(f"is a {type(kind).__name__}, not an InquiryKind", group=GROUP, plugin=repr(kind))
    table = _table(registry)
    with _LOCK:
        if kind.name in table and not replace:
            raise PluginError(f"is registered already (as {table[kind.name]!r}); register(kind, replace=True) "
                              "replaces it", group=GROUP, plugin=kind.name)
        table[kind.name] = kind
    return kind


def kind_of(name: str, *, registry: Registry | None = None) -> InquiryKind:
    """The kind named ``name`` (see :func:`find`)."""
    kind = find(name, registry=registry)
    if kind is None:
        raise PluginError(f"no such inquiry kind (known: {', '.join(_table(registry))}, or an attribute's name)",
                          group=GROUP, plugin=name)
    return kind


def find(name: str, *, registry: Registry | None = None) -> InquiryKind | None:
    """The kind a state or a prompt names: a registered kind, else the question about the
    attribute ``name``; ``None`` when it is neither (not a word an attribute may be named)."""
    kind = _table(registry).get(name)
    if kind is not None or name == ATTRIBUTE:
        return kind
    try:
        return attribute_kind(name, registry=registry)
    except ItrError:
        return None


def is_attribute(name: object) -> bool:
    """Whether ``name`` names an attribute question (``shape``, ``category``, ...), not another
    kind of question nor a part of a flow."""
    return isinstance(name, str) and isinstance(find(name), AttributeKind)
