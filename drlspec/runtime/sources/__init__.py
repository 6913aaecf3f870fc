"""Action-selection sources (the hook knowledge transfer plugs into), one per module;
each registers its name in :data:`..registry.SOURCES`: ``own_policy`` (no transfer), ``cosh``
(control sharing), ``neash`` (nearby action sharing) and ``neash_index`` (the same over
action indices, the 2015 dribbling code)."""

from . import cosh, neash, neash_index, own_policy

__all__ = ["cosh", "neash", "neash_index", "own_policy"]
