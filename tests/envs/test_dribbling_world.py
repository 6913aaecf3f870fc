"""The kinematic ball-dribbling world computes what mov.c and the episode code compute (docs/code-facts.md §6)."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from world_helpers import advance, compiled, kinematic_env, trajectory, vector

from drlspec.envs.simulators import biped_dribbling as world

S = world.SLOTS


def state(**values: float) -> np.ndarray:
    """A vector with the named slots set (robot at the origin, ball 1 m ahead at rest)."""
    return vector(S, {"ball_x": 1000.0, "speed_x": 1.0} | values)


def test_acceleration_limits_cap_each_steps_change(noiseless: Any) -> None:
    _, step = noiseless
    out = advance(step, state(), (100.0, 40.0, -40.0))
    speeds = out[[S["speed_x"], S["speed_y"], S["speed_theta"]]]
    assert speeds == pytest.approx([1.0 + 100 / 3, 40 / 3, -20.0])


def test_forward_speed_never_drops_below_the_gait_offset(noiseless: Any) -> None:
    _, step = noiseless
    out = advance(step, state(speed_x=20.0), (0.0, 0.0, 0.0))
    assert out[S["speed_x"]] == 1.0


def test_velocity_noise_is_one_draw_with_per_component_spread(noisy: Any) -> None:
    _, step = noisy
    ratios = []
    for seed in range(200):
        out = advance(step, state(speed_x=50.0, speed_y=20.0, speed_theta=10.0), (50.0, 20.0, 10.0), seed)
        ratios.append([out[S["speed_x"]] / 50 - 1, out[S["speed_y"]] / 20 - 1, out[S["speed_theta"]] / 10 - 1])
    r = np.array(ratios)
    assert np.abs(r).max(axis=0) == pytest.approx([0.015, 0.005, 0.003])
    assert np.all(np.sign(r[:, 0]) == np.sign(r[:, 2]))


def test_ball_friction_is_150(noiseless: Any) -> None:
    _, step = noiseless
    out = advance(step, state(ball_speed=500.0, ball_direction=90.0), (0.0, 0.0, 0.0))
    assert out[S["ball_y"]] == pytest.approx(100.0) and out[S["ball_x"]] == pytest.approx(1000.0)
    assert out[S["ball_speed"]] == pytest.approx(math.sqrt(500.0**2 - 2 * 150 * 500.0 * 0.2))
    assert advance(step, state(ball_speed=60.0), (0.0, 0.0, 0.0))[S["ball_speed"]] == 0.0


def test_kick_within_30_mm_uses_gait_speed_and_the_previous_heading(noiseless: Any) -> None:
    _, step = noiseless
    # Steady 50 mm/s forward while turning 20 °/s; the ball 25 mm ahead of the new position.
    s = state(speed_x=50.0, speed_theta=20.0, ball_x=10.0 + 25.0 * math.cos(math.radians(4.0)))
    s[S["ball_y"]] = 25.0 * math.sin(math.radians(4.0))
    out = advance(step, s, (50.0, 0.0, 20.0))
    assert out[S["robot_theta"]] == pytest.approx(4.0) and out[S["true_rho"]] == pytest.approx(25.0)
    # cos(d_prev − (atan2(v_y, v_x) + θ_prev)) = cos(0 − 0) = 1: the previous heading, not the new 4°.
    assert out[S["ball_speed"]] == pytest.approx(10 * 50.0 * 50.0 / 100)
    far = s.copy()
    far[S["ball_x"]] = 10.0 + 31.0
    far[S["ball_y"]] = 0.0
    assert advance(step, far, (50.0, 0.0, 20.0))[S["ball_speed"]] == 0.0


def test_kick_direction_is_the_robot_to_ball_bearing_plus_noise(noiseless: Any) -> None:
    """σ = 20 · (0.12 + 0.8 · noise) = 2.4° even without noise, clipped to ±40°."""
    _, step = noiseless
    s = state(speed_x=50.0, ball_x=30.0, ball_y=10.0)
    directions = np.array([advance(step, s, (50.0, 0.0, 0.0), seed)[S["ball_direction"]] for seed in range(2000)])
    bearing = math.degrees(math.atan2(10.0, 30.0 - 10.0))
    assert directions.mean() == pytest.approx(bearing, abs=0.2)
    assert directions.std() == pytest.approx(2.4, rel=0.08)


def test_perception_scales_the_frame_and_ball_x_by_one_factor(noisy: Any) -> None:
    _, step = noisy
    s = state(robot_y=30.0, speed_x=40.0, speed_theta=5.0)
    ratios = []
    for seed in range(2000):
        out = advance(step, s, (40.0, 0.0, 5.0), seed)
        ratio = out[S["rho"]] / out[S["true_rho"]]
        assert out[S["gamma"]] / out[S["true_gamma"]] == pytest.approx(ratio, abs=1e-12)
        assert out[S["perceived_ball_x"]] / out[S["ball_x"]] == pytest.approx(ratio, abs=1e-12)
        ratios.append(ratio - 1)
    r = np.array(ratios)
    spread = 0.1 * 0.0025
    assert np.abs(r).max() <= spread and r.std() == pytest.approx(spread / math.sqrt(3), rel=0.1)


def test_perception_is_not_clipped(noiseless: Any) -> None:
    _, step = noiseless
    out = advance(step, state(ball_x=700.0, ball_y=-900.0), (1.0, 0.0, 0.0))
    assert out[S["rho"]] > 600 and out[S["gamma"]] < -40  # beyond the tabular grid: the rewards see it


def test_reset_is_the_fixed_start_after_one_gait_step() -> None:
    reset, _ = compiled(world)
    s = np.zeros(len(S))
    reset(s, np.random.default_rng(0))
    assert s[S["robot_x"]] == pytest.approx(0.2) and s[S["robot_y"]] == 0.0 and s[S["robot_theta"]] == 0.0
    assert (s[S["speed_x"]], s[S["speed_y"]], s[S["speed_theta"]]) == (1.0, 0.0, 0.0)
    assert (s[S["ball_x"]], s[S["ball_y"]], s[S["ball_speed"]]) == (247.5, 0.0, 0.0)
    assert s[S["rho"]] == s[S["true_rho"]] == pytest.approx(247.3) and s[S["gamma"]] == s[S["phi"]] == 0.0


def test_same_seed_same_trajectory(noisy: Any) -> None:
    reset, step = noisy

    def walk(seed: int) -> np.ndarray:
        return trajectory(reset, step, len(S), seed, lambda t, s: (100.0, 0.0, 0.0), 100)

    assert np.array_equal(walk(5), walk(5)) and not np.array_equal(walk(5), walk(6))


def _linear_controller(s: np.ndarray) -> np.ndarray:
    """The results-era source policy (docs/code-facts.md §6.6): V_x = 2ρ − ½|γ| − ½|φ|, V_y = −φ, V_θ = γ − 0.3φ."""
    rho, gamma, phi = s[S["rho"]], s[S["gamma"]], s[S["phi"]]
    v_x = np.clip(2 * rho - 0.5 * abs(gamma) - 0.5 * abs(phi), 0, 100)
    v_y, v_theta = np.clip(-phi, -40, 40), np.clip(gamma - 0.3 * phi, -40, 40)
    return np.array([6.25 * round(v_x / 6.25), 5 * round(v_y / 5), 5 * round(v_theta / 5)])


def _fitness_of_episodes(policy: Callable[[np.ndarray], np.ndarray], episodes: int) -> np.ndarray:
    """Per episode: (F, %SFmax, %TFS, success) as thesis §5.4.3 defines them (failure wins over success)."""
    env = kinematic_env("ball_dribbling")
    reset, step = compiled(world)
    rng = np.random.default_rng(1)
    s, out, rows = np.zeros(env.N_STATE), np.zeros(env.N_STATE), []
    for _ in range(episodes):
        reset(s, rng)
        faults = 0
        steps = 0
        for steps in range(1, env.MAX_STEPS + 1):  # noqa: B007 (the count is used after the loop)
            step(s, policy(s), rng, out)
            s[:] = out
            faults += s[S["true_rho"]] > 250 or abs(s[S["true_gamma"]]) > 15 or abs(s[S["true_phi"]]) > 15
            if env.failure(s) or env.success(s):
                break
        scored = env.success(s) and not env.failure(s)
        sf_max = s[S["robot_x"]] / (steps * 0.2) if scored else 0.0
        tfs = 100 * faults / steps
        rows.append(((100 - sf_max + tfs) / 2, sf_max, tfs, scored))
    return np.array(rows, dtype=float)


def test_the_linear_source_policy_dribbles_the_ball_over_the_line() -> None:
    rows = _fitness_of_episodes(_linear_controller, 40)
    assert rows[:, 3].mean() >= 0.9 and rows[:, 1].mean() > 80
    standing = _fitness_of_episodes(lambda s: np.array([0.0, 0.0, 0.0]), 2)
    assert standing[:, 3].sum() == 0 and standing[:, 0].min() >= 50


def test_terminal_tests_read_perceived_ball_x_for_success_and_the_truth_for_failure() -> None:
    env = kinematic_env("ball_dribbling")
    s = np.zeros(env.N_STATE)
    s[S["robot_x"]], s[S["ball_x"]], s[S["perceived_ball_x"]] = 5800.0, 5999.0, 6000.5
    assert env.success(s) and not env.failure(s)
    s[S["perceived_ball_x"]] = 5999.5
    assert not env.success(s)
    s[S["gamma"]], s[S["true_gamma"]] = 89.99, 90.01
    assert env.failure(s)


def test_the_v_x_reward_reads_the_requested_speed_and_the_perceived_frame(noisy: Any) -> None:
    env = kinematic_env("ball_dribbling")
    reset, step = noisy
    rng = np.random.default_rng(2)
    s, out, r = np.zeros(env.N_STATE), np.zeros(env.N_STATE), np.zeros(3)
    reset(s, rng)
    a = np.array([37.5, 0.0, 0.0])
    step(s, a, rng, out)
    env.dimension_rewards(s, a, out, r)
    rho = out[S["rho"]]
    expected = -((1 - 37.5 / 90) + (250 * rho if rho > 250 else 0.0) / (250**2 + 2 * 15**2))
    assert out[S["speed_x"]] != 37.5 and r[0] == pytest.approx(expected)
