"""Generated pieces of a scheme's within-episode learning rules (spec: :mod:`drlspec.spec.learning_rules`).

* ``model.learning.update_gate`` → an njit ``update_gate(s, a, s_next)`` in the scheme module;
* ``experiment.early_abort`` → an njit ``abort_unless(s)`` and the ``RunConfig`` settings;
* ``model.learning.alpha_ramp`` → each learner's ``ramp_start``/``ramp_keep``;
* ``model.exploration.first_action`` → each learner's ``fixed_first`` action index.

The runtime reads the two functions by name (:mod:`drlspec.runtime.episode_rules`).
"""

from __future__ import annotations

from drlspec.codegen.env_plan import Function, vector_layout
from drlspec.codegen.pycode import expression, number
from drlspec.resolved import ResolvedSpec, names_in
from drlspec.spec.learning import EpsilonGreedy, Model

FIRST_ACTION_TOLERANCE = 1e-9
"""How close a declared first action must be to one of the agent's action values."""


def _gate(ctx: ResolvedSpec) -> Function | None:
    """``update_gate(s, a, s_next)``: the run-level gate (the validator's ``model-run-level`` makes agents agree)."""
    gate = next(iter(ctx.models.values())).learning.update_gate
    if gate is None:
        return None
    doc = "Whether the step updates the learners (spec: model.learning.update_gate)."
    fn = Function("update_gate", "s, a, s_next", doc, returns="bool")
    fn.body += vector_layout(ctx.loaded).unpack("s_next", names_in(gate.when))
    terminal = " or success(s_next) or failure(s_next)" if gate.on_terminal else ""
    fn.body.append(f"return ({expression(gate.when)}){terminal}")
    return fn


def _abort(ctx: ResolvedSpec) -> Function | None:
    """``abort_unless(s)``: the early-abort rule's test of an episode's last state."""
    rule = ctx.spec.experiment.early_abort
    if rule is None:
        return None
    doc = "An episode ending here keeps the early-abort rule off (spec: experiment.early_abort.unless)."
    fn = Function("abort_unless", "s", doc, returns="bool")
    fn.body += vector_layout(ctx.loaded).unpack("s", names_in(rule.unless))
    fn.body.append(f"return {expression(rule.unless)}")
    return fn


def rule_functions(ctx: ResolvedSpec) -> list[Function]:
    """The scheme's gate and early-abort functions, those the spec declares."""
    return [fn for fn in (_gate(ctx), _abort(ctx)) if fn is not None]


def rule_names(ctx: ResolvedSpec) -> set[str]:
    """Names the rule expressions read (the parameters among them are imported from the env module)."""
    gate, abort = next(iter(ctx.models.values())).learning.update_gate, ctx.spec.experiment.early_abort
    texts = ([gate.when] if gate else []) + ([abort.unless] if abort else [])
    return set().union(*(names_in(text) for text in texts))


def run_settings(ctx: ResolvedSpec) -> list[str]:
    """``RunConfig`` arguments of the early-abort rule."""
    rule = ctx.spec.experiment.early_abort
    if rule is None:
        return []
    return [f"early_abort_after={number(rule.after)}", f"early_abort_steps={rule.steps}"]


def ramp_settings(model: Model, n_actions: int) -> list[str]:
    """A learner's ``ramp_start``/``ramp_keep`` (none without a ramp)."""
    ramp = model.learning.alpha_ramp
    if ramp is None:
        return []
    start = 1.0 / n_actions if ramp.start == "one_over_actions" else ramp.start
    return [f"ramp_start={number(start)}", f"ramp_keep={number(ramp.keep)}"]


def fixed_first(model: Model, controls: list[str], rows: list[list[float]]) -> int | None:
    """Index of the row of ``rows`` holding the declared first action of ``controls`` (validated to exist)."""
    exploration = model.exploration
    if not isinstance(exploration, EpsilonGreedy) or exploration.first_action is None:
        return None
    wanted = [exploration.first_action[d] for d in controls]
    return first_action_row(wanted, rows)


def first_action_row(wanted: list[float], rows: list[list[float]]) -> int | None:
    """The row equal to ``wanted`` (within :data:`FIRST_ACTION_TOLERANCE`), ``None`` if there is none."""
    for index, row in enumerate(rows):
        if all(abs(v - w) <= FIRST_ACTION_TOLERANCE for v, w in zip(row, wanted, strict=True)):
            return index
    return None
