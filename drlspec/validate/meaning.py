"""Rules that keep a spec from meaning something other than what runs.

Each rule turns a case the generated code or the runtime would otherwise ignore or get
wrong into a located finding: run-level model keys that differ between agents, SARSA
without traces given a λ, episodes without a step limit, rewards that are not declared,
and parts of a model the runtime does not implement yet.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from pydantic import BaseModel

from drlspec.resolved import SIMULATORS, ResolvedSpec
from drlspec.spec.learning import CooperativeAdaptation, Model, RBFFeatures, Softmax
from drlspec.spec.merge import Path, dotted
from drlspec.spec.models import Spec
from drlspec.spec.problem import SimulatorDynamics
from drlspec.validate.core import Issue, error, info, rule, warning

_TRANSFER_RUN_LEVEL = (
    *("kind", "probability", "decay", "noise_scale", "noise", "synchronized", "clip_inputs"),
    *("space", "index_noise"),
)

RUN_LEVEL: dict[tuple[str, ...], str] = {
    ("coordination",): "the run has one coordination scheme, with one set of parameters, shared by every learner",
    ("exploration", "synchronized"): "one random stream decides exploration for every learner",
    ("features", "cutoff"): "the kernel truncates every learner's RBF features at one radius",
    **{
        ("transfer", key): "the run shares control with one source of knowledge, by one rule"
        for key in _TRANSFER_RUN_LEVEL
    },
}
"""Model keys that hold one value for the whole run (every other model key is per agent)."""


def _value(model: Model, keys: tuple[str, ...]) -> Any:
    node: Any = model
    for key in keys:
        node = getattr(node, key, None)
    return node


def _overrides(ctx: ResolvedSpec, agent: str, keys: tuple[str, ...]) -> bool:
    return ctx.model_path(agent, *keys)[0] == "agents"


def _difference(value: Any, reference: Any) -> str:
    """`` (kappa 5 here, 2 for the others)``: what differs between two values of a key."""
    if isinstance(value, BaseModel) and type(value) is type(reference):
        parts = [
            f"{name} {getattr(value, name)} here, {getattr(reference, name)} for the others"
            for name in type(value).model_fields
            if getattr(value, name) != getattr(reference, name)
        ]
        return f" ({'; '.join(parts)})" if parts else ""
    shown = getattr(value, "kind", value)
    other = getattr(reference, "kind", reference)
    return f" ({shown} here, {other} for the others)"


@rule("model-run-level", "4.5")
def run_level_keys(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Run-level model keys are equal for all agents; a differing per-agent override is refused."""
    for keys, reason in RUN_LEVEL.items():
        values = {agent: _value(model, keys) for agent, model in ctx.models.items()}
        if len({repr(value) for value in values.values()}) < 2:
            continue
        shared = [agent for agent in values if not _overrides(ctx, agent, keys)]
        reference = values[shared[0] if shared else next(iter(values))]
        for agent, value in values.items():
            if _overrides(ctx, agent, keys) and value != reference:
                yield error(
                    ctx.model_path(agent, *keys),
                    (
                        f"'{dotted(keys)}' is run-level ({reason}); {agent}'s override differs from "
                        f"the other agents' value{_difference(value, reference)}: set it in the shared "
                        "model, not per agent"
                    ),
                )


@rule("learning-algorithm", "4.5")
def algorithm_meaning(ctx: ResolvedSpec) -> Iterator[Issue]:
    """``sarsa`` is one-step SARSA (no traces); ``sarsa_lambda`` learns with eligibility traces."""
    for agent, model in ctx.models.items():
        learning = model.learning
        if model.algorithm == "sarsa":
            if learning.lambda_ != 0:
                yield error(
                    ctx.model_path(agent, "learning", "lambda"),
                    (
                        f"algorithm 'sarsa' is one-step SARSA without eligibility traces, so λ = "
                        f"{learning.lambda_:g} would be ignored: set lambda: 0 or use algorithm: sarsa_lambda"
                    ),
                )
            if "traces" in learning.model_fields_set and learning.traces != "none":
                yield error(
                    ctx.model_path(agent, "learning", "traces"),
                    f"algorithm 'sarsa' keeps no traces, so traces: {learning.traces} would be ignored: "
                    "write traces: none or use algorithm: sarsa_lambda",
                )
            if learning.trace_update != "single":
                yield error(
                    ctx.model_path(agent, "learning", "trace_update"),
                    f"algorithm 'sarsa' keeps no traces, so trace_update: {learning.trace_update} would "
                    "be ignored: remove it or use algorithm: sarsa_lambda",
                )
        elif model.algorithm == "sarsa_lambda" and learning.traces == "none":
            yield error(
                ctx.model_path(agent, "learning", "traces"),
                "algorithm 'sarsa_lambda' learns with eligibility traces; traces: none is one-step "
                "SARSA: write algorithm: sarsa, or accumulating/replacing traces",
            )
        yield from _softmax_form(ctx, agent, model)
        yield from _unused_width(ctx, agent, model)
        yield from _unused_ca_temperature(ctx, agent, model)


def _unused_ca_temperature(ctx: ResolvedSpec, agent: str, model: Model) -> Iterator[Issue]:
    """With softmax learners, the executed action's CA probability is that of their own softmax."""
    coordination = model.coordination
    if (
        isinstance(coordination, CooperativeAdaptation)
        and coordination.probability_of == "executed"
        and isinstance(model.exploration, Softmax)
        and "temperature" in coordination.model_fields_set
    ):
        yield error(
            ctx.model_path(agent, "coordination", "temperature"),
            "the executed action's probability is taken from the softmax that drew it (the exploration "
            "temperature), so this temperature would be ignored: remove it, or use probability_of: sampled",
        )


def _unused_width(ctx: ResolvedSpec, agent: str, model: Model) -> Iterator[Issue]:
    """A grid ``width`` applies to evenly spaced axes only; explicit axes carry their own widths."""
    features = model.features
    if not isinstance(features, RBFFeatures) or "width" not in features.model_fields_set:
        return
    if all(not isinstance(axis, int) for axis in features.cores.values()):
        yield error(
            ctx.model_path(agent, "features", "width"),
            "every axis gives its own centres and widths, so this width applies to none of them: remove it",
        )


def _softmax_form(ctx: ResolvedSpec, agent: str, model: Model) -> Iterator[Issue]:
    exploration = model.exploration
    if not isinstance(exploration, Softmax):
        return
    if exploration.form == "lenient" and model.coordination.kind != "lenient":
        yield error(
            ctx.model_path(agent, "exploration", "form"),
            "form: lenient takes the softmax temperatures from leniency, so it needs coordination "
            f"kind 'lenient' (this model's is '{model.coordination.kind}')",
        )
    elif exploration.form == "lenient" and not isinstance(model.features, RBFFeatures):
        yield info(
            ctx.model_path(agent, "exploration", "form"),
            f"{agent} selects actions by exp((Q − max Q)·κ·(offset + 1 − min T)) with the tabular "
            "lenient temperatures; the temperature schedule only keeps the softmax on",
        )


@rule("problem-episode-limit", "4.1")
def episode_limit(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Every episode ends: ``max_steps``, or ``max_time`` of at least one ``time_step``."""
    problem = ctx.spec.problem
    if problem.max_steps and problem.max_time is None:
        return
    if problem.max_time is None:
        yield error(
            ("problem",),
            "no episode limit: set max_steps (or max_time, divided by time_step); without one every "
            "episode would run for 0 steps",
            at_key=True,
        )
    elif problem.max_steps and round(problem.max_time / problem.time_step) != problem.max_steps:
        yield error(
            ("problem", "max_time"),
            f"max_time {problem.max_time:g} / time_step {problem.time_step:g} is "
            f"{round(problem.max_time / problem.time_step)} steps, but max_steps is {problem.max_steps}: "
            "give one of them, or make them agree",
        )
    elif round(problem.max_time / problem.time_step) < 1:
        yield error(
            ("problem", "max_time"),
            f"max_time {problem.max_time:g} is less than one time_step ({problem.time_step:g}): an "
            "episode would have 0 steps",
        )


def _declared(ctx: ResolvedSpec, agent: str, section: str) -> Iterator[Issue]:
    choice = getattr(ctx.spec.agents[agent], "reward" if section == "rewards" else "goal")
    path, text = ctx.reward_of(agent) if section == "rewards" else ctx.goal_of(agent)
    if text is not None:
        return
    where: Path = ("agents", agent, "reward" if section == "rewards" else "goal")
    what = "reward" if section == "rewards" else "goal"
    if choice is None:
        yield error(("agents", agent), f"{agent} has no {what}: declare {dotted(path)}", at_key=True)
    else:
        yield error(where, f"{agent} learns from {what} '{choice}', but {dotted(path)} is not declared")


@rule("agents-reward-declared", "4.3")
def rewards_declared(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Every agent's reward (and goal) resolves to a declared expression."""
    for agent in ctx.spec.agents:
        yield from _declared(ctx, agent, "rewards")
        yield from _declared(ctx, agent, "goals")


def unsupported_parts(model: Model) -> list[tuple[tuple[str, ...], str]]:
    """Parts of a model the learning runtime does not implement yet, with their model keys."""
    parts: list[tuple[tuple[str, ...], str]] = []
    if model.algorithm == "q_learning":
        parts.append((("algorithm",), f"algorithm '{model.algorithm}'"))
    if model.algorithm == "fuzzy_q":
        parts += _unsupported_fuzzy(model)
    if not model.learning.bootstrap_terminal:
        parts.append((("learning", "bootstrap_terminal"), "learning 'bootstrap_terminal: false'"))
    return parts


def _unsupported_fuzzy(model: Model) -> list[tuple[tuple[str, ...], str]]:
    """What the fuzzy Q-learner (docs/code-facts.md §5) does not do: it is greedy or ε-greedy per rule with
    first-index ties, keeps its own accumulating greedy traces, and learns independently."""
    parts: list[tuple[tuple[str, ...], str]] = []
    exploration, learning = model.exploration, model.learning
    if isinstance(exploration, Softmax):
        parts.append((("exploration", "kind"), "softmax exploration for a fuzzy_q agent (use greedy)"))
    elif exploration.ties != "first":
        parts.append((("exploration", "ties"), "random ties for a fuzzy_q agent (its rules take the first best)"))
    if learning.traces != "accumulating" or learning.trace_update != "single":
        key = "traces" if learning.traces != "accumulating" else "trace_update"
        parts.append((("learning", key), f"{key}: {getattr(learning, key)} for a fuzzy_q agent"))
    if model.coordination.kind != "none":
        parts.append((("coordination", "kind"), f"coordination '{model.coordination.kind}' with a fuzzy_q agent"))
    return parts


def simulator_indices(spec: Spec) -> tuple[str, ...]:
    """The per-episode indices the spec's simulator computes (none for other dynamics)."""
    dynamics = spec.dynamics
    return SIMULATORS[dynamics.name].indices if isinstance(dynamics, SimulatorDynamics) else ()


def unsupported_experiment(spec: Spec) -> list[str]:
    """What an experiment asks for that ``drlspec run`` cannot compute."""
    index = spec.experiment.performance
    if index.kind == "simulator" and index.name not in simulator_indices(spec):
        return [f"performance index 'simulator' named {index.name!r}"]
    return []


@rule("experiment-performance", "4.5")
def performance_index(ctx: ResolvedSpec) -> Iterator[Issue]:
    """``aggregate: global`` scores the global reward, which a learner must then learn from.

    ``simulator`` indices are those the simulator computes; ``success_rate`` needs a success test.
    """
    index = ctx.spec.experiment.performance
    if index.kind == "simulator" and index.name not in simulator_indices(ctx.spec):
        known = ", ".join(simulator_indices(ctx.spec)) or "none"
        yield error(
            ("experiment", "performance", "name"),
            f"a 'simulator' index is one the simulator computes per episode (here: {known}); "
            f"{index.name or '(no name)'!r} is not one of them",
        )
    if index.kind == "success_rate" and ctx.spec.problem.terminal.success is None:
        yield error(
            ("experiment", "performance", "kind"),
            "success_rate counts the episodes whose last state passes problem.terminal.success, which is not declared",
        )
    if index.kind == "return" and index.aggregate == "global":
        first = next(iter(ctx.spec.agents))
        if ctx.reward_of(first)[0] != ("rewards", "global"):
            yield error(
                ("experiment", "performance", "aggregate"),
                f"aggregate: global scores the return of rewards.global, which the runtime records as "
                f"the return of the first agent ({first}), but {first} learns from "
                f"{dotted(ctx.reward_of(first)[0])}: use mean_over_agents",
            )


@rule("runtime-unsupported", "4.5")
def runtime_unsupported(ctx: ResolvedSpec) -> Iterator[Issue]:
    """What the runtime cannot train yet is said where it is written (``drlspec run`` refuses it)."""
    for agent, model in ctx.models.items():
        for keys, what in unsupported_parts(model):
            yield warning(
                ctx.model_path(agent, *keys),
                f"{what} is not implemented by the learning runtime yet: the code is generated, but "
                "drlspec run refuses to train this scheme",
            )
