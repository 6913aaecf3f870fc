"""CRL: one agent over the 5 × 3 = 15 joint actions.

Generated from specs/ball_pushing.yaml (centralized scheme); do not edit.
- central: controls v_x, d_omega; observes rho, gamma, phi, omega
"""

from __future__ import annotations

import numpy as np
from drlspec.runtime.config import Coordination, Exploration, LearnerConfig, RunConfig, Schedule
from drlspec.runtime.features import RBFGrid
from numba import njit

from ..env import N_ACTION_DIMS, N_STATE, angle_max, failure, half_goal, reset, rho_max, step, success

__all__ = [
    "EXPERIMENT",
    "N_ACTION_DIMS",
    "N_AGENTS",
    "N_STATE",
    "RUN",
    "UNSUPPORTED",
    "failure",
    "reset",
    "rewards",
    "step",
    "success",
]

LABEL = "CRL"
AGENTS = ["central"]
N_AGENTS = 1
REFERENCE = 62.15
UNSUPPORTED: list[str] = []


@njit
def rewards(s, a, s_next, r):
    """One reward per learner, in the order of AGENTS."""
    rho = s_next[0]
    gamma = s_next[1]
    phi = s_next[2]
    goal = s_next[10]
    goal_offset = s_next[11]
    r[0] = (
        10.0 * (1.1 - goal_offset / half_goal)
        if goal > 0.0
        else -(rho_max * rho + angle_max * abs(gamma) + angle_max * abs(phi)) / (rho_max**2.0 + 2.0 * angle_max**2.0)
    )


LEARNERS = (
    LearnerConfig(  # central
        features=RBFGrid(
            centres=(
                np.linspace(0.0, 800.0, 5),
                np.array([-45.0, -15.0, 0.0, 15.0, 45.0]),
                np.array([-45.0, -15.0, 0.0, 15.0, 45.0]),
                np.linspace(-5.0, 5.0, 5),
            ),
            widths=(
                np.full(5, 100.0),
                np.array([30.0, 15.0, 8.0, 15.0, 30.0]),
                np.array([30.0, 15.0, 8.0, 15.0, 30.0]),
                np.full(5, 1.25),
            ),
        ),
        state_idx=np.array([0, 1, 2, 3]),
        action_values=np.array(
            [
                [0.0, -2.0],
                [0.0, 0.0],
                [0.0, 2.0],
                [15.0, -2.0],
                [15.0, 0.0],
                [15.0, 2.0],
                [30.0, -2.0],
                [30.0, 0.0],
                [30.0, 2.0],
                [45.0, -2.0],
                [45.0, 0.0],
                [45.0, 2.0],
                [60.0, -2.0],
                [60.0, 0.0],
                [60.0, 2.0],
            ]
        ),
        controls=np.array([0, 1]),
        alpha=0.5,
        gamma=0.99,
        lam=0.9,
        exploration=Exploration("softmax", Schedule(2.0, "pct5", 7.0), form="plain", offset=1e-05),
        trace="accumulating",
        trace_update="single",
        q_init=0.0,
    ),
)

RUN = RunConfig(
    learners=LEARNERS,
    coordination=Coordination(
        kind="ind",
    ),
    max_steps=500,
    run_step_budget=0,
    sync_exploration=False,
    rbf_cutoff=4.0,
)

EXPERIMENT = {
    "runs": 25,
    "episodes": 1000,
    "seed": 2015,
    "performance": {
        "kind": "success_rate",
        "name": "scored goals",
        "aggregate": "global",
        "higher_is_better": True,
        "threshold": None,
        "curve_window": None,
        "threshold_strict": False,
        "threshold_count": 1,
    },
    "final_window": 0.1,
    "early_abort": None,
    "run_step_budget": 0,
}
