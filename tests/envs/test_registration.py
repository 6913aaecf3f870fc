"""Shipped problems are Gymnasium ids; generated packages register themselves; the views take standard keywords."""

from __future__ import annotations

import importlib
import types

import gymnasium
import numpy as np
import pytest
from gymnasium import spaces
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import api_test, max_cycles_test, parallel_api_test, parallel_seed_test
from view_helpers import private_code_cache, warned  # noqa: F401  (an autouse fixture)

from drlspec.codegen.env_module import max_steps
from drlspec.envs import gym as shipped
from drlspec.envs.simulators import SimulatorUnavailable, factory
from drlspec.spec.build import load_spec

RUNNABLE = ["mountain_car_3d.yaml", "scara_rtg.yaml", "ball_pushing.yaml", "dribbling.yaml"]


def ids_of(spec_file: str) -> list[str]:
    return [env_id for env_id, (spec, _) in shipped._REGISTERED.items() if spec == spec_file]


def test_every_shipped_problem_and_variant_is_registered_with_the_spec_step_limit() -> None:
    for spec_file, name in shipped.SHIPPED.items():
        loaded = load_spec(str(shipped.SPECS / spec_file))
        expected = {f"drlspec/{name}-v0"} | {
            f"drlspec/{name}-{label.replace('+', '-')}-v0" for label in loaded.spec.variants
        }
        assert set(ids_of(spec_file)) == expected
        for env_id in expected:
            assert gymnasium.spec(env_id).max_episode_steps == max_steps(loaded)
    assert "drlspec/MountainCar3D-CRL-5a-v0" in gymnasium.registry


@pytest.mark.parametrize("spec_file", RUNNABLE)
def test_make_builds_every_variant_and_the_checker_gives_warned(spec_file: str) -> None:
    for env_id in ids_of(spec_file):
        env = gymnasium.make(env_id, render_mode="rgb_array")
        assert warned(lambda env=env: check_env(env.unwrapped)) == [], env_id
        observation, _ = env.reset(seed=4)
        assert env.observation_space.contains(observation)
        frame = env.render()
        assert frame.ndim == 3 and frame.shape[2] == 3 and frame.dtype == np.uint8
        env.close()


def test_a_centralized_variant_offers_its_joint_action_set_as_discrete() -> None:
    env = gymnasium.make("drlspec/MountainCar3D-CRL-5a-v0")
    assert env.action_space == spaces.Discrete(5)
    env.reset(seed=0)
    start, after = env.unwrapped.state(), np.zeros(4)
    observation, _, _, _, info = env.step(2)  # row 2 of CRL-5a's table: push east
    env.unwrapped.description.step(start, np.array([1.0, 0.0]), np.random.default_rng(0), after)
    assert observation.tolist() == after.tolist()
    assert set(info) == {"success"}
    assert gymnasium.make("drlspec/BallPushing-CRL-v0").action_space == spaces.Discrete(15)


def test_the_time_limit_truncates_at_the_spec_step_limit() -> None:
    env = gymnasium.make("drlspec/ScaraRTG-v0")
    env.reset(seed=0)
    still = np.array([2, 2, 2, 2])  # every joint's "0.0" increment: the arm never moves
    steps, truncated = 0, False
    while not truncated:
        _, _, terminated, truncated, _ = env.step(still)
        assert not terminated
        steps += 1
    assert steps == 400


def test_make_vec_steps_a_batch() -> None:
    vector = gymnasium.make_vec("drlspec/MountainCar3D-CRL-5a-v0", num_envs=3, vectorization_mode="sync")
    observations, _ = vector.reset(seed=0)
    assert observations.shape == (3, 4)
    _, rewards, _, _, _ = vector.step(np.array([1, 2, 3]))
    assert rewards.tolist() == [-1.0, -1.0, -1.0]
    vector.close()


def test_the_kicking_env_is_made_and_steps() -> None:
    env = gymnasium.make("drlspec/InwalkKicking-DRL-Ind-v0")
    observation, _ = env.reset(seed=0)
    assert observation.shape == (3,) and observation[0] == 800.0  # ρ ≥ 950 at the start, perceived clipped
    env.step(env.action_space.sample())
    env.close()


def test_a_decentralized_variant_gives_each_agent_its_declared_state() -> None:
    env = shipped.parallel_env("drlspec/MountainCar3D-DRL-ObsL-Ind-v0")
    observations, _ = env.reset(seed=0)
    assert env.possible_agents == ["agent_x", "agent_y"]
    assert {a: o.shape for a, o in observations.items()} == {"agent_x": (2,), "agent_y": (2,)}
    assert observations["agent_x"].tolist() == env.state()[[0, 1]].tolist()  # x, x_dot
    assert observations["agent_y"].tolist() == env.state()[[2, 3]].tolist()  # y, y_dot
    assert env.state_space.shape == (4,) and env.metadata["name"] == "mountain_car_3d:DRL-ObsL-Ind"
    full = shipped.parallel_env("drlspec/MountainCar3D-DRL-ObsF-Ind-v0")
    assert {a: o.shape for a, o in full.reset(seed=0)[0].items()} == {"agent_x": (4,), "agent_y": (4,)}


def test_the_centralized_view_hides_what_the_spec_declares_unobservable() -> None:
    env = gymnasium.make("drlspec/ScaraRTG-v0").unwrapped
    observed = [env.description.vector_names[i] for i in env.observed]
    assert observed == ["sign_x", "sign_y", "sign_z"]
    assert env.state().shape == (16,)


def test_the_generated_package_registers_itself_and_its_views_take_the_standard_keywords() -> None:
    package = importlib.import_module("generated.scara_rtg")
    ids = package.register(namespace="test-user")
    assert ids[0] == "test-user/ScaraRtg-v0" and "test-user/ScaraRtg-DRL-CAdec-v0" in ids
    env = gymnasium.make("test-user/ScaraRtg-DRL-Ind-v0", render_mode="rgb_array")
    env.reset(seed=1)
    assert env.render().shape[2] == 3
    assert env.spec is not None and env.spec.max_episode_steps == 400
    parallel = package.parallel_env("DRL-Ind", max_cycles=4)
    assert parallel.metadata["name"] == "scara_rtg:DRL-Ind" and parallel.state().shape == (16,)


@pytest.mark.parametrize("variant", [None, "DRL-Ind", "DRL-Lenient"])
def test_pettingzoo_max_cycles_api_and_seed_tests_pass_without_warnings(variant: str | None) -> None:
    package = importlib.import_module("generated.scara_rtg")
    module = types.SimpleNamespace(
        parallel_env=lambda **kw: package.parallel_env(variant, **kw),
        env=lambda **kw: package.aec_env(variant, **kw),
    )

    def checks() -> None:
        max_cycles_test(module)
        parallel_api_test(package.parallel_env(variant), num_cycles=50)
        parallel_seed_test(lambda: package.parallel_env(variant))
        if variant is not None:  # the base's agents are named after action dimensions (u1…), not agent_N
            api_test(package.aec_env(variant), num_cycles=20)

    assert warned(checks) == []


def test_the_env_module_offers_max_cycles_and_the_aec_form() -> None:
    module = importlib.import_module("generated.mountain_car_3d.env")
    assert warned(lambda: max_cycles_test(module)) == []
    assert module.gym_env(render_mode="rgb_array").metadata["name"] == "mountain_car_3d"


def test_an_unknown_render_mode_is_refused() -> None:
    module = importlib.import_module("generated.mountain_car_3d.env")
    with pytest.raises(ValueError, match="render_mode"):
        module.gym_env(render_mode="ansi")


def test_human_mode_draws_into_a_window_and_returns_nothing() -> None:
    import matplotlib

    matplotlib.use("Agg")
    env = importlib.import_module("generated.mountain_car_3d.env").gym_env(render_mode="human")
    env.reset(seed=0)
    env.step(np.array([2, 2]))
    assert env.render() is None
    assert env._core.painter is not None and len(env._core.painter.states) == 2
    env.close()


def test_a_pending_simulator_builds_functions_that_raise_when_called() -> None:
    make_reset, make_step = factory("some_world")
    with pytest.raises(SimulatorUnavailable, match="some_world"):
        make_reset({})(np.zeros(3), np.random.default_rng(0))
    with pytest.raises(SimulatorUnavailable, match="some_world"):
        make_step({})(np.zeros(3), np.zeros(1), np.random.default_rng(0), np.zeros(3))


def test_the_views_are_typed() -> None:
    from typing import get_type_hints

    from drlspec.envs.views import CentralizedEnv, DecentralizedEnv

    module = importlib.import_module("generated.mountain_car_3d.env")
    assert get_type_hints(module.gym_env)["return"] is CentralizedEnv
    assert get_type_hints(module.parallel_env)["return"] is DecentralizedEnv
    package = importlib.import_module("generated.mountain_car_3d")
    assert package.gym_env.__annotations__["return"] == "CentralizedEnv"
    assert package.parallel_env.__annotations__["return"] == "DecentralizedEnv"


@pytest.mark.parametrize("env_id", ["drlspec/BallPushing-DRL-Ind-v0", "drlspec/BallDribbling-DRL-Ind-v0"])
def test_soccer_variants_pass_the_pettingzoo_tests_without_warnings(env_id: str) -> None:
    def checks() -> None:
        parallel_api_test(shipped.parallel_env(env_id), num_cycles=50)
        parallel_seed_test(lambda: shipped.parallel_env(env_id))

    assert warned(checks) == []


def test_the_module_prefix_and_register_all_register_the_ids() -> None:
    import drlspec.envs

    ids = drlspec.envs.register_all()
    assert "drlspec/BallDribbling-CRL-v0" in ids and len(ids) == len(set(ids))
    env = gymnasium.make("drlspec.envs.gym:drlspec/MountainCar3D-DRL-ObsL-Ind-v0")
    assert env.action_space == spaces.MultiDiscrete([3, 3])
