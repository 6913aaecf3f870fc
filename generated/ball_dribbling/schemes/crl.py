"""CRL: one agent over 5 × 5 × 5 = 125 joint actions, noiseless simulator.

Generated from specs/dribbling.yaml (centralized scheme); do not edit.
- central: controls v_x, v_y, v_theta; observes rho, gamma, phi
"""

from __future__ import annotations

import numpy as np
from drlspec.runtime.config import Coordination, Exploration, LearnerConfig, RunConfig, Schedule
from drlspec.runtime.features import TabularGrid
from numba import njit

from ..env_crl import (
    N_ACTION_DIMS,
    N_STATE,
    N_TERMS,
    episode_indices,
    failure,
    gamma_th,
    phi_th,
    reset,
    rho_th,
    step,
    success,
    tally,
    vx_fast,
)

__all__ = [
    "EXPERIMENT",
    "N_ACTION_DIMS",
    "N_AGENTS",
    "N_STATE",
    "N_TERMS",
    "RUN",
    "UNSUPPORTED",
    "episode_indices",
    "failure",
    "reset",
    "rewards",
    "step",
    "success",
    "tally",
]

LABEL = "CRL"
AGENTS = ["central"]
N_AGENTS = 1
REFERENCE = 34.93
UNSUPPORTED: list[str] = []


@njit
def rewards(s, a, s_next, r):
    """One reward per learner, in the order of AGENTS."""
    rho = s_next[0]
    gamma = s_next[1]
    phi = s_next[2]
    v_x = a[0]
    r[0] = 1.0 if rho < rho_th and abs(gamma) < gamma_th / 3.0 and abs(phi) < phi_th / 3.0 and v_x >= vx_fast else -1.0


LEARNERS = (
    LearnerConfig(  # central
        features=TabularGrid((np.linspace(0.0, 600.0, 13), np.linspace(-40.0, 40.0, 9), np.linspace(-40.0, 40.0, 9))),
        state_idx=np.array([0, 1, 2]),
        action_values=np.array(
            [
                [0.0, -40.0, -40.0],
                [0.0, -40.0, -20.0],
                [0.0, -40.0, 0.0],
                [0.0, -40.0, 20.0],
                [0.0, -40.0, 40.0],
                [0.0, -20.0, -40.0],
                [0.0, -20.0, -20.0],
                [0.0, -20.0, 0.0],
                [0.0, -20.0, 20.0],
                [0.0, -20.0, 40.0],
                [0.0, 0.0, -40.0],
                [0.0, 0.0, -20.0],
                [0.0, 0.0, 0.0],
                [0.0, 0.0, 20.0],
                [0.0, 0.0, 40.0],
                [0.0, 20.0, -40.0],
                [0.0, 20.0, -20.0],
                [0.0, 20.0, 0.0],
                [0.0, 20.0, 20.0],
                [0.0, 20.0, 40.0],
                [0.0, 40.0, -40.0],
                [0.0, 40.0, -20.0],
                [0.0, 40.0, 0.0],
                [0.0, 40.0, 20.0],
                [0.0, 40.0, 40.0],
                [25.0, -40.0, -40.0],
                [25.0, -40.0, -20.0],
                [25.0, -40.0, 0.0],
                [25.0, -40.0, 20.0],
                [25.0, -40.0, 40.0],
                [25.0, -20.0, -40.0],
                [25.0, -20.0, -20.0],
                [25.0, -20.0, 0.0],
                [25.0, -20.0, 20.0],
                [25.0, -20.0, 40.0],
                [25.0, 0.0, -40.0],
                [25.0, 0.0, -20.0],
                [25.0, 0.0, 0.0],
                [25.0, 0.0, 20.0],
                [25.0, 0.0, 40.0],
                [25.0, 20.0, -40.0],
                [25.0, 20.0, -20.0],
                [25.0, 20.0, 0.0],
                [25.0, 20.0, 20.0],
                [25.0, 20.0, 40.0],
                [25.0, 40.0, -40.0],
                [25.0, 40.0, -20.0],
                [25.0, 40.0, 0.0],
                [25.0, 40.0, 20.0],
                [25.0, 40.0, 40.0],
                [50.0, -40.0, -40.0],
                [50.0, -40.0, -20.0],
                [50.0, -40.0, 0.0],
                [50.0, -40.0, 20.0],
                [50.0, -40.0, 40.0],
                [50.0, -20.0, -40.0],
                [50.0, -20.0, -20.0],
                [50.0, -20.0, 0.0],
                [50.0, -20.0, 20.0],
                [50.0, -20.0, 40.0],
                [50.0, 0.0, -40.0],
                [50.0, 0.0, -20.0],
                [50.0, 0.0, 0.0],
                [50.0, 0.0, 20.0],
                [50.0, 0.0, 40.0],
                [50.0, 20.0, -40.0],
                [50.0, 20.0, -20.0],
                [50.0, 20.0, 0.0],
                [50.0, 20.0, 20.0],
                [50.0, 20.0, 40.0],
                [50.0, 40.0, -40.0],
                [50.0, 40.0, -20.0],
                [50.0, 40.0, 0.0],
                [50.0, 40.0, 20.0],
                [50.0, 40.0, 40.0],
                [75.0, -40.0, -40.0],
                [75.0, -40.0, -20.0],
                [75.0, -40.0, 0.0],
                [75.0, -40.0, 20.0],
                [75.0, -40.0, 40.0],
                [75.0, -20.0, -40.0],
                [75.0, -20.0, -20.0],
                [75.0, -20.0, 0.0],
                [75.0, -20.0, 20.0],
                [75.0, -20.0, 40.0],
                [75.0, 0.0, -40.0],
                [75.0, 0.0, -20.0],
                [75.0, 0.0, 0.0],
                [75.0, 0.0, 20.0],
                [75.0, 0.0, 40.0],
                [75.0, 20.0, -40.0],
                [75.0, 20.0, -20.0],
                [75.0, 20.0, 0.0],
                [75.0, 20.0, 20.0],
                [75.0, 20.0, 40.0],
                [75.0, 40.0, -40.0],
                [75.0, 40.0, -20.0],
                [75.0, 40.0, 0.0],
                [75.0, 40.0, 20.0],
                [75.0, 40.0, 40.0],
                [100.0, -40.0, -40.0],
                [100.0, -40.0, -20.0],
                [100.0, -40.0, 0.0],
                [100.0, -40.0, 20.0],
                [100.0, -40.0, 40.0],
                [100.0, -20.0, -40.0],
                [100.0, -20.0, -20.0],
                [100.0, -20.0, 0.0],
                [100.0, -20.0, 20.0],
                [100.0, -20.0, 40.0],
                [100.0, 0.0, -40.0],
                [100.0, 0.0, -20.0],
                [100.0, 0.0, 0.0],
                [100.0, 0.0, 20.0],
                [100.0, 0.0, 40.0],
                [100.0, 20.0, -40.0],
                [100.0, 20.0, -20.0],
                [100.0, 20.0, 0.0],
                [100.0, 20.0, 20.0],
                [100.0, 20.0, 40.0],
                [100.0, 40.0, -40.0],
                [100.0, 40.0, -20.0],
                [100.0, 40.0, 0.0],
                [100.0, 40.0, 20.0],
                [100.0, 40.0, 40.0],
            ]
        ),
        controls=np.array([0, 1, 2]),
        alpha=0.5,
        gamma=0.99,
        lam=0.9,
        exploration=Exploration("egreedy", Schedule(0.3, "pct5", 10.0), ties="random"),
        trace="replacing",
        trace_update="single",
        q_init=0.0,
    ),
)

RUN = RunConfig(
    learners=LEARNERS,
    coordination=Coordination(
        kind="ind",
    ),
    max_steps=5000,
    run_step_budget=0,
    sync_exploration=False,
    rbf_cutoff=4.0,
)

EXPERIMENT = {
    "runs": 25,
    "episodes": 2000,
    "seed": 2015,
    "performance": {
        "kind": "simulator",
        "name": "fitness",
        "aggregate": "global",
        "higher_is_better": False,
        "threshold": 35.0,
        "curve_window": None,
        "threshold_strict": False,
        "threshold_count": 1,
    },
    "final_window": 0.3,
    "early_abort": None,
    "run_step_budget": 0,
}
