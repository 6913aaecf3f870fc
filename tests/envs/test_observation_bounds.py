"""Honest bounds: what the soccer views return lies in their spaces, on both worlds; rewards read the truth.

Ball-dribbling's perceived ρ, γ, φ leave their declared (feature-grid) ranges as soon as the
ball gets away, and the hidden poses pass the field's edge on the step that ends an episode.
The views clip what they return to the ranges (the spec's, else the simulator's
``variable_ranges``); the rewards and terminal tests still read the unclipped vector.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Iterator
from types import ModuleType
from typing import Any

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import parallel_api_test, parallel_seed_test
from pettingzoo.test.state_test import state_test
from pettingzoo.utils.conversions import parallel_to_aec
from world_helpers import kinematic_env, pymunk_packages

PROBLEMS = ["ball_pushing", "ball_dribbling"]
EPISODES = {"kinematic": 150, "pymunk": 12}
"""Random episodes per world (the pymunk world steps on the Python path)."""


@pytest.fixture(scope="module")
def pymunk_envs(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Callable[[str], ModuleType]]:
    yield from pymunk_packages(tmp_path_factory.mktemp("pymunk_bounds"))


def env_module(world: str, problem: str, pymunk_envs: Callable[[str], ModuleType]) -> ModuleType:
    return kinematic_env(problem) if world == "kinematic" else pymunk_envs(f"{problem}_pymunk.env")


def random_episodes(env: Any, episodes: int, seed: int) -> Iterator[tuple[Any, np.ndarray]]:
    """(observation, unclipped vector) after the reset and every step of seeded random episodes."""
    env.action_space.seed(seed)
    for episode in range(episodes):
        observation, _ = env.reset(seed=seed + episode)
        yield observation, env._core.state.copy()
        ended = False
        while not ended:
            observation, _, terminated, truncated, _ = env.step(env.action_space.sample())
            ended = terminated or truncated
            yield observation, env._core.state.copy()


@pytest.mark.parametrize("world", ["kinematic", "pymunk"])
@pytest.mark.parametrize("problem", PROBLEMS)
def test_random_episodes_stay_in_the_observation_and_state_spaces(pymunk_envs: Any, problem: str, world: str) -> None:
    env = env_module(world, problem, pymunk_envs).gym_env()
    low, high, names = env.description.low, env.description.high, env.description.vector_names
    assert np.isfinite(env.state_space.low).all() and np.isfinite(env.state_space.high).all()
    beyond, steps = np.zeros(low.size, dtype=bool), 0
    for observation, vector in random_episodes(env, EPISODES[world], seed=3):
        assert env.observation_space.contains(observation), observation
        assert env.state_space.contains(env.state())
        np.testing.assert_array_equal(observation, np.clip(vector, low, high)[env.observed])
        beyond |= (vector < low) | (vector > high)
        steps += 1
    assert steps > 10 * EPISODES[world]
    clipped = {names[i] for i in np.flatnonzero(beyond)}
    print(f"{problem}/{world}: {steps} steps; beyond their ranges, so clipped by the views: {sorted(clipped)}")
    if problem == "ball_dribbling":  # random dribbling loses the ball: the perceived values leave the grid
        assert {"gamma", "phi"} | ({"rho"} if world == "kinematic" else set()) <= clipped


def test_dribbling_rewards_read_the_perceived_values_unclipped() -> None:
    """The agents' rewards are the spec's on the unclipped vector, and differ from those on the clipped one."""
    env = kinematic_env("ball_dribbling").parallel_env()
    description, low, high = env.description, env.description.low, env.description.high
    on_truth, on_clipped = np.zeros(3), np.zeros(3)
    differs = 0
    for episode in range(40):
        env.reset(seed=episode)
        for agent in env.possible_agents:
            env.action_space(agent).seed(episode)
        while env.agents:
            actions = {agent: env.action_space(agent).sample() for agent in env.agents}
            values = np.array([description.action_values[a][actions[a]] for a in env.possible_agents])
            before = env._core.state.copy()
            _, rewards, *_ = env.step(actions)
            after = env._core.state
            description.dimension_rewards(before, values, after, on_truth)
            description.dimension_rewards(np.clip(before, low, high), values, np.clip(after, low, high), on_clipped)
            assert [rewards[a] for a in env.possible_agents] == on_truth.tolist()
            differs += not np.array_equal(on_truth, on_clipped)
    assert differs > 0


@pytest.mark.parametrize("world", ["kinematic", "pymunk"])
@pytest.mark.parametrize("problem", PROBLEMS)
def test_the_checkers_and_pettingzoos_state_test_pass_without_warnings(
    pymunk_envs: Any, problem: str, world: str
) -> None:
    module = env_module(world, problem, pymunk_envs)
    cycles = 200 if world == "kinematic" else 40
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(module.gym_env(), skip_render_check=True)
        parallel_api_test(module.parallel_env(), num_cycles=cycles)
        parallel_seed_test(module.parallel_env)
        state_test(parallel_to_aec(module.parallel_env()), module.parallel_env(), num_cycles=cycles)
    assert [str(w.message) for w in caught] == []
