"""DRL-ObsL-Lenient: lenient learners, own-axis states.

Generated from specs/mountain_car_3d.yaml (decentralized scheme); do not edit.
- agent_x: controls fx; observes x, x_dot
- agent_y: controls fy; observes y, y_dot
"""

from __future__ import annotations

import numpy as np
from drlspec.runtime.config import Coordination, Exploration, LearnerConfig, RunConfig, Schedule
from drlspec.runtime.features import RBFGrid
from numba import njit

from ..env import N_ACTION_DIMS, N_STATE, failure, goal_position, reset, step, success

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

LABEL = "DRL-ObsL-Lenient"
AGENTS = ["agent_x", "agent_y"]
N_AGENTS = 2
REFERENCE = -197.12
UNSUPPORTED: list[str] = []


@njit
def rewards(s, a, s_next, r):
    """One reward per learner, in the order of AGENTS."""
    x = s_next[0]
    y = s_next[2]
    r[0] = 0.0 if x >= goal_position else -1.0
    r[1] = 0.0 if y >= goal_position else -1.0


LEARNERS = (
    LearnerConfig(  # agent_x
        features=RBFGrid.uniform([-1.2, -0.07], [0.6, 0.07], [9, 6], width_ratio=0.5),
        state_idx=np.array([0, 1]),
        action_values=np.array([[-1.0], [0.0], [1.0]]),
        controls=np.array([0]),
        alpha=0.1,
        gamma=0.99,
        lam=0.95,
        exploration=Exploration("egreedy", Schedule(0.04, "multiplicative", 0.99), ties="random"),
        trace="accumulating",
        trace_update="results_era_double",
        q_init=0.0,
    ),
    LearnerConfig(  # agent_y
        features=RBFGrid.uniform([-1.2, -0.07], [0.6, 0.07], [9, 6], width_ratio=0.5),
        state_idx=np.array([2, 3]),
        action_values=np.array([[-1.0], [0.0], [1.0]]),
        controls=np.array([1]),
        alpha=0.1,
        gamma=0.99,
        lam=0.95,
        exploration=Exploration("egreedy", Schedule(0.04, "multiplicative", 0.99), ties="random"),
        trace="accumulating",
        trace_update="results_era_double",
        q_init=0.0,
    ),
)

RUN = RunConfig(
    learners=LEARNERS,
    coordination=Coordination(
        kind="lenient",
        lenient_k=3.5,
        lenient_beta=0.8,
        lenient_test="pre_decay",
    ),
    max_steps=5000,
    run_step_budget=600000,
    sync_exploration=False,
    rbf_cutoff=4.0,
)

EXPERIMENT = {
    "runs": 25,
    "episodes": 300,
    "seed": 2015,
    "performance": {
        "kind": "return",
        "name": "return",
        "aggregate": "mean_over_agents",
        "higher_is_better": True,
        "threshold": -400.0,
        "curve_window": None,
        "threshold_strict": False,
        "threshold_count": 1,
    },
    "final_window": 0.1,
    "early_abort": None,
    "run_step_budget": 600000,
}
