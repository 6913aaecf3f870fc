"""Train the missing runs of one or more schemes with an executor, storing each as it finishes.

Every run gets its own ``SeedSequence`` derived from (experiment seed, scheme label, run
index) only (:func:`drlspec.runtime.run_seed`, the one seeding convention), so results
are bit-identical whatever the backend and the number of workers, and a run that has
finished is never redone: re-running the same command resumes.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

from drlspec.experiments.executors import Backend, Executor, make_executor
from drlspec.experiments.policies import policy_file, save_policy
from drlspec.experiments.progress import Progress
from drlspec.experiments.store import SchemeStore
from drlspec.experiments.tasks import RunResult, RunTask, train_one
from drlspec.runtime.results import run_seed

__all__ = ["SchemeJob", "run_jobs", "run_seed", "train_one"]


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
    spec: str | None = None
    """The text of the spec that generated the code, kept beside the runs (``None``: not known)."""


def _pending(jobs: Sequence[SchemeJob], stores: dict[str, SchemeStore]) -> Iterator[tuple[SchemeJob, int]]:
    for job in jobs:
        for index in range(job.runs):
            if not stores[job.label].done(index):
                yield job, index


def pending_tasks(jobs: Sequence[SchemeJob], stores: dict[str, SchemeStore], search_path: Path) -> list[RunTask]:
    """The runs not stored yet, costly schemes first."""
    todo = sorted(_pending(jobs, stores), key=lambda item: -item[0].cost)
    path = str(search_path)
    return [RunTask(path, job.module, job.episodes, job.seed, job.label, index) for job, index in todo]


def run_jobs(
    jobs: Sequence[SchemeJob],
    search_path: Path,
    out: Path,
    *,
    workers: int = 1,
    quiet: bool = False,
    backend: Backend | None = None,
    executor: Executor | None = None,
) -> dict[str, SchemeStore]:
    """Train every missing run of every job, storing each as soon as it finishes.

    The runs go to ``executor`` when given (the caller closes it, so one executor can serve many
    calls), else to a new one for ``backend`` (default: local processes) with ``workers`` workers.
    """
    stores = {job.label: SchemeStore(out, job.label) for job in jobs}
    for job in jobs:
        stores[job.label].claim({"code": job.code, "episodes": job.episodes, "seed": job.seed})
        if job.spec is not None:
            stores[job.label].keep_spec(job.spec)
    tasks = pending_tasks(jobs, stores, search_path)
    progress = Progress({job.label: job.runs for job in jobs}, stores, quiet=quiet)
    runner = executor or make_executor(backend or Backend(), workers)
    try:
        for task, result in runner.run(tasks):
            _store(stores[task.label], task.index, result)
            progress.update(task.label)
    finally:
        if executor is None:
            runner.close()
    progress.finish()
    return stores


def _store(store: SchemeStore, index: int, result: RunResult) -> None:
    returns, steps, seconds, episode_data = result
    policy = episode_data.pop("policy", None)
    if policy is not None:  # before the run file: a finished run always has its policy
        save_policy(policy_file(store.run_file(index)), policy)
    store.save_run(index, returns, steps, seconds, **episode_data)
