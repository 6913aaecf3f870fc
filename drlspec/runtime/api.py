"""Python API: run one run (:func:`run_one`) or several (:func:`run_many`).

:func:`run_one` dispatches: the compiled kernel when every piece of the run has a compiled
form (:func:`has_compiled_form`), the plain-Python reference loop (:mod:`.reference`)
otherwise.  Both give the same results for the same seed where both apply.
"""

from __future__ import annotations

import importlib
from concurrent.futures import ProcessPoolExecutor
from types import ModuleType
from typing import Any

import numpy as np
from numba import types

from .codes import COORD, G_NFEAT, L_GROUP, L_NACT, L_WOFF
from .config import RunConfig
from .episode_rules import GATE_SIG, UNLESS_SIG, world_abort_unless, world_gate
from .kernel import ENV_SIGS, run_kernel
from .kernel_transfer import SOURCE_SIG, TRANSFER_TYPE, XFER, no_source, pack_transfer
from .packing import FeatureGroups, Learners, Packed, Params, pack, sarsa_learners
from .protocols import World
from .reference import run_reference
from .registry import COORDINATIONS
from .results import RunResult, final_window, run_seed
from .tally import world_tally, world_terms

__all__ = ["RunResult", "final_window", "has_compiled_form", "run_many", "run_one", "warm_up"]

_ENV_FUNCS = ("reset", "step", "rewards", "success", "failure")
"""The world functions a compiled run needs; ``tally`` is optional (:func:`world_tally`)."""
_i2 = types.int64[:, ::1]
_f2 = types.float64[:, ::1]
_i1 = types.int64[::1]
_f1 = types.float64[::1]
_KERNEL_SIG = (
    *(types.FunctionType(ENV_SIGS[n]) for n in (*_ENV_FUNCS, "tally")),
    types.FunctionType(SOURCE_SIG),
    types.int64,
    types.int64,
    types.NamedTuple((_i2, _i2, _f1, _f1), FeatureGroups),
    types.NamedTuple((_i2, _f2, _f1, _i1), Learners),
    types.NamedTuple((_i1, _f1), Params),
    TRANSFER_TYPE,
    types.NumPyRandomGeneratorType("gen"),
    _f2,
    _i1,
    _i1,
    _f2,
    types.FunctionType(GATE_SIG),
    types.FunctionType(UNLESS_SIG),
)
_state = {"kernel_ready": False}


def warm_up(*env_modules: ModuleType | str) -> None:
    """Compile (or load from the on-disk cache) the kernel and the given envs' functions.

    Called automatically; call it before forking worker pools so workers inherit the code.
    """
    _ensure_kernel()
    for env in env_modules:
        _env_functions(importlib.import_module(env) if isinstance(env, str) else env)


def _ensure_kernel() -> None:
    """Compile (or load from cache) the env-independent kernel once per process."""
    if not _state["kernel_ready"]:
        run_kernel.compile(_KERNEL_SIG)
        run_kernel.disable_compile()
        _state["kernel_ready"] = True


def _env_functions(env: Any) -> list:
    funcs = []
    for name in (*_ENV_FUNCS, "tally"):
        f = world_tally(env) if name == "tally" else getattr(env, name)
        f.compile(ENV_SIGS[name].args)
        funcs.append(f)
    return funcs


def _is_compiled(function: object) -> bool:
    """A numba dispatcher (``@njit``), which the kernel can take as a first-class function."""
    return callable(getattr(function, "compile", None)) and hasattr(function, "py_func")


def has_compiled_form(world: World, run: RunConfig) -> bool:
    """True if the kernel can run this: numba world, SARSA learners, built-in pieces (a compiled transfer source)."""
    kind = run.coordination.kind
    built_in_coordination = kind in COORD and COORDINATIONS.get(kind).__module__.startswith(__package__)
    source_compiled = run.action_source == "own_policy" or (
        run.action_source in XFER and run.transfer is not None and _is_compiled(run.transfer.source)
    )
    return (
        all(_is_compiled(getattr(world, name, None)) for name in _ENV_FUNCS)
        and bool(sarsa_learners(run))
        and built_in_coordination
        and source_compiled
        and _is_compiled(world_gate(world))
        and _is_compiled(world_abort_unless(world))
    )


def _source_function(run: RunConfig) -> Any:
    """The run's source of knowledge compiled to :data:`SOURCE_SIG` (a no-op without transfer)."""
    source: Any = no_source if run.action_source == "own_policy" or run.transfer is None else run.transfer.source
    source.compile(SOURCE_SIG.args)
    return source


def run_one(world: World, run: RunConfig, episodes: int, seed_seq: np.random.SeedSequence) -> RunResult:
    """Run ``episodes`` episodes of one run; same seed ⇒ bit-identical results.

    ``world`` provides N_STATE, N_AGENTS (= number of learners, one reward each) and the
    functions reset/step/rewards/success/failure (:class:`.protocols.World`).  The compiled
    kernel runs it when :func:`has_compiled_form`, else the reference loop.
    """
    if int(world.N_AGENTS) != run.n_learners:
        raise ValueError(f"env has {world.N_AGENTS} reward slots, config {run.n_learners} learners")
    if not has_compiled_form(world, run):
        return run_reference(world, run, episodes, seed_seq)
    return _run_compiled(world, run, episodes, seed_seq)


def _run_compiled(world: World, run: RunConfig, episodes: int, seed_seq: np.random.SeedSequence) -> RunResult:
    p = pack(run)
    n_adims = int(getattr(world, "N_ACTION_DIMS", p.n_action_dims))
    _ensure_kernel()
    funcs = _env_functions(world)
    rng = np.random.Generator(np.random.PCG64(seed_seq))
    out_ret = np.zeros((episodes, run.n_learners))
    out_steps = np.zeros(episodes, np.int64)
    out_end = np.zeros(episodes, np.int64)
    out_rec = np.zeros((episodes, world_terms(world)))
    kernel: Any = run_kernel
    source, xf = _source_function(run), pack_transfer(run, n_adims)
    flat = kernel(
        *funcs,
        source,
        int(world.N_STATE),
        n_adims,
        p.features,
        p.learners,
        p.params,
        xf,
        rng,
        out_ret,
        out_steps,
        out_end,
        out_rec,
        *_rule_functions(world),
    )
    return RunResult(out_ret, out_steps, out_end, out_rec, learner_weights(flat, p))


def _rule_functions(world: World) -> tuple[Any, Any]:
    """The world's update gate and early-abort test (defaults when it has none), compiled for the kernel."""
    gate, unless = world_gate(world), world_abort_unless(world)
    gate.compile(GATE_SIG.args)
    unless.compile(UNLESS_SIG.args)
    return gate, unless


def learner_weights(flat: np.ndarray, packed: Packed) -> tuple[np.ndarray, ...]:
    """Each learner's float64[n_features, n_actions] block of the kernel's flat weight array."""
    blocks = []
    for ints in packed.learners.ints:
        n_features = int(packed.features.groups[ints[L_GROUP], G_NFEAT])
        start, n_actions = int(ints[L_WOFF]), int(ints[L_NACT])
        blocks.append(flat[start : start + n_features * n_actions].reshape(n_features, n_actions).copy())
    return tuple(blocks)


def _worker(args: tuple[str, RunConfig, int, np.random.SeedSequence]) -> RunResult:
    name, cfg, episodes, seq = args
    return run_one(importlib.import_module(name), cfg, episodes, seq)


def run_many(
    world: ModuleType | str,
    run: RunConfig,
    episodes: int,
    n_runs: int,
    *,
    seed: int = 0,
    label: str = "",
    processes: int = 1,
) -> list[RunResult]:
    """Runs 0 … ``n_runs`` − 1 of scheme ``label``, seeded as ``drlspec run`` seeds them.

    Run i gets :func:`.results.run_seed` (seed, label, i), so run i of ``drlspec run`` with
    the same seed and label is the same run.  With ``processes`` > 1 the world is passed to
    the workers by module name, so it must be importable there.
    """
    name = world if isinstance(world, str) else world.__name__
    jobs = [(name, run, episodes, run_seed(seed, label, i)) for i in range(n_runs)]
    if processes <= 1:
        return [_worker(j) for j in jobs]
    warm_up(name)
    with ProcessPoolExecutor(max_workers=processes) as pool:
        return list(pool.map(_worker, jobs))
