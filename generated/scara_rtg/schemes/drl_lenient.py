"""DRL-Lenient: lenient learners; leniency acts on the updates only (actions stay ε-greedy).

Generated from specs/scara_rtg.yaml (decentralized scheme); do not edit.
- agent_1: controls u1; observes sign_x, sign_y, sign_z
- agent_2: controls u2; observes sign_x, sign_y, sign_z
- agent_3: controls u3; observes sign_x, sign_y, sign_z
- agent_4: controls u4; observes sign_x, sign_y, sign_z
"""

from __future__ import annotations

import numpy as np
from drlspec.expr.runtime_helpers import deg
from drlspec.runtime.config import Coordination, Exploration, LearnerConfig, RunConfig, Schedule
from drlspec.runtime.features import TabularGrid
from numba import njit

from ..env import N_ACTION_DIMS, N_STATE, failure, reset, step, success, tolerance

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

LABEL = "DRL-Lenient"
AGENTS = ["agent_1", "agent_2", "agent_3", "agent_4"]
N_AGENTS = 4
REFERENCE = 159.05
UNSUPPORTED: list[str] = []


@njit
def rewards(s, a, s_next, r):
    """One reward per learner, in the order of AGENTS."""
    t2 = s_next[1]
    tool_x = s_next[6]
    tool_y = s_next[7]
    tool_z = s_next[8]
    goal_x = s_next[9]
    goal_y = s_next[10]
    goal_z = s_next[11]
    reward = (
        100000000.0 / (1.0 + (goal_x - tool_x) ** 2.0 + (goal_y - tool_y) ** 2.0 + (goal_z - tool_z) ** 2.0)
        if (goal_x - tool_x) ** 2.0 + (goal_y - tool_y) ** 2.0 + (goal_z - tool_z) ** 2.0 <= tolerance**2.0
        and t2 >= 0.0
        else -(10.0 + 0.1 * abs(deg(t2)) if t2 < 0.0 else 1.0)
        * ((goal_x - tool_x) ** 2.0 + (goal_y - tool_y) ** 2.0 + (goal_z - tool_z) ** 2.0) ** 2.5
        / 10000.0
    )
    r[0] = reward
    r[1] = reward
    r[2] = reward
    r[3] = reward


LEARNERS = (
    LearnerConfig(  # agent_1
        features=TabularGrid((np.linspace(-1.0, 1.0, 3), np.linspace(-1.0, 1.0, 3), np.linspace(-1.0, 1.0, 3))),
        state_idx=np.array([13, 14, 15]),
        action_values=np.array([[-0.02], [-0.01], [0.0], [0.01], [0.02]]),
        controls=np.array([0]),
        alpha=0.3,
        gamma=1.0,
        lam=0.0,
        exploration=Exploration("egreedy", Schedule(0.01, "multiplicative", 0.99), ties="first"),
        trace="none",
        trace_update="single",
        q_init=0.0,
    ),
    LearnerConfig(  # agent_2
        features=TabularGrid((np.linspace(-1.0, 1.0, 3), np.linspace(-1.0, 1.0, 3), np.linspace(-1.0, 1.0, 3))),
        state_idx=np.array([13, 14, 15]),
        action_values=np.array([[-0.02], [-0.01], [0.0], [0.01], [0.02]]),
        controls=np.array([1]),
        alpha=0.3,
        gamma=1.0,
        lam=0.0,
        exploration=Exploration("egreedy", Schedule(0.01, "multiplicative", 0.99), ties="first"),
        trace="none",
        trace_update="single",
        q_init=0.0,
    ),
    LearnerConfig(  # agent_3
        features=TabularGrid((np.linspace(-1.0, 1.0, 3), np.linspace(-1.0, 1.0, 3), np.linspace(-1.0, 1.0, 3))),
        state_idx=np.array([13, 14, 15]),
        action_values=np.array([[-0.02], [-0.01], [0.0], [0.01], [0.02]]),
        controls=np.array([2]),
        alpha=0.3,
        gamma=1.0,
        lam=0.0,
        exploration=Exploration("egreedy", Schedule(0.01, "multiplicative", 0.99), ties="first"),
        trace="none",
        trace_update="single",
        q_init=0.0,
    ),
    LearnerConfig(  # agent_4
        features=TabularGrid((np.linspace(-1.0, 1.0, 3), np.linspace(-1.0, 1.0, 3), np.linspace(-1.0, 1.0, 3))),
        state_idx=np.array([13, 14, 15]),
        action_values=np.array([[-0.02], [-0.01], [0.0], [0.01], [0.02]]),
        controls=np.array([3]),
        alpha=0.3,
        gamma=1.0,
        lam=0.0,
        exploration=Exploration("egreedy", Schedule(0.01, "multiplicative", 0.99), ties="first"),
        trace="none",
        trace_update="single",
        q_init=0.0,
    ),
)

RUN = RunConfig(
    learners=LEARNERS,
    coordination=Coordination(
        kind="lenient",
        lenient_k=2.1,
        lenient_beta=0.8,
        lenient_test="post_decay",
    ),
    max_steps=400,
    run_step_budget=0,
    sync_exploration=False,
    rbf_cutoff=4.0,
)

EXPERIMENT = {
    "runs": 25,
    "episodes": 100,
    "seed": 2015,
    "performance": {
        "kind": "steps",
        "name": "steps",
        "aggregate": "global",
        "higher_is_better": False,
        "threshold": 230.0,
        "curve_window": None,
        "threshold_strict": False,
        "threshold_count": 1,
    },
    "final_window": 0.1,
    "early_abort": None,
    "run_step_budget": 0,
}
