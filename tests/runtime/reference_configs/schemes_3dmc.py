"""The ten 3DMC schemes of docs/code-facts.md §3.5 as :class:`RunConfig` objects (tests only).

Results-era settings: accumulating traces with the double decay-and-accumulate
(``results_era_double``), ε-greedy ×0.99 per episode, random tie-breaking, CA probability of
a separately sampled Boltzmann(1 + 1e−5) action with c = 1 − min p + 1e−6 / min p + 1e−6
lagged one transition, RBF-lenient temperatures with the pre-decay test and no "both
negative" clause, run-level abort at 600,000 steps.
"""

from __future__ import annotations

import itertools
from types import ModuleType
from typing import Any

import numpy as np

from drlspec.runtime.config import (
    Coordination,
    CoordKind,
    Exploration,
    LearnerConfig,
    RunConfig,
    Schedule,
    TraceUpdate,
)
from drlspec.runtime.features import DEFAULT_CUTOFF, RBFGrid

from . import envs_3dmc, envs_3dmc_crl

__all__ = ["DEFAULT_CUTOFF", "SCHEMES", "env_for", "grid", "scheme"]

POS, VEL = (-1.2, 0.6, 9), (-0.07, 0.07, 6)
FORCES = np.array([-1.0, 0.0, 1.0])
CRL9 = np.array(list(itertools.product(FORCES, FORCES)))
CRL5 = np.array([[0, 0], [-1, 0], [1, 0], [0, -1], [0, 1]], dtype=np.float64)
RUN_STEP_BUDGET = 5000 * 300 * 2 // 5

# label: (alpha, lambda, eps0, k, beta)
SCHEMES: dict[str, tuple[float, float, float, float, float]] = {
    "CRL-5a": (0.25, 0.95, 0.06, 0, 0),
    "CRL-9a": (0.20, 0.95, 0.06, 0, 0),
    "DRL-ObsF-Ind": (0.20, 0.95, 0.06, 0, 0),
    "DRL-ObsL-Ind": (0.25, 0.80, 0.06, 0, 0),
    "DRL-ObsL-CAdec": (0.15, 0.90, 0.05, 0, 0),
    "DRL-ObsL-CAinc": (0.20, 0.80, 0.06, 0, 0),
    "DRL-ObsL-Lenient": (0.10, 0.95, 0.04, 3.5, 0.80),
    "DRL-ObsF-CAdec": (0.20, 0.95, 0.05, 0, 0),
    "DRL-ObsF-CAinc": (0.30, 0.95, 0.02, 0, 0),
    "DRL-ObsF-Lenient": (0.15, 0.95, 0.10, 3.0, 0.75),
}


def grid(n_vars: int) -> RBFGrid:
    """3DMC RBF grid over (x, ẋ[, y, ẏ]) (docs/code-facts.md §3.4)."""
    spec = [POS, VEL] * (n_vars // 2)
    return RBFGrid.uniform([s[0] for s in spec], [s[1] for s in spec], [s[2] for s in spec])


def _learner(
    feat: RBFGrid,
    sidx: list[int],
    table: np.ndarray,
    controls: list[int],
    alpha: float,
    lam: float,
    eps0: float,
    trace_update: TraceUpdate,
) -> LearnerConfig:
    expl = Exploration("egreedy", Schedule(eps0, "multiplicative", 0.99))
    return LearnerConfig(
        feat, np.asarray(sidx), table, np.asarray(controls), alpha, 0.99, lam, expl, "accumulating", trace_update
    )


def scheme(
    label: str, trace_update: TraceUpdate = "results_era_double", cutoff: float = DEFAULT_CUTOFF, **overrides
) -> RunConfig:
    """RunConfig of one §3.5 scheme; ``overrides`` replace RunConfig fields."""
    alpha, lam, eps0, k, beta = SCHEMES[label]
    learners: tuple[LearnerConfig, ...]
    if label.startswith("CRL"):
        table = CRL9 if label == "CRL-9a" else CRL5
        learners = (_learner(grid(4), [0, 1, 2, 3], table, [0, 1], alpha, lam, eps0, trace_update),)
    else:
        joint = "ObsF" in label
        sx, sy = ([0, 1, 2, 3], [0, 1, 2, 3]) if joint else ([0, 1], [2, 3])
        feat = grid(4 if joint else 2)
        col = FORCES.reshape(3, 1)
        learners = (
            _learner(feat, sx, col, [0], alpha, lam, eps0, trace_update),
            _learner(feat, sy, col, [1], alpha, lam, eps0, trace_update),
        )
    kind: CoordKind = "ind"
    if "CAdec" in label:
        kind = "cadec"
    elif "CAinc" in label:
        kind = "cainc"
    elif "Lenient" in label:
        kind = "lenient"
    coord = Coordination(kind=kind, lenient_k=k or 1.0, lenient_beta=beta or 0.9)
    kw: dict[str, Any] = {"max_steps": 5000, "run_step_budget": RUN_STEP_BUDGET, "rbf_cutoff": cutoff}
    kw.update(overrides)
    return RunConfig(learners, coord, **kw)


def env_for(label: str) -> ModuleType:
    """The matching hand-written environment module."""
    return envs_3dmc_crl if label.startswith("CRL") else envs_3dmc
