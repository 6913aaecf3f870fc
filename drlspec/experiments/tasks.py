"""One run as a unit of work any executor can carry out: what to train, where its code is, and training it.

A :class:`RunTask` is plain data (picklable, small), so a local process pool and a Ray cluster
receive the same thing; the run's randomness comes from (seed, label, index) only, so where a
task runs never changes its result.
"""

from __future__ import annotations

import importlib
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from drlspec.experiments.policies import policy_arrays
from drlspec.runtime.results import run_seed

RunResult = tuple[np.ndarray, np.ndarray, float, dict[str, Any]]
"""A finished run: returns, steps, seconds of learning, further per-episode arrays (and its policy)."""


@dataclass(frozen=True)
class RunTask:
    """Run ``index`` of the scheme ``label``, whose generated module is ``module`` under ``search_path``."""

    search_path: str
    module: str
    episodes: int
    seed: int
    label: str
    index: int

    @property
    def package(self) -> str:
        """The top-level generated package the scheme module belongs to."""
        return self.module.split(".", 1)[0]


def train_one(search_path: str, module: str, episodes: int, seed: int, label: str, index: int) -> RunResult:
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


def perform(task: RunTask) -> RunResult:
    """Train ``task`` in this process."""
    return train_one(task.search_path, task.module, task.episodes, task.seed, task.label, task.index)


def package_files(search_path: str, package: str) -> dict[str, str]:
    """The Python sources of the generated ``package`` under ``search_path``, by path relative to it."""
    root = Path(search_path) / package
    return {
        path.relative_to(root).as_posix(): path.read_text(encoding="utf-8")
        for path in sorted(root.rglob("*.py"))
        if "__pycache__" not in path.parts
    }


def ensure_code(search_path: str, package: str, files: dict[str, str]) -> str:
    """The folder to import ``package`` from on this machine.

    Where the driver's folder is visible (this machine, a shared file system) it is used as is, so
    numba's on-disk cache beside it is shared too. Elsewhere (another node of a cluster) the shipped
    ``files`` are written into this machine's code cache; ``drlspec run``'s package names carry the
    code hash, so that copy is written once per node and never mixes versions.
    """
    if (Path(search_path) / package / "__init__.py").exists():
        return search_path
    from drlspec.codegen.render import Package, write_package  # only where the code must be written
    from drlspec.experiments.cache import cache_root

    folder = cache_root()
    if not (folder / package / "__init__.py").exists():
        write_package(Package(package, files), folder)
    return str(folder)
