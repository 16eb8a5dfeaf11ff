"""A minimal stand-in for gymnasium (not packaged by Debian): just what swarmnav touches, so
that the path taken where the real package is installed is tested too."""

from . import spaces  # noqa: F401

registry = {}


class Env:
    metadata = {}


class EnvSpec:
    def __init__(self, id, entry_point, kwargs):
        self.id, self.entry_point, self.kwargs = id, entry_point, kwargs


def register(id, entry_point, **kwargs):
    registry[id] = EnvSpec(id, entry_point, kwargs)


def make(id, **kwargs):
    import importlib

    spec = registry[id]
    module, name = spec.entry_point.split(":")
    return getattr(importlib.import_module(module), name)(**{**spec.kwargs, **kwargs})
