"""DRL+Transfer: independent learners accelerated by nearby action sharing from a linear controller.

Generated from specs/dribbling.yaml (decentralized scheme); do not edit.
- agent_x: controls v_x; observes rho, gamma, phi
- agent_y: controls v_y; observes rho, gamma, phi
- agent_theta: controls v_theta; observes rho, gamma, phi
"""

from __future__ import annotations

import numpy as np
from drlspec.runtime.config import Coordination, Exploration, LearnerConfig, RunConfig, Schedule
from drlspec.runtime.features import TabularGrid
from drlspec.runtime.transfer import TransferConfig
from numba import njit

from ..env_drl_transfer import (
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

LABEL = "DRL+Transfer"
AGENTS = ["agent_x", "agent_y", "agent_theta"]
N_AGENTS = 3
REFERENCE = 16.36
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


@njit
def source(s, v):
    """The source of knowledge (spec: agents' model.transfer.source): the joint action at ``s``.

    v_x = 2 * rho - 0.5 * abs_gamma - 0.5 * abs_phi
    v_y = -phi
    v_theta = gamma - 0.3 * phi

    clipped to the action ranges; built as a casadi Function, written out instruction by instruction.
    """
    w0 = s[0]
    w0 = 2.0 * w0
    w1 = 0.5
    w2 = s[17]
    w2 = w1 * w2
    w0 = w0 - w2
    w2 = s[18]
    w1 = w1 * w2
    w0 = w0 - w1
    w1 = 0.0
    w0 = max(w0, w1)
    w1 = 100.0
    w0 = min(w0, w1)
    v[0] = w0
    w0 = s[2]
    w1 = -w0
    w2 = -40.0
    w1 = max(w1, w2)
    w3 = 40.0
    w1 = min(w1, w3)
    v[1] = w1
    w1 = s[1]
    w4 = 0.3
    w4 = w4 * w0
    w1 = w1 - w4
    w1 = max(w1, w2)
    w1 = min(w1, w3)
    v[2] = w1


LEARNERS = (
    LearnerConfig(  # agent_x
        features=TabularGrid((np.linspace(0.0, 600.0, 13), np.linspace(-30.0, 30.0, 7), np.linspace(-30.0, 30.0, 7))),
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
        alpha=0.5,
        gamma=1.0,
        lam=0.9,
        exploration=Exploration(
            "softmax",
            Schedule(70.0, "pct5", 6.0),
            form="plain",
            offset=1.0,
            first_action=Schedule(1.0, "pct5", 8.0),
        ),
        trace="replacing",
        trace_update="single",
        q_init=5.0,
    ),
    LearnerConfig(  # agent_y
        features=TabularGrid((np.linspace(0.0, 600.0, 13), np.linspace(-30.0, 30.0, 7), np.linspace(-30.0, 30.0, 7))),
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
        alpha=0.5,
        gamma=1.0,
        lam=0.9,
        exploration=Exploration(
            "softmax",
            Schedule(70.0, "pct5", 6.0),
            form="plain",
            offset=1.0,
            first_action=Schedule(1.0, "pct5", 8.0),
        ),
        trace="replacing",
        trace_update="single",
        q_init=5.0,
    ),
    LearnerConfig(  # agent_theta
        features=TabularGrid((np.linspace(0.0, 600.0, 13), np.linspace(-30.0, 30.0, 7), np.linspace(-30.0, 30.0, 7))),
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
        alpha=0.5,
        gamma=1.0,
        lam=0.9,
        exploration=Exploration(
            "softmax",
            Schedule(70.0, "pct5", 6.0),
            form="plain",
            offset=1.0,
            first_action=Schedule(1.0, "pct5", 8.0),
        ),
        trace="replacing",
        trace_update="single",
        q_init=5.0,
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
    action_source="neash_index",
    transfer=TransferConfig(
        "neash",
        source,
        low=np.array([0.0, -40.0, -40.0]),
        high=np.array([100.0, 40.0, 40.0]),
        schedule=Schedule(1.0, "pct5", 8.0),
        noise="gaussian",
        noise_scale=0.0,
        synchronized=False,
        space="index",
        index_steps=(2.0, 1.0),
        epsilon=Schedule(1.0, "pct5", 8.0),
        index_ties="first",
    ),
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
