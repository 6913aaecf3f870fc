"""Knowledge transfer at action selection (thesis ch. 6): the configuration and its arithmetic.

A :class:`TransferConfig` names a *source of knowledge* — a compiled function ``source(s, v)``
that writes the source's joint physical action at state ``s`` into ``v`` (one entry per action
dimension, already clipped to the action ranges; generated from the spec) — and how the learners
share control with it (docs/code-facts.md §10.3, kicking facts 5):

* **CoSh** (thesis Eq. 6.1): with probability p the source's action is executed instead of the
  learners' own choices (one test number for all agents when ``synchronized``, else one each);
* **NeASh** (Algorithm 6.1): one noise draw n per step (shared by all agents and by both
  proposals when ``synchronized``), a source proposal V_src + (range/ϱ)·n·(1 − p) and a target
  proposal V_greedy + (range/ϱ)·n·p, both clipped and discretised; the source proposal is
  executed if u < p.  NeASh ignores the learners' own exploration;
* **NeASh in index space** (the 2015 dribbling code, :mod:`.sources.neash_index`): the same
  choice between a source and a target proposal, but each perturbs an action *index* — the
  source's by ``index_steps[0]``·n·(1 − p), the greedy one's by ``index_steps[1]``·n′·ε with a
  second draw n′ and the decayed ε of its own schedule.

p starts at ``schedule.x0`` and decays on ``schedule`` (the same forms as exploration).  A
continuous action is discretised to the agent's nearest action-table row (ties go to the later
row, as the original's ``1 + round(V/step + offset)`` rounds halves up).  The helpers here are
plain njit functions used alike by the Python sources (:mod:`.sources.cosh`,
:mod:`.sources.neash`) and the compiled kernel (:mod:`.kernel_transfer`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np

from ._jit import hot
from .config import Schedule

TransferKind = Literal["cosh", "neash"]
NoiseKind = Literal["gaussian", "triangular"]
ActionSpace = Literal["velocity", "index"]
TieKind = Literal["first", "random"]


@dataclass(frozen=True, eq=False)
class TransferConfig:
    """A source of knowledge and how it shares control with the learners.

    ``low``/``high`` (float64[N_ACTION_DIMS]) are the action ranges the perturbed proposals are
    clipped to, and ``high − low`` is NeASh's range; ``noise_scale`` is ϱ (0: no perturbation).
    ``space="index"`` (action source ``neash_index``) perturbs action indices instead:
    ``index_steps`` = (source, target) standard deviations in index steps, weighted by 1 − p and
    by ε of the ``epsilon`` schedule; ``index_ties`` breaks ties of the greedy index.
    """

    kind: TransferKind
    source: Callable[[np.ndarray, np.ndarray], None]
    low: np.ndarray
    high: np.ndarray
    schedule: Schedule
    noise: NoiseKind = "gaussian"
    noise_scale: float = 0.0
    synchronized: bool = True
    space: ActionSpace = "velocity"
    index_steps: tuple[float, float] = (2.0, 1.0)
    epsilon: Schedule | None = None
    index_ties: TieKind = "first"

    def __post_init__(self) -> None:
        low = np.asarray(self.low, dtype=np.float64).ravel()
        high = np.asarray(self.high, dtype=np.float64).ravel()
        if low.shape != high.shape or np.any(high < low):
            raise ValueError("transfer action ranges need one low ≤ high per action dimension")
        if self.noise_scale < 0:
            raise ValueError(f"noise_scale must be ≥ 0 (got {self.noise_scale})")
        if self.space == "index" and (self.kind != "neash" or self.epsilon is None or min(self.index_steps) < 0):
            raise ValueError("index-space transfer is NeASh with an ε schedule and index steps ≥ 0")
        object.__setattr__(self, "low", low)
        object.__setattr__(self, "high", high)

    @property
    def n_action_dims(self) -> int:
        """Length of the source's action vector."""
        return int(self.low.size)


@hot
def nearest_row(table, a_off, n_actions, controls, c_off, n_ctrl, v):
    """The action whose row of ``table`` (flat, from ``a_off``) is nearest to ``v`` at the controls.

    Ties go to the later row: on a 1-D ascending grid that is round-half-up of the grid index.
    """
    best = 0
    best_d = np.inf
    for k in range(n_actions):
        d = 0.0
        for j in range(n_ctrl):
            diff = v[controls[c_off + j]] - table[a_off + k * n_ctrl + j]
            d += diff * diff
        if d <= best_d:
            best_d = d
            best = k
    return best


@hot
def perturb(v, low, high, scale, n, weight, out):
    """out = clip(v + ((high − low)/scale)·n·weight, low, high) per dimension (``scale`` 0: no noise)."""
    for j in range(v.shape[0]):
        x = v[j]
        if scale > 0.0:
            x += (high[j] - low[j]) / scale * n * weight
        out[j] = min(max(x, low[j]), high[j])


@hot
def triangular_draw(u):
    """A symmetric triangular variate on [−½, ½] (mode 0) from one uniform number ``u``.

    Added as ``width·t``, it gives Tri(mode = V, support width ``width``) (docs/code-facts.md §10.3).
    """
    if u < 0.5:
        return 0.5 * (np.sqrt(2.0 * u) - 1.0)
    return 0.5 * (1.0 - np.sqrt(2.0 * (1.0 - u)))


@hot
def noise_draw(rng, triangular):
    """One NeASh noise number: N(0, 1), or the triangular variate of one uniform number."""
    if triangular:
        return triangular_draw(rng.random())
    return rng.standard_normal()


@hot
def index_proposal(a, steps, n, weight, n_actions):
    """clip(round(a + steps·n·weight), 0, n_actions − 1): a nearby action index (halves round up).

    The original's MATLAB round takes halves away from zero; the two differ only below index 0,
    which the clip maps to 0 either way.
    """
    k = np.floor(a + steps * n * weight + 0.5)
    return int(min(max(k, 0.0), n_actions - 1.0))
