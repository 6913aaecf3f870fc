"""Centralized (CRL) variant of the hand-written 3DMC: one learner, one global reward."""

from __future__ import annotations

from numba import njit

from .envs_3dmc import GOAL, N_ACTION_DIMS, N_STATE, failure, reset, step, success

N_AGENTS = 1
__all__ = ["N_ACTION_DIMS", "N_AGENTS", "N_STATE", "failure", "reset", "rewards", "step", "success"]


@njit
def rewards(s, a, s_next, r):
    """−1 per step, 0 on the step that reaches the joint goal."""
    r[0] = 0.0 if (s_next[0] >= GOAL and s_next[2] >= GOAL) else -1.0
