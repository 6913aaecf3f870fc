"""Run the independent runs of one or more schemes in parallel local processes.

Every run gets its own ``SeedSequence`` derived from (experiment seed, scheme label, run
index) only (:func:`drlspec.runtime.run_seed`, the one seeding convention), so results
are bit-identical whatever the number of jobs, and a run that has finished is never redone:
re-running the same command resumes.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import importlib
import os
import signal
import sys
import threading
import time
from collections.abc import Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path
from typing import Any

from drlspec.experiments.policies import policy_arrays, policy_file, save_policy
from drlspec.experiments.progress import Progress
from drlspec.experiments.store import SchemeStore
from drlspec.runtime.results import run_seed

__all__ = ["SchemeJob", "run_jobs", "run_seed", "train_one"]

PR_SET_PDEATHSIG = 1
"""``prctl`` option of Linux: the signal a process gets when its parent dies."""


@dataclass(frozen=True)
class SchemeJob:
    """One scheme to train: where its generated module is and how many runs it needs."""

    label: str
    module: str
    runs: int
    episodes: int
    seed: int
    code: str
    """Fingerprint of the generated code; runs made by other code are not mixed in."""
    cost: int = 0
    """A relative estimate of a run's cost; costly runs start first so the workers finish together."""


def train_one(search_path: str, module: str, episodes: int, seed: int, label: str, index: int):
    """Train run ``index`` of a scheme module: (returns, steps, seconds of learning, {outcomes, terms}).

    Compilation happens before the clock starts, so times compare learning, not compiling.
    """
    if search_path not in sys.path:
        sys.path.insert(0, search_path)
    from drlspec.runtime.api import has_compiled_form, run_one, warm_up

    scheme = importlib.import_module(module)
    if has_compiled_form(scheme, scheme.RUN):
        warm_up(scheme)
    start = time.perf_counter()
    result = run_one(scheme, scheme.RUN, episodes, run_seed(seed, label, index))
    seconds = time.perf_counter() - start
    episode_data: dict[str, Any] = {"outcomes": result.outcomes, "terms": result.terms}
    if result.weights is not None:
        episode_data["policy"] = policy_arrays(scheme, label, result.weights)
    return result.returns, result.steps, seconds, {k: v for k, v in episode_data.items() if v is not None}


def _pending(jobs: Sequence[SchemeJob], stores: dict[str, SchemeStore]) -> Iterator[tuple[SchemeJob, int]]:
    for job in jobs:
        for index in range(job.runs):
            if not stores[job.label].done(index):
                yield job, index


def run_jobs(
    jobs: Sequence[SchemeJob], search_path: Path, out: Path, *, workers: int = 1, quiet: bool = False
) -> dict[str, SchemeStore]:
    """Train every missing run of every job, storing each as soon as it finishes."""
    stores = {job.label: SchemeStore(out, job.label) for job in jobs}
    for job in jobs:
        stores[job.label].claim({"code": job.code, "episodes": job.episodes, "seed": job.seed})
    todo = sorted(_pending(jobs, stores), key=lambda item: -item[0].cost)
    progress = Progress({job.label: job.runs for job in jobs}, stores, quiet=quiet)
    path = str(search_path)
    if workers <= 1 or len(todo) <= 1:
        for job, index in todo:
            _store(stores, job, index, train_one(path, job.module, job.episodes, job.seed, job.label, index))
            progress.update(job.label)
    else:
        _run_parallel(todo, stores, progress, path, workers)
    progress.finish()
    return stores


def _store(stores: dict[str, SchemeStore], job: SchemeJob, index: int, result: tuple) -> None:
    returns, steps, seconds, episode_data = result
    policy = episode_data.pop("policy", None)
    if policy is not None:  # before the run file: a finished run always has its policy
        save_policy(policy_file(stores[job.label].run_file(index)), policy)
    stores[job.label].save_run(index, returns, steps, seconds, **episode_data)


def die_with_parent(parent: int) -> None:
    """Pool-worker initializer: end this worker when the command that started it ends, even by ``kill -9``.

    On Linux the kernel sends SIGKILL at the parent's death (``PR_SET_PDEATHSIG``); numba loops hold
    the GIL, so a watchdog thread could not be relied on. Elsewhere a watchdog thread is the fallback.
    """
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
        installed = libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) == 0
    except (OSError, AttributeError):
        installed = False
    if os.getppid() != parent:  # the parent died before the signal was armed
        os._exit(1)
    if not installed:
        threading.Thread(target=_watch_parent, args=(parent,), daemon=True).start()


def _watch_parent(parent: int) -> None:
    while os.getppid() == parent:
        time.sleep(1.0)
    os._exit(1)


def _run_parallel(todo: list, stores: dict[str, SchemeStore], progress: Progress, path: str, workers: int) -> None:
    with ProcessPoolExecutor(
        max_workers=workers, mp_context=get_context("spawn"), initializer=die_with_parent, initargs=(os.getpid(),)
    ) as pool:
        running = {
            pool.submit(train_one, path, job.module, job.episodes, job.seed, job.label, index): (job, index)
            for job, index in todo
        }
        while running:
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for future in finished:
                job, index = running.pop(future)
                _store(stores, job, index, future.result())
                progress.update(job.label)
