"""The batched ``CompiledVectorEnv``: the same trajectories as N single envs, Gymnasium's vector API, no warnings."""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterator
from types import ModuleType
from typing import Any

import gymnasium
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv
from view_helpers import private_code_cache, warned  # noqa: F401  (an autouse fixture)
from world_helpers import pymunk_packages

from drlspec.envs import gym as shipped  # noqa: F401  (registers the ids)
from drlspec.envs.vector import CompiledVectorEnv

LIMIT = 40
"""A short time limit, so that every rollout below autoresets copies many times."""
IDS = [
    "drlspec/MountainCar3D-CRL-5a-v0",  # Discrete actions, a step that draws nothing
    "drlspec/BallPushing-DRL-Ind-v0",  # MultiDiscrete, a noisy step
    "drlspec/BallDribbling-CRL-v0",  # Discrete(125)
    "drlspec/BallDribbling-v0",  # the base: one agent per action dimension
]


def rollout(vector: Any, seed: int, steps: int) -> list[tuple]:
    """(reset, then each step's) results under actions from the seeded batched action space."""
    results: list[tuple] = [vector.reset(seed=seed)]
    vector.action_space.seed(seed)
    results += [vector.step(vector.action_space.sample()) for _ in range(steps)]
    return results


def assert_same(ours: Any, theirs: Any) -> None:
    """Equal arrays, dicts of them (infos) and object arrays of observations (``final_obs``)."""
    if isinstance(ours, dict):
        assert ours.keys() == theirs.keys()
        for key in ours:
            assert_same(ours[key], theirs[key])
    elif isinstance(ours, tuple):
        assert len(ours) == len(theirs)
        for a, b in zip(ours, theirs, strict=True):
            assert_same(a, b)
    elif isinstance(ours, np.ndarray) and ours.dtype == object:
        for a, b in zip(ours, theirs, strict=True):
            assert (a is None and b is None) or np.array_equal(a, b)
    else:
        np.testing.assert_array_equal(ours, theirs)
        assert np.asarray(ours).dtype == np.asarray(theirs).dtype


@pytest.mark.parametrize("env_id", IDS)
def test_make_vec_builds_the_compiled_batch_and_matches_n_single_envs(env_id: str) -> None:
    """Copy i with reset(seed=s) is a single env reset(seed=s + i), autoreset on the step after it ended."""
    n, seed, steps = 3, 5, 150

    def check() -> None:
        vector = gymnasium.make_vec(env_id, num_envs=n, max_episode_steps=LIMIT)
        assert isinstance(vector, CompiledVectorEnv) and vector.metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP
        singles = [gymnasium.make(env_id, max_episode_steps=LIMIT) for _ in range(n)]
        observations, _ = vector.reset(seed=seed)
        expected = [env.reset(seed=seed + i)[0] for i, env in enumerate(singles)]
        np.testing.assert_array_equal(observations, expected)
        vector.action_space.seed(seed)
        ended, resets = [False] * n, 0
        for _ in range(steps):
            actions = vector.action_space.sample()
            observations, rewards, terminated, truncated, _ = vector.step(actions)
            assert vector.observation_space.contains(observations)
            for i, env in enumerate(singles):
                if ended[i]:
                    expected_i, reward_i, ended[i], resets = env.reset()[0], 0.0, False, resets + 1
                    assert not terminated[i] and not truncated[i]
                else:
                    expected_i, single_reward, term_i, trunc_i, _ = env.step(actions[i])
                    reward_i = float(single_reward)
                    assert (terminated[i], truncated[i]) == (term_i, trunc_i)
                    ended[i] = term_i or trunc_i
                np.testing.assert_array_equal(observations[i], expected_i)
                assert rewards[i] == reward_i
        assert resets >= n  # every copy restarted at least once within the rollout

    assert warned(check) == []


@pytest.mark.parametrize("mode", [AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP])
def test_every_autoreset_mode_gives_what_gymnasiums_sync_vector_env_gives(mode: AutoresetMode) -> None:
    env_id = "drlspec/BallPushing-CRL-v0"
    kwargs: dict[str, Any] = {"num_envs": 4, "max_episode_steps": LIMIT}

    def check() -> None:
        ours = gymnasium.make_vec(env_id, autoreset_mode=mode, **kwargs)
        theirs = gymnasium.make_vec(env_id, vectorization_mode="sync", vector_kwargs={"autoreset_mode": mode}, **kwargs)
        assert isinstance(theirs, SyncVectorEnv) and ours.metadata["autoreset_mode"] is mode
        assert ours.observation_space == theirs.observation_space and ours.action_space == theirs.action_space
        assert ours.single_action_space == theirs.single_action_space
        for a, b in zip(rollout(ours, 2, 200), rollout(theirs, 2, 200), strict=True):
            assert_same(a, b)

    assert warned(check) == []


def test_with_autoreset_disabled_the_user_resets_the_ended_copies_by_mask() -> None:
    vector = gymnasium.make_vec(
        "drlspec/MountainCar3D-CRL-5a-v0", num_envs=2, max_episode_steps=3, autoreset_mode="Disabled"
    )
    single = gymnasium.make("drlspec/MountainCar3D-CRL-5a-v0", max_episode_steps=3)
    vector.reset(seed=0)
    single.reset(seed=1)
    for _ in range(3):
        _, _, _, truncated, _ = vector.step(np.array([0, 0]))
        single.step(0)
    assert truncated.tolist() == [True, True]
    with pytest.raises(RuntimeError, match="autoreset is disabled"):
        vector.step(np.array([0, 0]))
    observations, _ = vector.reset(options={"reset_mask": np.array([False, True])})
    np.testing.assert_array_equal(observations[1], single.reset()[0])  # copy 1 continues its own generator
    with pytest.raises(RuntimeError, match="autoreset is disabled"):
        vector.step(np.array([0, 0]))  # copy 0 still waits for its reset
    vector.reset(options={"reset_mask": np.array([True, False])})
    observations, *_ = vector.step(np.array([0, 0]))
    np.testing.assert_array_equal(observations[1], single.step(0)[0])


def test_gymnasiums_vector_wrappers_run_on_it_without_warnings() -> None:
    from gymnasium.wrappers.vector import NormalizeObservation, RecordEpisodeStatistics

    def check() -> None:
        vector = RecordEpisodeStatistics(
            NormalizeObservation(gymnasium.make_vec("drlspec/BallDribbling-CRL-v0", num_envs=4, max_episode_steps=20))
        )
        vector.reset(seed=0)
        vector.action_space.seed(0)
        lengths, restarting, reported = np.zeros(4, dtype=int), np.zeros(4, dtype=bool), 0
        for _ in range(60):
            *_, terminated, truncated, infos = vector.step(vector.action_space.sample())
            lengths = np.where(restarting, 0, lengths + 1)  # a copy's autoreset step starts its next episode
            if "episode" in infos:
                ended = infos["_episode"]
                assert infos["episode"]["l"][ended].tolist() == lengths[ended].tolist()
                reported += int(ended.sum())
            restarting = terminated | truncated
            assert (lengths <= 20).all() and truncated.tolist() == (lengths == 20).tolist()
        assert reported >= 8
        vector.close()

    assert warned(check) == []


def test_a_generated_package_registers_its_vector_entry_point() -> None:
    package = importlib.import_module("generated.scara_rtg")
    package.register(namespace="vector-user")
    vector = gymnasium.make_vec("vector-user/ScaraRtg-DRL-Ind-v0", num_envs=2)
    assert isinstance(vector, CompiledVectorEnv) and vector.observation_space.shape == (2, 3)
    assert vector.spec is not None and vector.spec.max_episode_steps == 400


def test_render_modes_empty_batches_and_steps_before_reset_are_refused() -> None:
    with pytest.raises(gymnasium.error.ResetNeeded):
        gymnasium.make_vec("drlspec/ScaraRTG-v0", num_envs=2).step(np.zeros((2, 4), dtype=np.int64))
    with pytest.raises(ValueError, match="does not render"):
        gymnasium.make_vec("drlspec/ScaraRTG-v0", num_envs=2, render_mode="rgb_array")
    with pytest.raises(ValueError, match="num_envs"):
        gymnasium.make_vec("drlspec/ScaraRTG-v0", num_envs=0)


@pytest.fixture(scope="module")
def pymunk_envs(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Callable[[str], ModuleType]]:
    yield from pymunk_packages(tmp_path_factory.mktemp("pymunk_vector"))


@pytest.mark.parametrize("problem", ["ball_pushing", "ball_dribbling"])
def test_a_python_path_world_is_batched_by_the_same_loop(pymunk_envs: Any, problem: str) -> None:
    """``world: pymunk`` steps in Python; the batch still matches Gymnasium's SyncVectorEnv of its single views."""
    module = pymunk_envs(f"{problem}_pymunk.env")

    def check() -> None:
        ours = CompiledVectorEnv(module.DESCRIPTION, num_envs=2, max_episode_steps=15)
        theirs = SyncVectorEnv([lambda: gymnasium.wrappers.TimeLimit(module.gym_env(), 15)] * 2)
        for a, b in zip(rollout(ours, 8, 40), rollout(theirs, 8, 40), strict=True):
            assert_same(a, b)

    assert warned(check) == []
