"""Stage 4.5 rules of when and how much a learner learns within an episode, and when a run gives up.

They state what the in-walk kicking code does (``../shared/research/kicking-facts.md`` facts 1
and 4) in general terms: an update gate over the state, a per-episode learning-rate ramp and
an early-abort rule. Each is optional; without it every step updates with the full α and no
episode is cut.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from drlspec.spec.common import Expression, PositiveInt, Strict


class UpdateGate(Strict):
    """Which steps update the learners (run-level: one gate for every learner).

    On a step where the gate is closed no update is made and no eligibility trace decays, but
    every learner still chooses a′ and (s, a) moves on to (s′, a′), so the next open step
    updates the pair of the step before it (kicking: no learning while the ball rolls, one
    update when it stops or a goal is scored).
    """

    when: Expression
    """A condition over the post-step state s′ (as the rewards read it): the step updates where it holds."""
    on_terminal: bool = True
    """Also update the step whose s′ passes the success or the failure test (an episode's last update)."""


class AlphaRamp(Strict):
    """A per-episode ramp of the learning rate: step k of an episode learns with α·(1 − (1 − start)·keep^(k−1)).

    The ramp restarts with every episode and advances on every step, updated or not (kicking's
    ``ca``: 1/N_m of α on the first step, about α after five).
    """

    start: Literal["one_over_actions"] | Annotated[float, Field(gt=0, le=1)]
    """The factor of an episode's first step: `one_over_actions` (1/N, N the agent's number of actions) or a number."""
    keep: Annotated[float, Field(ge=0, lt=1)] = 0.5
    """Every step multiplies the remaining gap 1 − factor by this (0.5: the gap halves)."""


class EarlyAbort(Strict):
    """A run that gives up: past a fraction of its episodes, without a success so far, episodes are cut short.

    From 0-based episode ⌊after·E⌋ on, while no earlier episode's last state passed
    ``unless``, every episode ends after ``steps`` steps (the kicking code's ``RL.break``).
    """

    after: Annotated[float, Field(gt=0, lt=1)]
    """Fraction of the run's episodes before the rule applies (0.5: from the second half on)."""
    unless: Expression
    """A condition on an episode's last state; once one episode ended in a state passing it, nothing is cut."""
    steps: PositiveInt = 1
    """How many steps a cut episode lasts."""
