"""Train a table's schemes through ``drlspec run``'s pipeline, or read them back when already finished.

Each problem's results go to ``<out>/<problem>/`` exactly as ``drlspec run --out <out>/<problem>``
writes them (same generated code, seeds, results store and lock), so an interrupted reproduction
resumes run by run. A scheme whose runs are all stored and whose ``summary.json`` is newer than
every run file is read back without touching anything: a finished reproduction re-renders in seconds.
"""

from __future__ import annotations

import dataclasses
import json
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any

from drlspec.errors import DrlspecError
from drlspec.experiments.package import RunRequest, code_fingerprint, run_package
from drlspec.experiments.store import SchemeStore, read_summary, write_json
from drlspec.experiments.summary import Summary
from drlspec.reproduce.plan import Problem, TablePlan

TIMINGS = "timings.json"
"""Per table: wall time and runs trained, summed over the invocations that trained something."""


@dataclass(frozen=True)
class Settings:
    """What ``drlspec reproduce`` was asked for beyond the tables."""

    out: Path
    jobs: int = 2
    runs: int | None = None
    """Runs per scheme (default: each spec's); fewer for a quick look (the bands then mean little)."""
    episodes: int | None = None
    quiet: bool = False
    backend: Any = None
    """A :class:`drlspec.experiments.executors.Backend` (``None``: local processes)."""
    greedy: bool = True
    """Run the greedy test where the thesis's value is one (Table 5.5)."""


@dataclass
class TableResult:
    """A table's schemes after training: their summaries, what failed, and the time it took here."""

    summaries: dict[str, Summary] = field(default_factory=dict)
    greedy: dict[str, float] = field(default_factory=dict)
    """The greedy test of the best run, where the table's thesis value is one."""
    errors: dict[str, str] = field(default_factory=dict)
    seconds: float = 0.0
    runs_trained: int = 0


def _expected(scheme: ModuleType, settings: Settings) -> tuple[int, dict[str, Any]]:
    experiment = scheme.EXPERIMENT
    runs = settings.runs or experiment["runs"]
    claimed = {"code": code_fingerprint(scheme), "episodes": settings.episodes or experiment["episodes"]}
    claimed["seed"] = experiment["seed"]
    return runs, claimed


def missing_runs(folder: Path, label: str, scheme: ModuleType, settings: Settings) -> int | None:
    """Runs of ``label`` still to train under ``folder`` (``None``: its stored settings differ or are unreadable)."""
    runs, claimed = _expected(scheme, settings)
    store = SchemeStore(folder, label)
    file = store.path / "settings.json"
    if file.exists():
        try:
            if json.loads(file.read_text(encoding="utf-8")) != claimed:
                return None
        except (OSError, ValueError):
            return None
    store.episodes = claimed["episodes"]
    return sum(not store.done(index) for index in range(runs))


def fresh_summary(folder: Path, label: str, scheme: ModuleType, settings: Settings) -> Summary | None:
    """The stored summary if every run is stored and the summary was written after the last of them."""
    if missing_runs(folder, label, scheme, settings) != 0:
        return None
    store = SchemeStore(folder, label)
    summary_file = store.path / "summary.json"
    runs = settings.runs or scheme.EXPERIMENT["runs"]
    if not summary_file.exists():
        return None
    newest = max(store.run_file(index).stat().st_mtime for index in range(runs))
    if summary_file.stat().st_mtime < newest:
        return None
    try:
        summary = read_summary(store.path)
    except DrlspecError:
        return None
    return summary if summary.runs == runs else None


def _request(labels: list[str], folder: Path, settings: Settings) -> RunRequest:
    request = RunRequest(tuple(labels), settings.runs, settings.episodes, None, settings.jobs, folder, settings.quiet)
    if settings.backend is not None:
        request = dataclasses.replace(request, backend=settings.backend)
    return request


def train_table(table: TablePlan, problems: dict[str, Problem], settings: Settings) -> TableResult:
    """Train (or read back) every trainable scheme of ``table``; errors are kept per scheme, not raised."""
    result = TableResult()
    start = time.perf_counter()
    stale: dict[str, list[str]] = {}
    for scheme in table.schemes:
        if not scheme.trainable:
            continue
        problem = problems[scheme.problem]
        folder = settings.out / problem.name
        summary = fresh_summary(folder, scheme.label, problem.modules[scheme.label], settings)
        if summary is not None:
            result.summaries[scheme.label] = summary
            continue
        stale.setdefault(problem.name, []).append(scheme.label)
        result.runs_trained += missing_runs(folder, scheme.label, problem.modules[scheme.label], settings) or 0
    for name, labels in stale.items():
        _train(problems[name], labels, settings, result)
    if table.table.greedy_test and settings.greedy:
        for scheme in table.schemes:
            if scheme.label in result.summaries:
                _greedy_test(settings.out / scheme.problem, scheme.label, result)
    result.seconds = time.perf_counter() - start
    return result


def _greedy_test(folder: Path, label: str, result: TableResult) -> None:
    """The stored greedy test if it is newer than the scheme's summary, else ``drlspec evaluate``'s (stored)."""
    from drlspec.experiments.evaluate import evaluate

    stored, summary = folder / label / "evaluation.json", folder / label / "summary.json"
    try:
        if stored.exists() and stored.stat().st_mtime >= summary.stat().st_mtime:
            result.greedy[label] = float(json.loads(stored.read_text(encoding="utf-8"))["value"])
            return
    except (OSError, ValueError, KeyError, TypeError):
        pass
    try:
        result.greedy[label] = evaluate(folder, label).value
    except DrlspecError as err:
        result.errors[label] = f"greedy test failed: {err}"


def _train(problem: Problem, labels: list[str], settings: Settings, result: TableResult) -> None:
    assert problem.folder is not None
    if not settings.quiet:
        sys.stderr.write(f"{problem.name}: training {', '.join(labels)}\n")
    try:
        summaries = run_package(
            problem.folder, problem.package, _request(labels, settings.out / problem.name, settings)
        )
    except DrlspecError as err:
        for label in labels:
            result.errors[label] = f"training failed: {err}"
        return
    except Exception as err:  # one table's failure must not lose the report of the others
        for label in labels:
            result.errors[label] = f"training failed ({type(err).__name__}): {err}"
        return
    for summary in summaries:
        result.summaries[summary.label] = summary


def record_time(out: Path, table: str, result: TableResult) -> dict[str, Any]:
    """Add this invocation's training time of ``table`` to ``timings.json``; the table's record."""
    file = out / TIMINGS
    try:
        timings = json.loads(file.read_text(encoding="utf-8")) if file.exists() else {}
    except (OSError, ValueError):
        timings = {}
    entry = timings.get(table, {"seconds": 0.0, "runs_trained": 0})
    if result.runs_trained:
        entry = {
            "seconds": round(entry.get("seconds", 0.0) + result.seconds, 1),
            "runs_trained": entry.get("runs_trained", 0) + result.runs_trained,
        }
        timings[table] = entry
        write_json(file, timings)
    return entry
