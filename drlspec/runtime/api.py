"""Python API: run one run (:func:`run_one`) or many in parallel (:func:`run_many`)."""

from __future__ import annotations

import importlib
import math
from concurrent.futures import Executor, ProcessPoolExecutor
from dataclasses import dataclass
from types import ModuleType
from typing import Any

import numpy as np
from numba import types

from .config import RunConfig
from .kernel import ENV_SIGS, run_kernel
from .packing import pack

_ENV_FUNCS = ("reset", "step", "rewards", "success", "failure")
_i2 = types.int64[:, ::1]
_f2 = types.float64[:, ::1]
_i1 = types.int64[::1]
_f1 = types.float64[::1]
_KERNEL_SIG = (
    *(types.FunctionType(ENV_SIGS[n]) for n in _ENV_FUNCS),
    types.int64,
    types.int64,
    _i2,
    _i2,
    _f1,
    _f1,
    _i2,
    _f2,
    _f1,
    _i1,
    _i1,
    _f1,
    types.NumPyRandomGeneratorType("gen"),
    _f2,
    _i1,
)
_state = {"kernel_ready": False}


@dataclass(frozen=True, eq=False)
class RunResult:
    """Per-episode results of one run."""

    returns: np.ndarray
    """float64[E, n_agents]: return of every agent in every episode."""
    steps: np.ndarray
    """int64[E]: steps per episode."""

    @property
    def performance(self) -> np.ndarray:
        """float64[E]: mean over agents of the per-agent return (3DMC index, facts §3.6)."""
        return self.returns.mean(axis=1)


def final_window(n_episodes: int, last_pct: float = 10.0) -> slice:
    """Episodes of the MATLAB "last X %" convention (facts §0): ceil(frac·N) … N, 1-based."""
    start = math.ceil(round((1.0 - last_pct / 100.0) * n_episodes, 9))
    return slice(start - 1, n_episodes)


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


def _env_functions(env: ModuleType) -> list:
    funcs = []
    for name in _ENV_FUNCS:
        f = getattr(env, name)
        f.compile(ENV_SIGS[name].args)
        funcs.append(f)
    return funcs


def run_one(
    env_module: ModuleType, learners_config: RunConfig, episodes: int, seed_seq: np.random.SeedSequence
) -> RunResult:
    """Run ``episodes`` episodes of one run; same seed ⇒ bit-identical results.

    ``env_module`` provides N_STATE, N_AGENTS and the njit functions reset/step/rewards/
    success/failure; N_AGENTS must equal the number of learners (one reward each).
    """
    cfg = learners_config
    if int(env_module.N_AGENTS) != cfg.n_learners:
        raise ValueError(f"env has {env_module.N_AGENTS} reward slots, config {cfg.n_learners} learners")
    p = pack(cfg)
    n_adims = int(getattr(env_module, "N_ACTION_DIMS", p.n_action_dims))
    _ensure_kernel()
    funcs = _env_functions(env_module)
    rng = np.random.Generator(np.random.PCG64(seed_seq))
    out_ret = np.zeros((episodes, cfg.n_learners))
    out_steps = np.zeros(episodes, np.int64)
    kernel: Any = run_kernel
    kernel(
        *funcs,
        int(env_module.N_STATE),
        n_adims,
        p.gi,
        p.di,
        p.cent,
        p.inv_width,
        p.li,
        p.lf,
        p.atab,
        p.ctrl,
        p.ip,
        p.fp,
        rng,
        out_ret,
        out_steps,
    )
    return RunResult(out_ret, out_steps)


def _worker(args: tuple[str, RunConfig, int, np.random.SeedSequence]) -> RunResult:
    name, cfg, episodes, seq = args
    return run_one(importlib.import_module(name), cfg, episodes, seq)


def run_many(
    env_module: ModuleType | str,
    cfg: RunConfig,
    episodes: int,
    n_runs: int,
    seed: int | np.random.SeedSequence = 0,
    processes: int = 1,
    executor: Executor | None = None,
) -> list[RunResult]:
    """``n_runs`` independent runs with seeds ``SeedSequence(seed).spawn(n_runs)``.

    Runs go to ``executor`` if given (reuse one pool across schemes to pay process start-up
    and env compilation once), else to a fresh pool of ``processes`` workers, else inline.
    The env module is passed by name, so it must be importable in the workers.
    """
    name = env_module if isinstance(env_module, str) else env_module.__name__
    root = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
    jobs = [(name, cfg, episodes, s) for s in root.spawn(n_runs)]
    if executor is not None:
        return list(executor.map(_worker, jobs))
    if processes <= 1:
        return [_worker(j) for j in jobs]
    warm_up(name)
    with ProcessPoolExecutor(max_workers=processes) as pool:
        return list(pool.map(_worker, jobs))
