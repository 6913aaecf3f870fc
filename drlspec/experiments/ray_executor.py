"""The Ray backend: every run one Ray task, on a Ray instance of this machine or on a cluster.

Ray is an optional extra (``pip install 'drlspec[ray]'``), imported only when this backend is
used. The generated code travels with the tasks (see :func:`~drlspec.experiments.tasks.ensure_code`),
so a node needs drlspec installed but not the driver's files; results come back to the driver,
which stores each run as it arrives.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Iterator, Sequence
from dataclasses import replace
from types import ModuleType, TracebackType
from typing import Any

from drlspec.errors import DrlspecError
from drlspec.experiments.tasks import RunResult, RunTask, ensure_code, package_files, perform

INSTALL_HINT = "the ray backend needs Ray, which is not installed: pip install 'drlspec[ray]'"


class BackendError(DrlspecError):
    """The backend cannot be used here (Ray missing, cluster unreachable); exit code 1."""


def import_ray() -> ModuleType:
    """The ``ray`` module, or a one-line :class:`BackendError` saying how to install it."""
    try:
        import ray
    except ImportError:
        raise BackendError(INSTALL_HINT) from None
    return ray


def train_on_node(task: RunTask, files: dict[str, str]) -> tuple[RunResult, str]:
    """The body of a run's Ray task: its result and the id of the node that trained it."""
    import ray

    folder = ensure_code(task.search_path, task.package, files)
    result = perform(replace(task, search_path=folder))
    return result, ray.get_runtime_context().get_node_id()


class RayExecutor:
    """Runs as Ray tasks of one CPU each.

    Without an address (and without ``RAY_ADDRESS``, which ``ray job submit`` sets) it starts a Ray
    instance on this machine with ``workers`` CPUs and stops it on :meth:`close`; with one it joins
    that cluster and uses all of its CPUs. A Ray already initialised by the caller is used as is.
    """

    name = "ray"

    def __init__(self, address: str | None = None, workers: int | None = None):
        self.address = address or os.environ.get("RAY_ADDRESS") or None
        self.workers = workers
        self.placements: dict[tuple[str, int], str] = {}
        self._ray: ModuleType | None = None
        self._remote: Any = None
        self._started = False

    def __enter__(self) -> RayExecutor:
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None, trace: TracebackType | None):
        self.close()

    def connect(self) -> ModuleType:
        """Join (or start) Ray now rather than at the first batch; the ``ray`` module."""
        if self._ray is not None:
            return self._ray
        ray = import_ray()
        if not ray.is_initialized():
            options: dict[str, Any] = {"logging_level": logging.WARNING, "log_to_driver": False}
            try:
                if self.address is None:
                    ray.init(num_cpus=self.workers, include_dashboard=False, **options)
                else:
                    ray.init(address=self.address, **options)
            except ConnectionError as err:
                raise BackendError(f"cannot reach the Ray cluster at {self.address}: {err}") from None
            self._started = True
        self._ray = ray
        self._remote = ray.remote(num_cpus=1)(train_on_node)
        return ray

    def run(self, tasks: Sequence[RunTask]) -> Iterator[tuple[RunTask, RunResult]]:
        """Submit every task at once (Ray queues them), yielding each as soon as it finishes."""
        if not tasks:
            return
        ray = self.connect()
        sources = {(task.search_path, task.package) for task in tasks}
        shipped = {source: ray.put(package_files(*source)) for source in sources}
        pending = {self._remote.remote(task, shipped[(task.search_path, task.package)]): task for task in tasks}
        try:
            while pending:
                finished, _ = ray.wait(list(pending), num_returns=1)
                for ref in finished:
                    task = pending.pop(ref)
                    result, node = self._result(ray, ref)
                    self.placements[(task.label, task.index)] = node
                    yield task, result
        finally:
            for ref in pending:  # stopped early: the cluster should not go on training for nobody
                ray.cancel(ref, force=True)

    @staticmethod
    def _result(ray: ModuleType, ref: Any) -> tuple[RunResult, str]:
        try:
            return ray.get(ref)
        except ray.exceptions.RayTaskError as err:
            cause = getattr(err, "cause", None)
            if isinstance(cause, BaseException):
                raise cause from None
            raise

    def close(self) -> None:
        """Stop the Ray instance this executor started (a cluster it joined keeps running)."""
        if self._started and self._ray is not None:
            self._ray.shutdown()
        self._started = False
        self._ray = None
