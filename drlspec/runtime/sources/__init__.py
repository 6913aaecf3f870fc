"""Action-selection sources (the hook knowledge transfer plugs into), one per module;
each registers its name in :data:`..registry.SOURCES`."""

from . import own_policy

__all__ = ["own_policy"]
