"""Learners, one per module; each registers its config class in :data:`..registry.LEARNERS`."""

from . import fuzzy_q, sarsa

__all__ = ["fuzzy_q", "sarsa"]
