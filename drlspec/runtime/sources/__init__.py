"""Action-selection sources (the hook knowledge transfer plugs into), one per module;
each registers its name in :data:`..registry.SOURCES`: ``own_policy`` (no transfer), ``cosh``
(control sharing) and ``neash`` (nearby action sharing)."""

from . import cosh, neash, own_policy

__all__ = ["cosh", "neash", "own_policy"]
