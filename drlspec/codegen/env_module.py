"""Render a spec's environment module (``env.py``) from its plan."""

from __future__ import annotations

import importlib
import math
import re
import textwrap

from drlspec.codegen.env_plan import (
    Function,
    action_layout,
    env_functions,
    imports_for,
    reward_function,
    variable_ranges,
    vector_layout,
)
from drlspec.codegen.pycode import block_literal, bracketed, import_block, literal, local, number
from drlspec.codegen.templating import render
from drlspec.envs.simulators._pymunk_worlds import world_module
from drlspec.resolved import SIMULATORS, ResolvedSpec
from drlspec.spec.build import LoadedSpec
from drlspec.spec.problem import SimulatorDynamics


def _floats(values: list[float], indent: int = 4) -> str:
    """A list literal; unbounded ends become ``np.inf`` (the module imports numpy)."""
    shown = [("-np.inf" if v < 0 else "np.inf") if math.isinf(v) else number(v) for v in values]
    return bracketed("[", shown, "]", indent)


def _simulator_ranges(loaded: LoadedSpec) -> dict[str, tuple[float, float]]:
    """A built-in simulator's finite range of each of its variables (``variable_ranges``; none if it has none)."""
    dynamics = loaded.spec.dynamics
    if not isinstance(dynamics, SimulatorDynamics):
        return {}
    ranges = getattr(importlib.import_module(f"drlspec.envs.simulators.{dynamics.name}"), "variable_ranges", None)
    return ranges(dict(dynamics.parameters)) if ranges else {}


def _ranges(loaded: LoadedSpec) -> tuple[str, str]:
    """The bounds of the vector: the spec's ranges, else the simulator's, else unbounded."""
    ranges = {**_simulator_ranges(loaded), **variable_ranges(loaded)}
    lows, highs = [], []
    for name in vector_layout(loaded).names:
        low, high = ranges.get(name, (float("-inf"), float("inf")))
        lows.append(low)
        highs.append(high)
    return _floats(lows), _floats(highs)


def _dimension_texts(ctx: ResolvedSpec) -> list[str]:
    """For each action dimension, the reward of the agent that controls it."""
    texts = []
    for dim in ctx.spec.actions.dimensions:
        owner = ctx.owner_of(dim)
        _, text = ctx.reward_of(owner)
        texts.append(text or "0")
    return texts


def _joint_text(ctx: ResolvedSpec) -> list[str]:
    """The global reward, or the mean of the individual ones when none is declared."""
    if ctx.spec.rewards.global_:
        return [ctx.spec.rewards.global_]
    texts = list(ctx.spec.rewards.individual.values())
    return ["(" + " + ".join(f"({t})" for t in texts) + f") / {len(texts)}"]


def _observations(ctx: ResolvedSpec) -> list[tuple[str, str]]:
    layout = vector_layout(ctx.loaded)
    result = []
    for dim in ctx.spec.actions.dimensions:
        owner = ctx.owner_of(dim)
        indices = [layout.index(name) for name in ctx.state_of(owner)]
        result.append((dim, "[" + ", ".join(map(str, indices)) + "]"))
    return result


def _simulator_parameters(dynamics: SimulatorDynamics, time_step: float) -> str:
    """The simulator's parameters after validation (typed values only), and the problem's time step."""
    validated = SIMULATORS[dynamics.name].parameters.model_validate(dynamics.parameters)
    return block_literal({**validated.model_dump(mode="json"), "time_step": time_step})


def _step_draws(functions: list[Function]) -> bool:
    """Whether ``step`` draws random numbers (the views skip passing a generator to one that does not)."""
    (step,) = [fn for fn in functions if fn.name == "step"]
    return bool(re.search(r"\brng\b", "\n".join(step.body)))


def max_steps(loaded: LoadedSpec) -> int:
    """The episode step limit: ``max_steps``, else ``max_time / time_step`` (0: none)."""
    problem = loaded.spec.problem
    if problem.max_steps:
        return problem.max_steps
    return round(problem.max_time / problem.time_step) if problem.max_time else 0


def render_env(loaded: LoadedSpec, source: str) -> str:
    """The source of ``env.py`` for the (base) spec; ``source`` names the spec file."""
    ctx = ResolvedSpec(loaded)
    spec = loaded.spec
    functions = env_functions(loaded)
    functions.append(
        reward_function("joint_reward", _joint_text(ctx), "The centralized reward (spec: rewards.global).", loaded)
    )
    dimension_rewards: Function = reward_function(
        "dimension_rewards",
        _dimension_texts(ctx),
        "One reward per action dimension: that of the agent controlling it.",
        loaded,
    )
    uses_math, helpers = imports_for([*functions, dimension_rewards])
    low, high = _ranges(loaded)
    dynamics = spec.dynamics
    simulator = world_module(dynamics.name, dynamics.world) if isinstance(dynamics, SimulatorDynamics) else None
    return render(
        "env.py.j2",
        title=spec.problem.title or spec.problem.name,
        source=source,
        description=textwrap.fill(" ".join(spec.problem.description.split()), width=92),
        name=spec.problem.name,
        vector_names=list(vector_layout(loaded).names),
        layout_doc=textwrap.fill(
            f"Vector layout (`s`): {', '.join(vector_layout(loaded).names)}. "
            f"Action vector (`a`): {', '.join(action_layout(loaded).names)}.",
            width=92,
        ),
        vector_literal=bracketed("[", [literal(n) for n in vector_layout(loaded).names], "]", 4),
        action_names=list(action_layout(loaded).names),
        max_steps=max_steps(loaded),
        parameters=[(local(n), number(v)) for n, v in spec.parameters.items()],
        functions=functions,
        dimension_rewards=dimension_rewards,
        imports=import_block(
            ["math"] if uses_math else [],
            {
                "numpy as np": [],
                "numba": ["njit"],
                "drlspec.envs.registration": ["aec_view"],
                "drlspec.envs.views": ["CentralizedEnv", "DecentralizedEnv", "EnvDescription"],
                "pettingzoo.utils.env": ["AECEnv"],
                **({"drlspec.expr.runtime_helpers": helpers} if helpers else {}),
                **({"drlspec.envs.simulators": [f"{simulator} as simulator"]} if simulator else {}),
            },
        ),
        simulator=simulator,
        simulator_parameters=(
            _simulator_parameters(dynamics, spec.problem.time_step) if isinstance(dynamics, SimulatorDynamics) else ""
        ),
        simulator_indices=SIMULATORS[dynamics.name].indices if isinstance(dynamics, SimulatorDynamics) else (),
        low=low,
        high=high,
        action_values=[(d, _floats(dim.discrete_values(), 8)) for d, dim in spec.actions.dimensions.items()],
        observations=_observations(ctx),
        step_draws=_step_draws(functions),
    )
