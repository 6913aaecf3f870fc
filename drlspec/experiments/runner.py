"""Run the independent runs of one or more schemes in parallel local processes.

Every run gets its own ``SeedSequence`` derived from (experiment seed, scheme label, run
index) only, so results are bit-identical whatever the number of jobs, and a run that has
finished is never redone: re-running the same command resumes.
"""

from __future__ import annotations

import importlib
import sys
import time
import zlib
from collections.abc import Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path

import numpy as np

from drlspec.experiments.progress import Progress
from drlspec.experiments.store import SchemeStore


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


def run_seed(seed: int, label: str, index: int) -> np.random.SeedSequence:
    """The seed of run ``index`` of scheme ``label``: independent of order and job count."""
    root = np.random.SeedSequence([seed, zlib.crc32(label.encode("utf-8"))])
    return root.spawn(index + 1)[index]


def train_one(search_path: str, module: str, episodes: int, seed: int, label: str, index: int):
    """Train run ``index`` of a scheme module; returns (returns, steps, seconds of learning).

    Compilation happens before the clock starts, so times compare learning, not compiling.
    """
    if search_path not in sys.path:
        sys.path.insert(0, search_path)
    from drlspec.runtime.api import run_one, warm_up

    scheme = importlib.import_module(module)
    warm_up(scheme)
    start = time.perf_counter()
    result = run_one(scheme, scheme.RUN, episodes, run_seed(seed, label, index))
    return result.returns, result.steps, time.perf_counter() - start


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
    returns, steps, seconds = result
    stores[job.label].save_run(index, returns, steps, seconds)


def _run_parallel(todo: list, stores: dict[str, SchemeStore], progress: Progress, path: str, workers: int) -> None:
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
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
