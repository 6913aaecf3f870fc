"""Steps/s of the Gymnasium and PettingZoo views vs drlspec's own training kernel, 3D mountain car.

Usage: ``python benchmarks/bench_views.py [steps] [episodes]``.
The views step the generated env (``generated/mountain_car_3d``) with actions drawn before
timing starts, so the figure is the view's own per-step cost (action table, compiled step,
reward, one ``success()``, the observation copy) and no policy. The kernel runs
DRL-ObsF-Ind (which also learns: RBF features, SARSA(λ) for two agents). The batched
``CompiledVectorEnv`` (``gymnasium.make_vec``) counts every copy's step. All in this process
on one core; the ratios printed are kernel steps/s over view steps/s, and the vector env's
steps/s over the single CRL-5a view's.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from benchmarks.bench_sarsa import drlspec_rate
from generated import mountain_car_3d as package


def _rate(reset: Callable[[], Any], step: Callable[[Any], tuple], actions: list[Any]) -> float:
    """Steps/s of ``step`` over ``actions`` (episodes restarted as they end), after a warm-up."""
    reset()
    for action in actions[:1000]:
        step(action)
    reset()
    start = time.perf_counter()
    for action in actions:
        result = step(action)
        if result[2] or result[3]:
            reset()
    return len(actions) / (time.perf_counter() - start)


def gym_rate(variant: str | None, steps: int) -> float:
    env = package.gym_env(variant)
    env.action_space.seed(0)
    actions = [env.action_space.sample() for _ in range(steps)]
    return _rate(lambda: env.reset(seed=0), env.step, actions)


def parallel_rate(variant: str, steps: int) -> float:
    env = package.parallel_env(variant)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    actions = [{a: int(rng.integers(env.action_space(a).n)) for a in env.possible_agents} for _ in range(steps)]

    def step(action: dict[str, int]) -> tuple:
        result = env.step(action)
        return result[0], result[1], not env.agents, False

    return _rate(lambda: env.reset(seed=0), step, actions)


def vector_rate(variant: str, num_envs: int, steps: int) -> float:
    """Steps/s (counting every copy) of ``num_envs`` batched copies, autoreset included."""
    from drlspec.envs.registration import vector_view

    env = vector_view(package.__name__, dict(package.SCHEMES), variant, num_envs)
    env.action_space.seed(0)
    batches = [env.action_space.sample() for _ in range(max(1, steps // num_envs))]
    env.reset(seed=0)
    for actions in batches[:10]:
        env.step(actions)
    start = time.perf_counter()
    for actions in batches:
        env.step(actions)
    return len(batches) * num_envs / (time.perf_counter() - start)


def main() -> None:
    steps = int(sys.argv[1]) if len(sys.argv) > 1 else 200_000
    episodes = int(sys.argv[2]) if len(sys.argv) > 2 else 100
    n_kernel, t_kernel = drlspec_rate(episodes)
    kernel = n_kernel / t_kernel
    print(f"kernel (DRL-ObsF-Ind, learning)   : {kernel:12,.0f} steps/s ({n_kernel} steps)")
    single = gym_rate("CRL-5a", steps)
    for label, rate in (
        ("gym_env() base, MultiDiscrete", gym_rate(None, steps)),
        ("gym_env('CRL-5a'), Discrete(5)", single),
        ("parallel_env('DRL-ObsF-Ind')", parallel_rate("DRL-ObsF-Ind", steps)),
    ):
        print(f"{label:34s}: {rate:12,.0f} steps/s   kernel/view ratio {kernel / rate:5.1f}x")
    for num_envs in (16, 256):
        rate = vector_rate("CRL-5a", num_envs, steps)
        print(
            f"{f'make_vec CRL-5a, {num_envs} copies':34s}: {rate:12,.0f} steps/s   kernel/view ratio "
            f"{kernel / rate:5.1f}x   vector/single {rate / single:5.1f}x"
        )


if __name__ == "__main__":
    main()
