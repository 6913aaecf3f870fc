"""Biped ball-dribbling: the environment, generated from specs/dribbling.yaml.

Do not edit; regenerate with `drlspec generate specs/dribbling.yaml`.

A humanoid robot has to walk the ball 6 m down the field as fast as it can without losing
it. The omnidirectional gait takes a velocity request (v_x, v_y, v_theta); one agent learns
each component, with its own sub-task: pushing the ball forward, keeping the robot on the
ball-target line, and keeping the ball in front of the feet.

Vector layout (`s`): rho, gamma, phi, speed_x, speed_y, speed_theta, robot_x, robot_y,
robot_theta, ball_x, ball_y, ball_speed, ball_direction, true_rho, true_gamma, true_phi,
perceived_ball_x, abs_gamma, abs_phi. Action vector (`a`): v_x, v_y, v_theta.
"""

from __future__ import annotations

import numpy as np
from drlspec.envs.registration import aec_view
from drlspec.envs.simulators import biped_dribbling as simulator
from drlspec.envs.views import CentralizedEnv, DecentralizedEnv, EnvDescription
from numba import njit
from pettingzoo.utils.env import AECEnv

NAME = "ball_dribbling"
N_STATE = 19
N_ACTION_DIMS = 3
MAX_STEPS = 5000

# Parameters (spec: parameters)
rho_th = 250.0
gamma_th = 15.0
phi_th = 15.0
vx_fast = 90.0
fine_angle = 4.5
goal_line = 6000.0
side_limit = 3000.0

SIMULATOR_PARAMETERS = {
    "noise": 0.1,
    "target": [8000.0, 0.0],
    "ball_start": [247.5, 0.0],
    "ball_friction": 150.0,
    "contact_radius": 30.0,
    "max_speed": [100.0, 40.0, 40.0],
    "min_forward_speed": 1.0,
    "max_acceleration": [33.333333333333336, 13.333333333333334, 20.0],
    "fault_thresholds": [250.0, 15.0, 15.0],
    "time_step": 0.2,
}
simulator_reset = simulator.make_reset(SIMULATOR_PARAMETERS)
simulator_step = simulator.make_step(SIMULATOR_PARAMETERS)

# Per-episode performance indices the simulator computes: fitness, SFmax_pct, TFS_pct
N_TERMS = simulator.N_TERMS
tally = simulator.make_tally(SIMULATOR_PARAMETERS)


def episode_indices(outcomes, steps, terms):
    """The simulator's indices per episode from a run's outcomes, steps and tallied terms."""
    return simulator.episode_indices(outcomes, steps, terms, SIMULATOR_PARAMETERS["time_step"])


@njit
def reset(s, rng):
    """Draw the initial state into ``s`` (the simulator's), then the derived quantities."""
    simulator_reset(s, rng)
    gamma = s[1]
    phi = s[2]
    abs_gamma = abs(gamma)
    abs_phi = abs(phi)
    s[17] = abs_gamma
    s[18] = abs_phi


@njit
def step(s, a, rng, s_next):
    """Advance one step (the simulator's), then the derived quantities of ``s_next``."""
    simulator_step(s, a, rng, s_next)
    gamma = s_next[1]
    phi = s_next[2]
    abs_gamma = abs(gamma)
    abs_phi = abs(phi)
    s_next[17] = abs_gamma
    s_next[18] = abs_phi


@njit
def success(s) -> bool:
    """The episode succeeded (spec: problem.terminal.success)."""
    perceived_ball_x = s[16]
    return perceived_ball_x > goal_line


@njit
def failure(s) -> bool:
    """The episode failed (spec: problem.terminal.failure)."""
    robot_x = s[6]
    robot_y = s[7]
    ball_x = s[9]
    ball_y = s[10]
    true_gamma = s[14]
    true_phi = s[15]
    return (
        abs(robot_y) > side_limit
        or abs(ball_y) > side_limit
        or robot_x > goal_line
        or robot_x < 0.0
        or ball_x < 0.0
        or abs(true_gamma) > 90.0
        or abs(true_phi) > 150.0
    )


@njit
def joint_reward(s, a, s_next, r):
    """The centralized reward (spec: rewards.global)."""
    rho = s_next[0]
    gamma = s_next[1]
    phi = s_next[2]
    v_x = a[0]
    r[0] = 1.0 if rho < rho_th and abs(gamma) < gamma_th / 3.0 and abs(phi) < phi_th / 3.0 and v_x >= vx_fast else -1.0


@njit
def dimension_rewards(s, a, s_next, r):
    """One reward per action dimension: that of the agent controlling it."""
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


DESCRIPTION = EnvDescription(
    name=NAME,
    vector_names=[
        "rho",
        "gamma",
        "phi",
        "speed_x",
        "speed_y",
        "speed_theta",
        "robot_x",
        "robot_y",
        "robot_theta",
        "ball_x",
        "ball_y",
        "ball_speed",
        "ball_direction",
        "true_rho",
        "true_gamma",
        "true_phi",
        "perceived_ball_x",
        "abs_gamma",
        "abs_phi",
    ],
    low=np.array(
        [
            0.0,
            -30.0,
            -30.0,
            1.0,
            -40.0,
            -40.0,
            0.0,
            -3000.0,
            -360.0,
            0.0,
            -3000.0,
            0.0,
            -220.0,
            0.0,
            -180.0,
            -180.0,
            -16005.0,
            0.0,
            0.0,
        ]
    ),
    high=np.array(
        [
            600.0,
            30.0,
            30.0,
            100.0,
            40.0,
            40.0,
            6000.0,
            3000.0,
            360.0,
            6000.0,
            3000.0,
            1329.0,
            220.0,
            16000.0,
            180.0,
            180.0,
            16005.0,
            40.0,
            40.0,
        ]
    ),
    action_values={
        "v_x": [
            0.0,
            6.25,
            12.5,
            18.75,
            25.0,
            31.25,
            37.5,
            43.75,
            50.0,
            56.25,
            62.5,
            68.75,
            75.0,
            81.25,
            87.5,
            93.75,
            100.0,
        ],
        "v_y": [
            -40.0,
            -35.0,
            -30.0,
            -25.0,
            -20.0,
            -15.0,
            -10.0,
            -5.0,
            0.0,
            5.0,
            10.0,
            15.0,
            20.0,
            25.0,
            30.0,
            35.0,
            40.0,
        ],
        "v_theta": [
            -40.0,
            -35.0,
            -30.0,
            -25.0,
            -20.0,
            -15.0,
            -10.0,
            -5.0,
            0.0,
            5.0,
            10.0,
            15.0,
            20.0,
            25.0,
            30.0,
            35.0,
            40.0,
        ],
    },
    observations={
        "v_x": [0, 1, 2],
        "v_y": [0, 1, 2],
        "v_theta": [0, 1, 2],
    },
    max_steps=MAX_STEPS,
    step_draws=True,
    reset=reset,
    step=step,
    success=success,
    failure=failure,
    dimension_rewards=dimension_rewards,
    joint_reward=joint_reward,
)


def gym_env(render_mode: str | None = None) -> CentralizedEnv:
    """The centralized view: a Gymnasium `Env` with one joint (MultiDiscrete) action."""
    return CentralizedEnv(DESCRIPTION, render_mode=render_mode)


def parallel_env(render_mode: str | None = None, max_cycles: int | None = None) -> DecentralizedEnv:
    """The decentralized view: a PettingZoo `ParallelEnv`, one agent per action dimension."""
    return DecentralizedEnv(DESCRIPTION, render_mode=render_mode, max_cycles=max_cycles)


def env(render_mode: str | None = None, max_cycles: int | None = None) -> AECEnv:
    """The decentralized view in PettingZoo's AEC (turn-based) form."""
    return aec_view(parallel_env(render_mode, max_cycles))
