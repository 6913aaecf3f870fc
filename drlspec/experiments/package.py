"""Train the schemes of a generated package and aggregate their results."""

from __future__ import annotations

import importlib
import sys
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType

from drlspec.errors import UsageError
from drlspec.experiments.cache import code_digest
from drlspec.experiments.executors import Backend, Executor
from drlspec.experiments.metrics import episode_columns, run_curves, threshold_rule
from drlspec.experiments.plots import Curve, index_label, plot_curves, plot_title
from drlspec.experiments.runner import SchemeJob, run_jobs
from drlspec.experiments.store import SchemeStore, results_lock, write_json
from drlspec.experiments.summary import Summary, mean_sem, summarize

DEFAULT_JOBS = 2
"""Parallel processes of ``drlspec run`` and ``python -m <generated package>``."""


def default_results(package: str) -> Path:
    """The results folder of a generated package: ``results/<problem>`` (both entry points)."""
    return Path("results") / package.rsplit(".", 1)[-1]


@dataclass(frozen=True)
class RunRequest:
    """What to train: schemes (all when empty), and overrides of the spec's experiment."""

    labels: Sequence[str] = ()
    runs: int | None = None
    episodes: int | None = None
    seed: int | None = None
    jobs: int = DEFAULT_JOBS
    out: Path = Path("results")
    quiet: bool = False
    backend: Backend = field(default_factory=Backend)
    """Who trains the runs: local processes (``jobs`` of them) or Ray."""
    executor: Executor | None = None
    """An executor the caller made (and closes), used instead of a new one for ``backend``."""
    spec_text: str | None = None
    """The spec that generated the package, kept in each scheme's results (``spec.yaml``)."""


def import_package(search_path: Path, package: str) -> ModuleType:
    """Import a generated package found under ``search_path``."""
    if str(search_path) not in sys.path:
        sys.path.insert(0, str(search_path))
    return importlib.import_module(package)


def _chosen(schemes: dict[str, str], labels: Sequence[str]) -> list[str]:
    unknown = [label for label in labels if label not in schemes]
    if unknown:
        raise UsageError(f"unknown variant(s) {', '.join(unknown)}; known: {', '.join(schemes)}")
    return list(labels) or list(schemes)


def code_fingerprint(scheme: ModuleType) -> str:
    """A hash of the scheme module and the environment module it trains on."""
    reset = getattr(scheme.reset, "py_func", scheme.reset)  # numba dispatcher or plain function
    env = sys.modules[reset.__module__]
    return code_digest([Path(str(module.__file__)).read_text(encoding="utf-8") for module in (scheme, env)])


def memory_cells(scheme: ModuleType) -> int:
    """Weights held by the scheme's learners (features × actions, summed)."""
    return sum(
        learner.features.n_features * learner.n_actions
        for learner in scheme.RUN.learners
        if hasattr(learner, "features")
    )


def _aggregate(label: str, scheme: ModuleType, store: SchemeStore, runs: int) -> Summary:
    returns, steps, seconds = store.load_runs(runs)
    experiment = scheme.EXPERIMENT
    index = experiment["performance"]
    ends, terms = (store.load_episode_data(runs, name) for name in ("outcomes", "terms"))
    columns = episode_columns(scheme, returns, steps, ends, terms)
    performance = columns.pop(index["name"])
    curves = run_curves(performance, index)
    store.write_tables(performance, index["name"], columns, curves)
    store.write_agents(returns, steps, list(getattr(scheme, "AGENTS", [])))
    summary = summarize(
        label,
        performance,
        fraction=experiment["final_window"],
        threshold=index["threshold"],
        higher_is_better=index["higher_is_better"],
        wall_time_s=seconds,
        memory_cells=memory_cells(scheme),
        reference=scheme.REFERENCE,
        index_name=index["name"],
        curves=curves,
        rule=threshold_rule(index),
    )
    write_json(store.path / "summary.json", summary.to_dict())
    mean, sem = mean_sem(curves)
    curve = Curve(label, mean, sem, runs=runs, window=summary.window_episodes, reference=scheme.REFERENCE)
    plot_curves(
        [curve],
        store.path / "curve.png",
        title=plot_title(label, [curve]),
        ylabel=index_label(index["name"], index["higher_is_better"]),
        threshold=index["threshold"],
    )
    return summary


def run_package(search_path: Path, package: str, request: RunRequest) -> list[Summary]:
    """Train the requested schemes of ``package`` and write their results folders (held locked)."""
    with results_lock(request.out):
        return _train(search_path, package, request)


def _train(search_path: Path, package: str, request: RunRequest) -> list[Summary]:
    module = import_package(search_path, package)
    labels = _chosen(module.SCHEMES, request.labels)
    schemes = {label: importlib.import_module(f"{package}.schemes.{module.SCHEMES[label]}") for label in labels}
    refused = {label: scheme.UNSUPPORTED for label, scheme in schemes.items() if scheme.UNSUPPORTED}
    if refused:
        detail = "; ".join(f"{label}: {', '.join(items)}" for label, items in refused.items())
        raise UsageError(f"not implemented in the learning runtime yet, so not trained: {detail}")
    jobs = []
    for label, scheme in schemes.items():
        experiment = scheme.EXPERIMENT
        jobs.append(
            SchemeJob(
                label=label,
                module=scheme.__name__,
                runs=request.runs or experiment["runs"],
                episodes=request.episodes or experiment["episodes"],
                seed=experiment["seed"] if request.seed is None else request.seed,
                code=code_fingerprint(scheme),
                spec=request.spec_text,
            )
        )
    stores = run_jobs(
        jobs,
        search_path,
        request.out,
        workers=request.jobs,
        quiet=request.quiet,
        backend=request.backend,
        executor=request.executor,
    )
    return [_aggregate(job.label, schemes[job.label], stores[job.label], job.runs) for job in jobs]
