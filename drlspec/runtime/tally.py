"""The optional per-episode index terms of a world (its ``tally``), shared by kernel and reference loop.

A world that scores episodes by more than returns, steps and outcome (the dribbling
fitness counts fault steps and reads the final robot x) defines ``N_TERMS`` and an njit
``tally(s_next, terms)`` called after every step with that episode's ``terms`` row (zeroed
when the episode starts). Worlds without it get :func:`no_tally` and ``N_TERMS`` = 0.
"""

from __future__ import annotations

from typing import Any

from numba import njit


@njit(cache=True)
def no_tally(s, terms):
    """The tally of a world without per-episode index terms."""


def world_tally(world: Any) -> Any:
    """The world's ``tally(s_next, terms)``, else :func:`no_tally`."""
    return getattr(world, "tally", no_tally)


def world_terms(world: Any) -> int:
    """How many per-episode index terms the world's ``tally`` writes (``N_TERMS``, default 0)."""
    return int(getattr(world, "N_TERMS", 0))
