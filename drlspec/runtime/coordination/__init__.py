"""Coordination schemes, one per module; each registers its ``kind`` in :data:`..registry.COORDINATIONS`."""

from . import ca, independent, lenient

__all__ = ["ca", "independent", "lenient"]
