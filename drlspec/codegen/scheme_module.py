"""Render one compared scheme (a variant) as a module: its rewards and its learners' setup."""

from __future__ import annotations

import itertools
from dataclasses import dataclass

from drlspec.codegen.env_module import max_steps
from drlspec.codegen.env_plan import (
    Function,
    action_layout,
    imports_for,
    reward_function,
    variable_ranges,
    vector_layout,
)
from drlspec.codegen.learning_rules import fixed_first, ramp_settings, rule_functions, rule_names, run_settings
from drlspec.codegen.pycode import (
    array_literal,
    block_literal,
    call,
    import_block,
    import_line,
    literal,
    local,
    number,
)
from drlspec.codegen.templating import render
from drlspec.resolved import ResolvedSpec, names_in
from drlspec.spec.build import LoadedSpec
from drlspec.spec.common import Schedule
from drlspec.spec.learning import (
    CooperativeAdaptation,
    EpsilonGreedy,
    Greedy,
    Lenient,
    Model,
    RBFAxis,
    RBFFeatures,
)
from drlspec.transfer.codegen import transfer_parts
from drlspec.validate.meaning import simulator_indices, unsupported_experiment, unsupported_parts

SCHEDULE_KINDS = {
    "constant": "multiplicative",
    "multiplicative": "multiplicative",
    "exponential": "exp",
    "five_percent": "pct5",
}


@dataclass(frozen=True)
class Learner:
    """One learner's generated configuration, as Python source fragments."""

    agent: str
    config_class: str
    summary: str
    features: str
    state_idx: str
    action_values: str
    controls: str
    settings: list[str]


def _schedule(x0: float, schedule: Schedule) -> str:
    rate = 1.0 if schedule.kind == "constant" else schedule.rate
    return f"Schedule({number(x0)}, {literal(SCHEDULE_KINDS[schedule.kind])}, {number(rate)})"


def _axis(axis: int | RBFAxis, bounds: tuple[float, float], width: str | float) -> tuple[str, str]:
    """Centres and widths of one RBF variable, as numpy expressions."""
    if isinstance(axis, int):
        low, high = bounds
        sigma = 0.5 * (high - low) / (axis - 1) if width == "half_spacing" else float(width)
        return f"np.linspace({number(low)}, {number(high)}, {axis})", f"np.full({axis}, {number(sigma)})"
    sigmas = axis.widths if isinstance(axis.widths, list) else [axis.widths] * len(axis.centres)
    return (
        "np.array([" + ", ".join(number(c) for c in axis.centres) + "])",
        "np.array([" + ", ".join(number(w) for w in sigmas) + "])",
    )


def _features(model: Model, state: list[str], ctx: ResolvedSpec) -> str:
    ranges = variable_ranges(ctx.loaded)
    features = model.features
    if isinstance(features, RBFFeatures):
        axes = [features.cores[v] for v in state]
        if all(isinstance(axis, int) for axis in axes) and features.width == "half_spacing":
            lows = ", ".join(number(ranges[v][0]) for v in state)
            highs = ", ".join(number(ranges[v][1]) for v in state)
            counts = ", ".join(str(axis) for axis in axes)
            return f"RBFGrid.uniform([{lows}], [{highs}], [{counts}], width_ratio=0.5)"
        centres, widths = [], []
        for var, axis in zip(state, axes, strict=True):
            centre, width = _axis(axis, ranges[var], features.width)
            centres.append(centre)
            widths.append(width)

        def group(name: str, items: list[str]) -> str:
            return f"{' ' * 12}{name}=(\n" + "".join(f"{' ' * 16}{item},\n" for item in items) + f"{' ' * 12}),\n"

        return "RBFGrid(\n" + group("centres", centres) + group("widths", widths) + "        )"
    nodes = [f"np.linspace({number(ranges[v][0])}, {number(ranges[v][1])}, {features.cells[v]})" for v in state]
    return f"TabularGrid(({', '.join(nodes)}{',' if len(nodes) == 1 else ''}))"


def _action_rows(ctx: ResolvedSpec, agent: str) -> list[list[float]]:
    chosen = ctx.spec.agents[agent]
    dims = ctx.spec.actions.dimensions
    if chosen.actions == "product":
        return [list(row) for row in itertools.product(*(dims[d].discrete_values() for d in chosen.controls))]
    members = ctx.spec.actions.exclusive[chosen.actions]
    return [[values.get(d, 0.0) for d in chosen.controls] for values in members.values()]


def unsupported(model: Model) -> list[str]:
    """Parts of a model the learning runtime does not implement yet (training refuses them)."""
    return [what for _, what in unsupported_parts(model)]


def _lenient_softmax(model: Model, offset: float) -> list[str]:
    """``form: lenient``: the lenient temperatures drive the softmax (docs/fidelity.md, row 2).

    The validator refuses ``form: lenient`` without lenient coordination.
    """
    assert isinstance(model.coordination, Lenient)
    if isinstance(model.features, RBFFeatures):
        return ['form="lenient_rbf"', f"offset={number(offset)}", "scale=1.0"]
    return ['form="lenient_tabular"', f"offset={number(offset)}", f"scale={number(model.coordination.kappa)}"]


def _exploration(model: Model, first: int | None = None) -> str:
    """The learner's ``Exploration``; ``first``: its fixed first action index (``first_action``)."""
    exploration = model.exploration
    if isinstance(exploration, Greedy):
        args = ['"egreedy"', "Schedule(0.0)", f"ties={literal(exploration.ties)}"]
    elif isinstance(exploration, EpsilonGreedy):
        schedule = _schedule(exploration.epsilon, exploration.decay)
        args = ['"egreedy"', schedule, f"ties={literal(exploration.ties)}"]
    else:
        args = ['"softmax"', _schedule(exploration.temperature, exploration.decay)]
        if exploration.form == "lenient":
            args += _lenient_softmax(model, exploration.offset)
        else:
            form = "maxabs" if exploration.form == "max_normalized" else "plain"
            args += [f"form={literal(form)}", f"offset={number(exploration.offset)}"]
        if exploration.first_action_epsilon is not None:
            args.append(f"first_action={_schedule(1.0, exploration.first_action_epsilon)}")
    if first is not None:
        args.append(f"fixed_first={first}")
    return call("exploration=Exploration", args, 8)


def _settings(model: Model, rows: list[list[float]], controls: list[str]) -> list[str]:
    """The learning parameters of one learner's config (SARSA family or fuzzy Q-learning) with action table ``rows``."""
    first = fixed_first(model, controls, rows)
    learning = model.learning
    lam = 0.0 if model.algorithm == "sarsa" else learning.lambda_
    common = [f"alpha={number(learning.alpha)}", f"gamma={number(learning.gamma)}", f"lam={number(lam)}"]
    if model.algorithm == "fuzzy_q":
        return [*common, _exploration(model, first), f"q_init={number(learning.q_init)}"]
    one_step = model.algorithm == "sarsa" or learning.traces == "none" or learning.lambda_ == 0
    return [
        *common,
        _exploration(model, first),
        f"trace={literal('none' if one_step else learning.traces)}",
        f"trace_update={literal(learning.trace_update)}",
        f"q_init={number(learning.q_init)}",
        *ramp_settings(model, len(rows)),
    ]


def _learner(ctx: ResolvedSpec, agent: str) -> Learner:
    model = ctx.models[agent]
    state = ctx.state_of(agent)
    layout, actions = vector_layout(ctx.loaded), action_layout(ctx.loaded)
    rows = _action_rows(ctx, agent)
    return Learner(
        agent=agent,
        config_class="FuzzyQConfig" if model.algorithm == "fuzzy_q" else "LearnerConfig",
        summary=f"{agent}: controls {', '.join(ctx.spec.agents[agent].controls)}; observes {', '.join(state)}",
        features=_features(model, state, ctx),
        state_idx="np.array([" + ", ".join(str(layout.index(v)) for v in state) + "])",
        action_values=array_literal(rows, 8),
        controls="np.array([" + ", ".join(str(actions.index(d)) for d in ctx.spec.agents[agent].controls) + "])",
        settings=_settings(model, rows, list(ctx.spec.agents[agent].controls)),
    )


def _cutoff(ctx: ResolvedSpec) -> str:
    """The RBF truncation radius (the learners share one; the smallest declared wins)."""
    cutoffs = [m.features.cutoff for m in ctx.models.values() if isinstance(m.features, RBFFeatures)]
    return number(min(cutoffs, default=4.0))


def _coordination(ctx: ResolvedSpec) -> str:
    """The run-level coordination (the validator's ``model-run-level`` rule makes all agents agree)."""
    coordination = next(iter(ctx.models.values())).coordination
    if isinstance(coordination, CooperativeAdaptation):
        parts = [
            f"kind={literal(coordination.kind)}",
            f"ca_temperature={number(coordination.temperature)}",
            f"ca_offset={number(coordination.offset)}",
            f"ca_bias={coordination.bias}",
            f"ca_lag={coordination.lag}",
            f"ca_prob={literal(coordination.probability_of)}",
        ]
        if coordination.initial != 1.0:
            parts.append(f"ca_start={number(coordination.initial)}")
        if coordination.clip:
            parts += [
                f"ca_clip_lo={number(coordination.clip[0])}",
                f"ca_clip_hi={number(coordination.clip[1])}",
            ]
    elif isinstance(coordination, Lenient):
        rbf = isinstance(next(iter(ctx.models.values())).features, RBFFeatures)
        parts = [
            'kind="lenient"',
            f"lenient_k={number(coordination.kappa)}",
            f"lenient_beta={number(coordination.beta)}",
            f"lenient_test={literal(coordination.test or ('pre_decay' if rbf else 'post_decay'))}",
        ]
        if not coordination.trace_on_reject:
            parts.append("lenient_trace_on_reject=False")
        if coordination.accept_all_negative:
            parts.append("lenient_accept_all_negative=True")
    else:
        parts = ['kind="ind"']
    return "Coordination(\n        " + ",\n        ".join(parts) + ",\n    )"


def _rewards(ctx: ResolvedSpec) -> Function:
    texts = [ctx.reward_of(agent)[1] or "0" for agent in ctx.spec.agents]
    return reward_function("rewards", texts, "One reward per learner, in the order of AGENTS.", ctx.loaded)


def _experiment(loaded: LoadedSpec) -> dict[str, object]:
    """The experiment as plain data; an unnamed performance index is named after its kind."""
    data = loaded.spec.experiment.model_dump(mode="json")
    data["performance"]["name"] = data["performance"]["name"] or data["performance"]["kind"]
    return data


def render_scheme(loaded: LoadedSpec, env_module: str, source: str) -> str:
    """The source of one scheme module for the variant ``loaded`` represents."""
    ctx = ResolvedSpec(loaded)
    info = loaded.variant_info
    rewards = _rewards(ctx)
    used = set().union(*(names_in(ctx.reward_of(a)[1]) for a in ctx.spec.agents)) | rule_names(ctx)
    experiment = loaded.spec.experiment
    learners = [_learner(ctx, agent) for agent in ctx.spec.agents]
    classes = {learner.config_class for learner in learners}
    rules = rule_functions(ctx)
    transfer = transfer_parts(ctx)
    uses_math, helpers = imports_for([rewards, *rules, *([transfer.function] if transfer.function else [])])
    indices = simulator_indices(loaded.spec)
    return render(
        "scheme.py.j2",
        label=loaded.variant or loaded.spec.problem.name,
        description=info.description if info else "",
        scheme=info.scheme if info else "decentralized",
        source=source,
        env_module=env_module,
        indices=indices,
        agents=list(ctx.spec.agents),
        rewards=rewards,
        rule_functions=rules,
        run_rules=run_settings(ctx),
        source_fn=transfer.function,
        transfer=transfer.config,
        action_source=transfer.action_source,
        imports=import_block(
            ["math"] if uses_math else [],
            {
                "numpy as np": [],
                **({"drlspec.expr.runtime_helpers": helpers} if helpers else {}),
                "numba": ["njit"],
                "drlspec.runtime.config": [
                    "Coordination",
                    "Exploration",
                    *(["LearnerConfig"] if "LearnerConfig" in classes else []),
                    "RunConfig",
                    "Schedule",
                ],
                **({"drlspec.runtime.learners.fuzzy_q": ["FuzzyQConfig"]} if "FuzzyQConfig" in classes else {}),
                **transfer.imports,
                "drlspec.runtime.features": sorted(
                    {"RBFGrid" if "RBFGrid" in x.features else "TabularGrid" for x in learners}
                ),
            },
            [
                import_line(
                    f".{env_module}",
                    [
                        "N_ACTION_DIMS",
                        "N_STATE",
                        *(["N_TERMS", "episode_indices"] if indices else []),
                        "failure",
                        "reset",
                        "step",
                        "success",
                        *(["tally"] if indices else []),
                        *(local(p) for p in loaded.spec.parameters if p in used),
                    ],
                )
            ],
        ),
        learners=learners,
        coordination=_coordination(ctx),
        max_steps=max_steps(loaded),
        run_step_budget=experiment.run_step_budget,
        sync=any(m.exploration.synchronized for m in ctx.models.values()),
        cutoff=_cutoff(ctx),
        experiment=block_literal(_experiment(loaded)),
        reference=info.reference.value if info else None,
        unsupported=sorted(
            {item for agent in ctx.spec.agents for item in unsupported(ctx.models[agent])}
            | set(unsupported_experiment(loaded.spec))
        ),
    )
