"""A safe YAML loader with YAML 1.2 booleans (``yes``, ``no``, ``on`` stay strings)."""

from __future__ import annotations

import re

import yaml

__all__ = ["Yaml12Loader", "load_yaml12"]

_CORE = "tag:yaml.org,2002:"
_BOOL_12 = re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$")


class Yaml12Loader(yaml.SafeLoader):
    """SafeLoader with YAML 1.2 booleans: only true/false, so yes/no/on/off stay words."""


Yaml12Loader.yaml_implicit_resolvers = {
    first: [(tag, _BOOL_12 if tag == f"{_CORE}bool" else regexp) for tag, regexp in resolvers]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
for _first in "yYnNoO":
    Yaml12Loader.yaml_implicit_resolvers[_first] = [
        (t, r) for t, r in Yaml12Loader.yaml_implicit_resolvers.get(_first, []) if t != f"{_CORE}bool"
    ]


class _FastLoader(getattr(yaml, "CSafeLoader", Yaml12Loader)):  # type: ignore[misc]
    """libyaml's C parser (about 8x faster) with the same YAML 1.2 resolvers, for packaged
    data; flow files keep the pure-Python loader, whose errors and positions we report."""


_FastLoader.yaml_implicit_resolvers = Yaml12Loader.yaml_implicit_resolvers


def load_yaml12(text: str) -> object:
    """Parse trusted YAML text (packaged data) with YAML 1.2 booleans."""
    return yaml.load(text, Loader=_FastLoader)
