"""DRL-Lenient-b0.7: lenient learners, β = 0.7.

Generated from specs/ball_pushing.yaml (decentralized scheme); do not edit.
- agent_v: controls v_x; observes rho, gamma, phi, omega
- agent_w: controls d_omega; observes rho, gamma, phi, omega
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

LABEL = "DRL-Lenient-b0.7"
AGENTS = ["agent_v", "agent_w"]
N_AGENTS = 2
REFERENCE = 75.76
UNSUPPORTED: list[str] = []


@njit
def rewards(s, a, s_next, r):
    """One reward per learner, in the order of AGENTS."""
    rho = s_next[0]
    gamma = s_next[1]
    phi = s_next[2]
    goal = s_next[10]
    goal_offset = s_next[11]
    reward = (
        10.0 * (1.1 - goal_offset / half_goal)
        if goal > 0.0
        else -(rho_max * rho + angle_max * abs(gamma) + angle_max * abs(phi)) / (rho_max**2.0 + 2.0 * angle_max**2.0)
    )
    r[0] = reward
    r[1] = reward


LEARNERS = (
    LearnerConfig(  # agent_v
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
        action_values=np.array([[0.0], [15.0], [30.0], [45.0], [60.0]]),
        controls=np.array([0]),
        alpha=0.3,
        gamma=0.99,
        lam=0.95,
        exploration=Exploration(
            "softmax",
            Schedule(2.0, "pct5", 8.0),
            form="lenient_rbf",
            offset=0.01,
            scale=1.0,
        ),
        trace="accumulating",
        trace_update="single",
        q_init=0.0,
    ),
    LearnerConfig(  # agent_w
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
        action_values=np.array([[-2.0], [0.0], [2.0]]),
        controls=np.array([1]),
        alpha=0.3,
        gamma=0.99,
        lam=0.95,
        exploration=Exploration(
            "softmax",
            Schedule(2.0, "pct5", 8.0),
            form="lenient_rbf",
            offset=0.01,
            scale=1.0,
        ),
        trace="accumulating",
        trace_update="single",
        q_init=0.0,
    ),
)

RUN = RunConfig(
    learners=LEARNERS,
    coordination=Coordination(
        kind="lenient",
        lenient_k=1.0,
        lenient_beta=0.7,
        lenient_test="pre_decay",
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
