"""DRL-Ind: independent learners from scratch, no transfer.

Generated from specs/inwalk_kicking.yaml (decentralized scheme); do not edit.
- agent_x: controls v_x; observes rho, gamma, phi
- agent_y: controls v_y; observes rho, gamma, phi
- agent_theta: controls v_theta; observes rho, gamma, phi
"""

from __future__ import annotations

import math

import numpy as np
from drlspec.runtime.config import Coordination, Exploration, LearnerConfig, RunConfig, Schedule
from drlspec.runtime.features import RBFGrid
from numba import njit

from ..env import (
    N_ACTION_DIMS,
    N_STATE,
    failure,
    gamma_max,
    goal_bonus,
    goal_spread,
    phi_max,
    reset,
    rho_max,
    step,
    success,
)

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

LABEL = "DRL-Ind"
AGENTS = ["agent_x", "agent_y", "agent_theta"]
N_AGENTS = 3
REFERENCE = 40.16
UNSUPPORTED: list[str] = []


@njit
def rewards(s, a, s_next, r):
    """One reward per learner, in the order of AGENTS."""
    rho = s_next[0]
    gamma = s_next[1]
    phi = s_next[2]
    ball_y = s_next[7]
    goal = s_next[9]
    shot_reward = s_next[10]
    reward = (
        goal_bonus * math.exp(-abs(ball_y) / goal_spread)
        if goal > 0.0
        else -(rho / rho_max + abs(gamma) / gamma_max + abs(phi) / phi_max) + shot_reward
    )
    r[0] = reward
    r[1] = reward
    r[2] = reward


@njit
def update_gate(s, a, s_next) -> bool:
    """Whether the step updates the learners (spec: model.learning.update_gate)."""
    request_executed = s_next[16]
    return request_executed > 0.0 or success(s_next) or failure(s_next)


@njit
def abort_unless(s) -> bool:
    """An episode ending here keeps the early-abort rule off (spec: experiment.early_abort.unless)."""
    ball_x = s[6]
    ball_y = s[7]
    return math.hypot(ball_x, ball_y) <= 750.0


LEARNERS = (
    LearnerConfig(  # agent_x
        features=RBFGrid.uniform([0.0, -70.0, -90.0], [800.0, 70.0, 90.0], [15, 11, 13], width_ratio=0.5),
        state_idx=np.array([0, 1, 2]),
        action_values=np.array(
            [
                [0.0],
                [8.0],
                [16.0],
                [24.0],
                [32.0],
                [40.0],
                [48.0],
                [56.0],
                [64.0],
                [72.0],
                [80.0],
                [88.0],
                [96.0],
                [104.0],
                [112.0],
                [120.0],
            ]
        ),
        controls=np.array([0]),
        alpha=0.2,
        gamma=0.99,
        lam=0.9,
        exploration=Exploration("egreedy", Schedule(1.0, "exp", 15.0), ties="random", fixed_first=0),
        trace="accumulating",
        trace_update="single",
        q_init=0.0,
        ramp_start=0.0625,
        ramp_keep=0.5,
    ),
    LearnerConfig(  # agent_y
        features=RBFGrid.uniform([0.0, -70.0, -90.0], [800.0, 70.0, 90.0], [15, 11, 13], width_ratio=0.5),
        state_idx=np.array([0, 1, 2]),
        action_values=np.array(
            [
                [-70.0],
                [-60.0],
                [-50.0],
                [-40.0],
                [-30.0],
                [-20.0],
                [-10.0],
                [0.0],
                [10.0],
                [20.0],
                [30.0],
                [40.0],
                [50.0],
                [60.0],
                [70.0],
            ]
        ),
        controls=np.array([1]),
        alpha=0.2,
        gamma=0.99,
        lam=0.9,
        exploration=Exploration("egreedy", Schedule(1.0, "exp", 15.0), ties="random", fixed_first=0),
        trace="accumulating",
        trace_update="single",
        q_init=0.0,
        ramp_start=0.06666666666666667,
        ramp_keep=0.5,
    ),
    LearnerConfig(  # agent_theta
        features=RBFGrid.uniform([0.0, -70.0, -90.0], [800.0, 70.0, 90.0], [15, 11, 13], width_ratio=0.5),
        state_idx=np.array([0, 1, 2]),
        action_values=np.array(
            [
                [-30.0],
                [-26.25],
                [-22.5],
                [-18.75],
                [-15.0],
                [-11.25],
                [-7.5],
                [-3.75],
                [0.0],
                [3.75],
                [7.5],
                [11.25],
                [15.0],
                [18.75],
                [22.5],
                [26.25],
                [30.0],
            ]
        ),
        controls=np.array([2]),
        alpha=0.2,
        gamma=0.99,
        lam=0.9,
        exploration=Exploration("egreedy", Schedule(1.0, "exp", 15.0), ties="random", fixed_first=0),
        trace="accumulating",
        trace_update="single",
        q_init=0.0,
        ramp_start=0.058823529411764705,
        ramp_keep=0.5,
    ),
)

RUN = RunConfig(
    learners=LEARNERS,
    coordination=Coordination(
        kind="ind",
    ),
    max_steps=1001,
    run_step_budget=0,
    sync_exploration=False,
    rbf_cutoff=4.0,
    early_abort_after=0.5,
    early_abort_steps=1,
)

EXPERIMENT = {
    "runs": 28,
    "episodes": 2000,
    "seed": 2017,
    "performance": {
        "kind": "success_rate",
        "name": "scored goal rate",
        "aggregate": "global",
        "higher_is_better": True,
        "threshold": 40.0,
        "curve_window": 201,
        "threshold_strict": True,
        "threshold_count": 2,
    },
    "final_window": 0.1,
    "early_abort": {"after": 0.5, "unless": "hypot(ball_x, ball_y) <= 750", "steps": 1},
    "run_step_budget": 0,
}
