"""DRL-Lenient: lenient learners.

Generated from specs/dribbling.yaml (decentralized scheme); do not edit.
- agent_x: controls v_x; observes rho, gamma, phi
- agent_y: controls v_y; observes rho, gamma, phi
- agent_theta: controls v_theta; observes rho, gamma, phi
"""

from __future__ import annotations

import numpy as np
from drlspec.runtime.config import Coordination, Exploration, LearnerConfig, RunConfig, Schedule
from drlspec.runtime.features import TabularGrid
from numba import njit

from ..env import (
    N_ACTION_DIMS,
    N_STATE,
    N_TERMS,
    episode_indices,
    failure,
    fine_angle,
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

LABEL = "DRL-Lenient"
AGENTS = ["agent_x", "agent_y", "agent_theta"]
N_AGENTS = 3
REFERENCE = 17.78
UNSUPPORTED: list[str] = []


@njit
def rewards(s, a, s_next, r):
    """One reward per learner, in the order of AGENTS."""
    rho = s_next[0]
    gamma = s_next[1]
    phi = s_next[2]
    v_x = a[0]
    r[0] = (
        v_x / vx_fast
        if rho <= rho_th and abs(gamma) <= gamma_th and abs(phi) <= phi_th and v_x >= vx_fast
        else -(
            1.0
            - v_x / vx_fast
            + (
                (rho_th * rho if rho > rho_th else 0.0)
                + (gamma_th * abs(gamma) if abs(gamma) > gamma_th else 0.0)
                + (phi_th * abs(phi) if abs(phi) > phi_th else 0.0)
            )
            / (rho_th**2.0 + gamma_th**2.0 + phi_th**2.0)
        )
    )
    r[1] = 1.0 + (1.0 - abs(phi) / fine_angle) if abs(phi) <= fine_angle else -1.0
    r[2] = (
        1.0 + (1.0 - abs(gamma) / fine_angle) + (1.0 - abs(phi) / fine_angle)
        if abs(gamma) <= fine_angle and abs(phi) <= fine_angle
        else -1.0
    )


LEARNERS = (
    LearnerConfig(  # agent_x
        features=TabularGrid((np.linspace(0.0, 600.0, 13), np.linspace(-40.0, 40.0, 9), np.linspace(-40.0, 40.0, 9))),
        state_idx=np.array([0, 1, 2]),
        action_values=np.array(
            [
                [0.0],
                [6.25],
                [12.5],
                [18.75],
                [25.0],
                [31.25],
                [37.5],
                [43.75],
                [50.0],
                [56.25],
                [62.5],
                [68.75],
                [75.0],
                [81.25],
                [87.5],
                [93.75],
                [100.0],
            ]
        ),
        controls=np.array([0]),
        alpha=0.1,
        gamma=0.99,
        lam=0.9,
        exploration=Exploration(
            "softmax",
            Schedule(70.0, "pct5", 6.0),
            form="lenient_tabular",
            offset=1e-05,
            scale=1.5,
            first_action=Schedule(1.0, "pct5", 6.0),
        ),
        trace="replacing",
        trace_update="single",
        q_init=0.0,
    ),
    LearnerConfig(  # agent_y
        features=TabularGrid((np.linspace(0.0, 600.0, 13), np.linspace(-40.0, 40.0, 9), np.linspace(-40.0, 40.0, 9))),
        state_idx=np.array([0, 1, 2]),
        action_values=np.array(
            [
                [-40.0],
                [-35.0],
                [-30.0],
                [-25.0],
                [-20.0],
                [-15.0],
                [-10.0],
                [-5.0],
                [0.0],
                [5.0],
                [10.0],
                [15.0],
                [20.0],
                [25.0],
                [30.0],
                [35.0],
                [40.0],
            ]
        ),
        controls=np.array([1]),
        alpha=0.1,
        gamma=0.99,
        lam=0.9,
        exploration=Exploration(
            "softmax",
            Schedule(70.0, "pct5", 6.0),
            form="lenient_tabular",
            offset=1e-05,
            scale=1.5,
            first_action=Schedule(1.0, "pct5", 6.0),
        ),
        trace="replacing",
        trace_update="single",
        q_init=0.0,
    ),
    LearnerConfig(  # agent_theta
        features=TabularGrid((np.linspace(0.0, 600.0, 13), np.linspace(-40.0, 40.0, 9), np.linspace(-40.0, 40.0, 9))),
        state_idx=np.array([0, 1, 2]),
        action_values=np.array(
            [
                [-40.0],
                [-35.0],
                [-30.0],
                [-25.0],
                [-20.0],
                [-15.0],
                [-10.0],
                [-5.0],
                [0.0],
                [5.0],
                [10.0],
                [15.0],
                [20.0],
                [25.0],
                [30.0],
                [35.0],
                [40.0],
            ]
        ),
        controls=np.array([2]),
        alpha=0.1,
        gamma=0.99,
        lam=0.9,
        exploration=Exploration(
            "softmax",
            Schedule(70.0, "pct5", 6.0),
            form="lenient_tabular",
            offset=1e-05,
            scale=1.5,
            first_action=Schedule(1.0, "pct5", 6.0),
        ),
        trace="replacing",
        trace_update="single",
        q_init=0.0,
    ),
)

RUN = RunConfig(
    learners=LEARNERS,
    coordination=Coordination(
        kind="lenient",
        lenient_k=1.5,
        lenient_beta=0.9,
        lenient_test="post_decay",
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
