"""Generated environments run, pass the Gymnasium and PettingZoo checkers, and are seeded."""

from __future__ import annotations

import importlib
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import parallel_api_test, parallel_seed_test

ROOT = Path(__file__).resolve().parents[2]
RUNNABLE = ["mountain_car_3d", "scara_rtg"]


@pytest.fixture(scope="module", autouse=True)
def _generated_on_path():
    sys.path.insert(0, str(ROOT / "generated"))
    yield
    sys.path.remove(str(ROOT / "generated"))


def env_module(name: str):
    return importlib.import_module(f"{name}.env")


@pytest.mark.parametrize("name", RUNNABLE)
def test_gymnasium_checker_passes_without_warnings(name: str) -> None:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env_module(name).gym_env(), skip_render_check=True)
    assert [str(w.message) for w in caught] == []


@pytest.mark.parametrize("name", RUNNABLE)
def test_pettingzoo_checkers_pass_without_warnings(name: str) -> None:
    module = env_module(name)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        parallel_api_test(module.parallel_env(), num_cycles=100)
        parallel_seed_test(module.parallel_env)
    assert [str(w.message) for w in caught] == []


@pytest.mark.parametrize("name", RUNNABLE)
def test_observations_stay_inside_their_finite_bounds(name: str) -> None:
    """The Box bounds are honest: finite, and every observation of a random rollout lies inside."""
    env = env_module(name).gym_env()
    space = env.observation_space
    assert np.all(np.isfinite(space.low)) and np.all(np.isfinite(space.high))
    assert space.dtype == np.float64
    env.action_space.seed(5)
    observation, _ = env.reset(seed=5)
    for _ in range(400):
        names = [env.description.vector_names[i] for i in env.observed]
        assert space.contains(observation), dict(zip(names, observation, strict=True))
        observation, _, terminated, truncated, _ = env.step(env.action_space.sample())
        if terminated or truncated:
            observation, _ = env.reset()


def test_decentralized_agents_are_named_after_action_dimensions() -> None:
    env = env_module("mountain_car_3d").parallel_env()
    observations, _ = env.reset(seed=3)
    assert env.possible_agents == ["fx", "fy"]
    assert observations["fx"].shape == (4,)


def test_mountain_car_dynamics_match_the_thesis() -> None:
    """One step from rest with full east push, by the equations of §5.2."""
    module = env_module("mountain_car_3d")
    state, after = np.zeros(4), np.zeros(4)
    module.reset(state, np.random.default_rng(0))
    module.step(state, np.array([1.0, 0.0]), np.random.default_rng(0), after)
    x = -np.pi / 6
    x_dot = 0.999 * (0.001 - 0.0025 * np.cos(3 * x))
    assert after[0] == pytest.approx(x + x_dot)
    assert after[1] == pytest.approx(x_dot)
    module.step(state, np.array([1.0, 1.0]), np.random.default_rng(0), after)
    assert after[1] == pytest.approx(0.999 * (0.001 / np.sqrt(2) - 0.0025 * np.cos(3 * x)))


def test_scara_forward_kinematics_match_casadi() -> None:
    from drlspec.envs.kinematics import evaluate_tool
    from drlspec.spec.build import load_spec

    chain = load_spec("specs/scara_rtg.yaml").spec.dynamics
    module = env_module("scara_rtg")
    names = module.DESCRIPTION.vector_names
    state, after = np.zeros(len(names)), np.zeros(len(names))
    module.reset(state, np.random.default_rng(1))
    module.step(state, np.array([0.02, -0.01, 0.02, -0.02]), np.random.default_rng(1), after)
    joints = [after[names.index(j)] for j in ("t1", "t2", "t3", "d4")]
    tool = [after[names.index(t)] for t in ("tool_x", "tool_y", "tool_z")]
    assert tool == pytest.approx(evaluate_tool(chain, joints))
