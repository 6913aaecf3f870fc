"""Episode-side learning rules shared by the kernel and the reference loop.

* The **update gate**: a world (a generated scheme module) may define an njit
  ``update_gate(s, a, s_next) -> bool``; on a step where it is false no update is made and
  no trace decays, but a′ is still chosen and the step moves on (kicking: no learning while
  the ball rolls, one update when it stops or a goal is scored). Worlds without one get
  :func:`always_update`.
* The **early-abort rule** (RL.break of the kicking code): a world may define an njit
  ``abort_unless(s) -> bool`` read on every episode's last state; with
  ``RunConfig.early_abort_after`` > 0, once the run is past that fraction of its episodes
  and no episode so far ended in a state passing it, every episode is cut to
  ``early_abort_steps`` steps. Worlds without one get :func:`never_reached`.
* The **learning-rate ramp**: step k of an episode learns with
  α·(1 − (1 − ramp_start)·ramp_keep^(k−1)); :func:`ramp_factor` and :func:`ramp_advance`
  keep the gap 1 − factor per learner, so both loops compute it with the same arithmetic.
"""

from __future__ import annotations

from typing import Any

from numba import njit, types

from ._jit import hot
from .codes import F_RAMP0, F_RAMPK, L_FIXFIRST

_arr = types.float64[::1]
GATE_SIG = types.boolean(_arr, _arr, _arr)
"""Signature of ``update_gate(s, a, s_next)``."""
UNLESS_SIG = types.boolean(_arr)
"""Signature of ``abort_unless(s)``."""


@njit(cache=True)
def always_update(s, a, s_next):
    """The gate of a world that learns on every step."""
    return True


@njit(cache=True)
def never_reached(s):
    """The abort test of a world without one (only read when the rule is on)."""
    return False


def world_gate(world: Any) -> Any:
    """The world's ``update_gate``, else :func:`always_update`."""
    return getattr(world, "update_gate", always_update)


def world_abort_unless(world: Any) -> Any:
    """The world's ``abort_unless``, else :func:`never_reached`."""
    return getattr(world, "abort_unless", never_reached)


@hot
def ramp_factor(gap):
    """The learning-rate factor of the current step: 1 − gap."""
    return 1.0 - gap


@hot
def ramp_advance(gap, keep):
    """The gap of the next step."""
    return gap * keep


@njit(cache=True)
def abort_from(after, episodes):
    """The first 0-based episode the early-abort rule may cut (``episodes``, i.e. never, when it is off)."""
    return int(after * episodes) if after > 0.0 else episodes


@hot
def start_ramp(lr, ramp, gaps):
    """Every learner's ramp at an episode's first step: gap 1 − ramp_start."""
    for m in range(lr.ints.shape[0]):
        gaps[m] = 1.0 - lr.floats[m, F_RAMP0]
        ramp[m] = ramp_factor(gaps[m])


@hot
def advance_ramps(lr, ramp, gaps):
    """Every learner's ramp for the next step (advanced on every step, updated or not)."""
    for m in range(lr.ints.shape[0]):
        gaps[m] = ramp_advance(gaps[m], lr.floats[m, F_RAMPK])
        ramp[m] = ramp_factor(gaps[m])


@hot
def fix_first_actions(lr, actions):
    """Learners with a fixed first action execute it at an episode's start, whatever was chosen."""
    for m in range(lr.ints.shape[0]):
        if lr.ints[m, L_FIXFIRST] >= 0:
            actions[m] = lr.ints[m, L_FIXFIRST]
