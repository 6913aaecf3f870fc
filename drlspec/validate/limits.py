"""Size limits: what a spec asks for is estimated, and refused with the estimate, before it is built.

A spec from a stranger can ask for 10¹² action values, a table of billions of cells or 10¹⁰⁰
runs; each of those is a few characters of YAML. These rules compute the sizes with integer
arithmetic only (nothing is allocated) and refuse what would exhaust memory or run for years.
The memory limit can be raised for one ``drlspec run`` (``--max-memory``) through
:func:`memory_limit`.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar

from drlspec.expr import parse
from drlspec.expr.constants import constant_problem
from drlspec.resolved import ResolvedSpec
from drlspec.spec.models import Spec
from drlspec.validate.core import Issue, error, rule
from drlspec.validate.names import all_expressions
from drlspec.validate.resources import action_count, feature_count

MAX_VARIANTS = 100
"""Variants one spec may declare (each is validated, generated and trained on its own)."""
MAX_RUNS = 10_000
"""Independent runs of one scheme."""
MAX_EPISODE_STEPS = 10**9
"""Steps of one episode (``max_steps``, or ``max_time / time_step``)."""
MAX_INTEGER = 2**53
"""Counts the generated code holds in 64-bit integers and float64 (exact up to 2⁵³)."""
MAX_STEPS_OF_WORK = 10**12
"""Environment steps of one scheme over all its runs: beyond this a training takes years."""
DEFAULT_MAX_MEMORY = 2 * 2**30
"""Bytes one training run may need (learner arrays and recorded results)."""
BYTES_PER_CELL = 24
"""Weights, eligibility traces and their scale: three float64 per memory cell."""
BYTES_PER_FEATURE = 17
"""Feature index, value and activity flag."""

_MEMORY_LIMIT: ContextVar[int] = ContextVar("memory_limit", default=DEFAULT_MAX_MEMORY)


def current_memory_limit() -> int:
    """The memory limit in bytes that the rules apply now."""
    return _MEMORY_LIMIT.get()


@contextmanager
def memory_limit(limit: int | None) -> Iterator[None]:
    """Apply ``limit`` bytes (``None``: the default) to the checks made inside the ``with``."""
    token = _MEMORY_LIMIT.set(limit if limit is not None else DEFAULT_MAX_MEMORY)
    try:
        yield
    finally:
        _MEMORY_LIMIT.reset(token)


def human_bytes(count: int | float) -> str:
    """``3.2 GiB``: a byte count for a message."""
    value = float(count)
    for unit in ("B", "KiB", "MiB", "GiB", "TiB", "PiB"):
        if value < 1024 or unit == "PiB":
            return f"{value:,.1f} {unit}" if unit != "B" else f"{int(value)} B"
        value /= 1024
    return f"{value:.3g} PiB"


def run_memory(ctx: ResolvedSpec, episodes: int) -> int | None:
    """Estimated bytes of one run: every learner's arrays plus the recorded returns and steps."""
    total = 0
    for agent in ctx.spec.agents:
        features = feature_count(ctx.models[agent], ctx.state_of(agent))
        if features is None:
            return None
        total += features * (BYTES_PER_FEATURE + BYTES_PER_CELL * action_count(ctx.spec, agent))
    results = episodes * (len(ctx.spec.agents) + 1) * 8 * 2
    return total + results


def episode_steps(spec: Spec) -> int:
    """The episode step limit the generated code uses (0: none)."""
    problem = spec.problem
    if problem.max_steps:
        return problem.max_steps
    return round(problem.max_time / problem.time_step) if problem.max_time else 0


@rule("limits-memory", "4.5")
def memory(ctx: ResolvedSpec) -> Iterator[Issue]:
    """A run's learners and results must fit the memory limit (an estimate, made before allocating)."""
    estimate = run_memory(ctx, ctx.spec.experiment.episodes)
    limit = current_memory_limit()
    if estimate is not None and estimate > limit:
        yield error(
            ("agents",),
            f"one run would need about {human_bytes(estimate)} of memory (learner tables and results), "
            f"more than the limit of {human_bytes(limit)}; use fewer cells, cores or episodes "
            "(or raise the limit with `drlspec run --max-memory`)",
        )


@rule("limits-work", "4.5")
def work(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Runs and episodes stay within what can be trained (at most the step limit per episode)."""
    experiment = ctx.spec.experiment
    if experiment.runs > MAX_RUNS:
        yield error(("experiment", "runs"), f"{experiment.runs:,} runs is more than the limit of {MAX_RUNS:,}")
    steps = episode_steps(ctx.spec)
    yield from _integer_sizes(ctx, steps)
    if 0 < steps <= MAX_EPISODE_STEPS:
        total = min(experiment.runs, MAX_RUNS) * experiment.episodes * steps
        if total > MAX_STEPS_OF_WORK:
            yield error(
                ("experiment", "episodes"),
                f"up to {total:.3g} environment steps per scheme ({experiment.runs:,} runs × "
                f"{experiment.episodes:,} episodes × {steps:,} steps), more than the limit of "
                f"{MAX_STEPS_OF_WORK:.0e}",
            )


def _integer_sizes(ctx: ResolvedSpec, steps: int) -> Iterator[Issue]:
    """Counts that become fixed-width integers in generated code stay far from overflowing."""
    problem, experiment = ctx.spec.problem, ctx.spec.experiment
    if steps > MAX_EPISODE_STEPS:
        where = ("problem", "max_steps") if problem.max_steps else ("problem", "max_time")
        yield error(where, f"{steps:.3g} steps per episode is more than the limit of {MAX_EPISODE_STEPS:.0e}")
    for name in ("run_step_budget", "seed", "episodes"):
        value = getattr(experiment, name)
        if value > MAX_INTEGER:
            yield error(("experiment", name), f"{value:.3g} is more than the limit of 2**53")


@rule("expressions-finite", "names")
def finite_constants(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Constant parts of expressions have finite values (``10 ** 10 ** 10`` would make a reward infinite)."""
    for path, text in all_expressions(ctx):
        problem = constant_problem(parse(text))
        if problem:
            yield error(path, f"{problem}: {text}" if len(text) <= 60 else problem)


@rule("limits-variants", "variants")
def variant_count(ctx: ResolvedSpec) -> Iterator[Issue]:
    """A spec declares at most :data:`MAX_VARIANTS` variants."""
    count = len(ctx.spec.variants)
    if count > MAX_VARIANTS:
        yield error(("variants",), f"{count:,} variants is more than the limit of {MAX_VARIANTS}")


def check_request(runs: int, episodes: int, steps: int, agents: int) -> str | None:
    """Why a run request (after command-line overrides) is too large, or ``None``."""
    if runs > MAX_RUNS:
        return f"--runs {runs:,} is more than the limit of {MAX_RUNS:,}"
    results = episodes * (agents + 1) * 8 * 2
    if results > current_memory_limit():
        return (
            f"--episodes {episodes:,} would record about {human_bytes(results)} per run, more than the "
            f"limit of {human_bytes(current_memory_limit())} (--max-memory)"
        )
    if steps and runs * episodes * steps > MAX_STEPS_OF_WORK:
        return f"up to {runs * episodes * steps:.3g} environment steps, more than the limit of {MAX_STEPS_OF_WORK:.0e}"
    return None
