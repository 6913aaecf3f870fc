"""The registered views used through outside libraries, each asserting zero warnings.

Gymnasium's checker and ``make``/``make_vec`` and PettingZoo's API, seed and max-cycles
tests are in ``test_registration.py`` and ``tests/codegen/test_environments.py``; this
file adds PettingZoo's AEC ↔ parallel conversions and SuperSuit's wrappers.
"""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np
import pytest
from pettingzoo.test import api_test, parallel_api_test, parallel_seed_test
from pettingzoo.utils.conversions import aec_to_parallel, parallel_to_aec
from view_helpers import private_code_cache, warned  # noqa: F401  (an autouse fixture)

from drlspec.envs import gym as shipped

supersuit = pytest.importorskip("supersuit")

DECENTRALIZED = "drlspec/MountainCar3D-DRL-ObsL-Ind-v0"
CENTRALIZED = "drlspec/MountainCar3D-CRL-5a-v0"
NUMBERED = "drlspec/ScaraRTG-DRL-Ind-v0"
"""Agents named agent_1…agent_4, as PettingZoo's AEC api_test recommends (MC3D's are agent_x, agent_y)."""


def rollout(env: Any, seed: int, steps: int = 30) -> list[np.ndarray]:
    """Observations of a parallel env under actions drawn from seeded action spaces."""
    observations, _ = env.reset(seed=seed)
    for number, agent in enumerate(env.agents):
        env.action_space(agent).seed(seed + number)
    seen = [np.concatenate([observations[a] for a in env.possible_agents])]
    for _ in range(steps):
        if not env.agents:
            break
        actions = {agent: env.action_space(agent).sample() for agent in env.agents}
        observations, *_ = env.step(actions)
        seen.append(np.concatenate([observations[a] for a in env.possible_agents if a in observations]))
    return seen


def test_parallel_to_aec_passes_the_aec_api_test_without_warnings() -> None:
    assert warned(lambda: api_test(parallel_to_aec(shipped.parallel_env(NUMBERED)), num_cycles=30)) == []


def test_the_aec_parallel_round_trip_behaves_like_the_original_without_warnings() -> None:
    def check() -> None:
        round_trip = aec_to_parallel(parallel_to_aec(shipped.parallel_env(DECENTRALIZED)))
        parallel_api_test(round_trip, num_cycles=30)
        parallel_seed_test(lambda: aec_to_parallel(parallel_to_aec(shipped.parallel_env(DECENTRALIZED))))
        direct = rollout(shipped.parallel_env(DECENTRALIZED), seed=7)
        converted = rollout(aec_to_parallel(parallel_to_aec(shipped.parallel_env(DECENTRALIZED))), seed=7)
        assert len(direct) == len(converted) > 1
        for a, b in zip(direct, converted, strict=True):
            np.testing.assert_array_equal(a, b)

    assert warned(check) == []


def test_supersuit_turns_the_decentralized_view_into_a_vector_env_without_warnings() -> None:
    def check() -> None:
        env = shipped.parallel_env(DECENTRALIZED)
        vector = supersuit.pettingzoo_env_to_vec_env_v1(env)
        assert vector.num_envs == len(env.possible_agents) == 2
        observations, _ = vector.reset(seed=3)
        assert observations.shape == (2, 2)
        assert vector.observation_space.contains(observations[0])
        actions = np.array([vector.action_space.sample() for _ in range(vector.num_envs)])
        observations, rewards, terminated, truncated, _ = vector.step(actions)
        assert observations.shape == (2, 2) and rewards.shape == (2,)
        assert terminated.shape == truncated.shape == (2,)

    assert warned(check) == []


def test_supersuit_frame_stack_and_dtype_wrap_the_parallel_view_without_warnings() -> None:
    def check() -> None:
        env = supersuit.dtype_v0(supersuit.frame_stack_v1(shipped.parallel_env(DECENTRALIZED), 3), np.float32)
        observations, _ = env.reset(seed=5)
        for agent in env.possible_agents:
            assert observations[agent].shape == (6,) and observations[agent].dtype == np.float32
            assert env.observation_space(agent).shape == (6,)
        observations, *_ = env.step({agent: env.action_space(agent).sample() for agent in env.agents})
        assert all(observations[agent].dtype == np.float32 for agent in observations)
        parallel_api_test(supersuit.dtype_v0(shipped.parallel_env(DECENTRALIZED), np.float32), num_cycles=20)

    assert warned(check) == []


def test_supersuit_wraps_the_registered_gymnasium_view_without_warnings() -> None:
    def check() -> None:
        env = supersuit.frame_stack_v1(gymnasium.make(CENTRALIZED), 4)
        observation, _ = env.reset(seed=11)
        base = gymnasium.make(CENTRALIZED).observation_space.shape
        assert base is not None and observation.shape == (4 * base[0],)
        assert env.observation_space.contains(observation)
        observation, *_ = env.step(env.action_space.sample())
        assert env.observation_space.contains(observation)

    assert warned(check) == []
