"""The transfer part of a generated scheme module: the source as njit code and its run settings."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from drlspec.codegen.casadi_python import function_to_python
from drlspec.codegen.env_plan import Function, vector_layout
from drlspec.codegen.pycode import call, doc, literal, number
from drlspec.resolved import ResolvedSpec
from drlspec.spec.common import Schedule
from drlspec.spec.transfer import PolicySource, Transfer
from drlspec.transfer.source import SourcePlan, action_limits, build_source, file_digest, transfer_of

SCHEDULE_KINDS = {"constant": "multiplicative", "multiplicative": "multiplicative", "exponential": "exp"}


@dataclass(frozen=True)
class TransferCode:
    """What a scheme module gets for its transfer: the source function, the run settings, imports."""

    function: Function | None = None
    config: str | None = None
    action_source: str = "own_policy"
    imports: dict[str, list[str]] = field(default_factory=dict)


def _schedule(x0: float, schedule: Schedule) -> str:
    rate = 1.0 if schedule.kind == "constant" else schedule.rate
    kind = SCHEDULE_KINDS.get(schedule.kind, "pct5")
    return f"Schedule({number(x0)}, {literal(kind)}, {number(rate)})"


def source_function(ctx: ResolvedSpec, plan: SourcePlan) -> Function:
    """``source(s, v)``: the casadi function's instructions, reading ``s`` and writing ``v``."""
    layout = vector_layout(ctx.loaded)
    reads = [f"s[{layout.index(name)}]" for name in plan.inputs]
    writes = [f"v[{j}]" for j in range(len(plan.dimensions))]
    shown = "\n".join(f"    {dim} = {plan.formulas[dim]}" for dim in plan.dimensions if dim in plan.formulas)
    transfer = transfer_of(ctx)
    clip = "input and action" if transfer is not None and transfer.clip_inputs else "action"
    text = (
        "The source of knowledge (spec: agents' model.transfer.source): the joint action at ``s``.\n\n"
        f"{doc(shown)}\n\n    clipped to the {clip} ranges; built as a casadi Function, written out instruction by "
        "instruction.\n    "
    )
    fn = Function("source", "s, v", text)
    fn.body += function_to_python(plan.function, [reads], [writes])
    return fn


def transfer_config(transfer: Transfer, source: str, limits: tuple[tuple[float, ...], tuple[float, ...]]) -> str:
    """The ``TransferConfig(...)`` expression of the scheme's run."""
    low, high = limits
    args = [
        literal(transfer.kind),
        source,
        f"low=np.array([{', '.join(number(v) for v in low)}])",
        f"high=np.array([{', '.join(number(v) for v in high)}])",
        f"schedule={_schedule(transfer.probability, transfer.decay)}",
        f"noise={literal(transfer.noise)}",
        f"noise_scale={number(transfer.noise_scale)}",
        f"synchronized={transfer.synchronized}",
    ]
    index = transfer.index_noise
    if transfer.space == "index" and index is not None:
        args += [
            'space="index"',
            f"index_steps=({number(index.source)}, {number(index.target)})",
            f"epsilon={_schedule(index.epsilon, index.epsilon_decay)}",
            f"index_ties={literal(index.ties)}",
        ]
    return call("TransferConfig", args, 4)


def action_source(transfer: Transfer) -> str:
    """The runtime's action source of ``transfer``: ``cosh``, ``neash`` or ``neash_index`` (index space)."""
    return "neash_index" if transfer.kind == "neash" and transfer.space == "index" else transfer.kind


def _saved_policy(source: PolicySource, n_action_dims: int) -> str:
    """``SavedPolicySource(path, digest, n)``: the file's digest pins the policy the code was generated for."""
    digest = file_digest(Path(source.path))
    return f"SavedPolicySource({literal(source.path)}, {literal(digest)}, {n_action_dims})"


def transfer_parts(ctx: ResolvedSpec) -> TransferCode:
    """The transfer code of a scheme (empty without transfer)."""
    transfer = transfer_of(ctx)
    if transfer is None:
        return TransferCode()
    imports = {"drlspec.runtime.transfer": ["TransferConfig"]}
    if isinstance(transfer.source, PolicySource):
        saved = _saved_policy(transfer.source, len(ctx.spec.actions.dimensions))
        imports["drlspec.transfer.policy"] = ["SavedPolicySource"]
        config = transfer_config(transfer, saved, action_limits(ctx))
        return TransferCode(None, config, action_source(transfer), imports)
    plan = build_source(ctx)
    assert plan is not None
    config = transfer_config(transfer, "source", (plan.low, plan.high))
    return TransferCode(source_function(ctx, plan), config, action_source(transfer), imports)
