"""The executor seam: who trains the runs. Local processes (the default) or a Ray cluster.

An :class:`Executor` takes :class:`~drlspec.experiments.tasks.RunTask` s and yields each finished
run as it arrives, in whatever order they finish; the caller stores it at once, so an
interrupted command resumes the same way on every backend. An executor can serve several
batches (``drlspec tune`` evaluates many) and is closed once, by whoever made it.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import re
import signal
import threading
import time
from collections.abc import Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass
from multiprocessing import get_context
from types import TracebackType
from typing import Protocol

from drlspec.errors import UsageError
from drlspec.experiments.tasks import RunResult, RunTask, perform

__all__ = ["BACKENDS", "Backend", "Executor", "LocalExecutor", "die_with_parent", "make_executor"]

BACKENDS = ("local", "ray")
"""The names ``--backend`` accepts."""

PR_SET_PDEATHSIG = 1
"""``prctl`` option of Linux: the signal a process gets when its parent dies."""

_ADDRESS = re.compile(r"(ray://)?[A-Za-z0-9_.\-\[\]:]+:\d{1,5}")


class Executor(Protocol):
    """Trains runs somewhere and hands them back one by one as they finish."""

    name: str
    placements: dict[tuple[str, int], str]
    """Where each run (label, index) was trained: a process id locally, a node id on Ray."""

    def run(self, tasks: Sequence[RunTask]) -> Iterator[tuple[RunTask, RunResult]]:
        """Train ``tasks``, yielding ``(task, result)`` in the order they finish."""
        ...

    def close(self) -> None:
        """Release the workers (and a Ray instance this executor started)."""
        ...


@dataclass(frozen=True)
class Backend:
    """The backend asked for on the command line: ``local``, or ``ray`` with an optional cluster address."""

    name: str = "local"
    address: str | None = None
    """``auto``, ``HOST:PORT`` or ``ray://HOST:PORT`` (Ray only); none starts a Ray instance on this machine."""

    def __post_init__(self) -> None:
        if self.name not in BACKENDS:
            raise UsageError(f"unknown backend {self.name!r}; choose one of {', '.join(BACKENDS)}")
        if self.address is not None and self.name != "ray":
            raise UsageError("--address needs --backend ray")
        if self.address is not None and self.address != "auto" and not _ADDRESS.fullmatch(self.address):
            raise UsageError(f"--address {self.address!r}: expected auto, HOST:PORT or ray://HOST:PORT")


def make_executor(backend: Backend, workers: int) -> Executor:
    """The executor for ``backend`` with ``workers`` parallel runs (on Ray: the CPUs of a local instance)."""
    if backend.name == "ray":
        from drlspec.experiments.ray_executor import RayExecutor

        return RayExecutor(address=backend.address, workers=workers)
    return LocalExecutor(workers)


class LocalExecutor:
    """Runs in this process (one worker) or in a pool of spawned processes on this machine."""

    name = "local"

    def __init__(self, workers: int = 1):
        self.workers = workers
        self.placements: dict[tuple[str, int], str] = {}
        self._pool: ProcessPoolExecutor | None = None

    def __enter__(self) -> LocalExecutor:
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None, trace: TracebackType | None):
        self.close()

    def run(self, tasks: Sequence[RunTask]) -> Iterator[tuple[RunTask, RunResult]]:
        """Train ``tasks`` here when one worker (or one task) suffices, else in the pool."""
        if self.workers <= 1 or len(tasks) <= 1:
            for task in tasks:
                result = perform(task)
                self.placements[(task.label, task.index)] = str(os.getpid())
                yield task, result
            return
        yield from self._run_in_pool(tasks)

    def _run_in_pool(self, tasks: Sequence[RunTask]) -> Iterator[tuple[RunTask, RunResult]]:
        pool = self._started_pool()
        running: dict[Future, RunTask] = {pool.submit(_perform_in_worker, task): task for task in tasks}
        try:
            while running:
                finished, _ = wait(running, return_when=FIRST_COMPLETED)
                for future in finished:
                    task = running.pop(future)
                    result, pid = future.result()
                    self.placements[(task.label, task.index)] = pid
                    yield task, result
        finally:
            for future in running:  # stopped early (an error, the caller gave up): start nothing more
                future.cancel()

    def _started_pool(self) -> ProcessPoolExecutor:
        if self._pool is None:
            self._pool = ProcessPoolExecutor(
                max_workers=self.workers,
                mp_context=get_context("spawn"),
                initializer=die_with_parent,
                initargs=(os.getpid(),),
            )
        return self._pool

    def close(self) -> None:
        """Stop the pool's processes (after the runs they are on)."""
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None


def _perform_in_worker(task: RunTask) -> tuple[RunResult, str]:
    return perform(task), str(os.getpid())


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
