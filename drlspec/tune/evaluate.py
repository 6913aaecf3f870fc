"""One evaluation of a parameter point: the variant with those values, generated and trained R times.

The point is written into the variant's ``overrides`` of the loaded spec, validated like any spec and
generated into the code cache; its runs go through ``drlspec run``'s runner and results store, in
``<out>/points/<point>/`` — the tuner's cache of evaluated points on disk. Run k of every point
uses the same seed (experiment seed, variant label, k), so points are compared on common random
numbers, and more runs of a point extend its batch without changing the first ones.
"""

from __future__ import annotations

import importlib
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from drlspec.errors import UsageError
from drlspec.experiments.executors import Backend, make_executor
from drlspec.experiments.metrics import episode_columns
from drlspec.experiments.package import code_fingerprint, import_package
from drlspec.experiments.runner import SchemeJob, run_jobs
from drlspec.experiments.store import SchemeStore
from drlspec.experiments.summary import final_window
from drlspec.spec.build import LoadedSpec, build_spec, source_map
from drlspec.spec.loader import load_yaml_file
from drlspec.spec.merge import deep_merge
from drlspec.tune.params import Dimension, check_dimension, model_value

Point = tuple[float | int, ...]
"""Values of the tuned parameters, in the order of the dimensions."""


@dataclass(frozen=True)
class Estimate:
    """A point's objective: each run's mean of the index over the final window, in run order."""

    values: tuple[float, ...]
    higher_is_better: bool

    @property
    def runs(self) -> int:
        """Runs in the batch."""
        return len(self.values)

    @property
    def mean(self) -> float:
        """Mean over the runs, in the index's units."""
        return float(np.mean(self.values))

    @property
    def sem(self) -> float:
        """Standard error of :attr:`mean` (0 for one run)."""
        n = len(self.values)
        return float(np.std(self.values, ddof=1) / math.sqrt(n)) if n > 1 else 0.0

    @property
    def score(self) -> float:
        """What the climber minimises: the mean, negated when higher is better."""
        return -self.mean if self.higher_is_better else self.mean

    def first(self, runs: int) -> Estimate:
        """The estimate of the first ``runs`` runs only (what a batch of that size saw)."""
        return Estimate(self.values[:runs], self.higher_is_better)


def _nested(path: tuple[str, ...], value: Any) -> dict[str, Any]:
    node: Any = value
    for part in reversed(path):
        node = {part: node}
    return node


def point_name(dimensions: list[Dimension], point: Point) -> str:
    """``alpha=0.3,epsilon=0.01``: how a point is shown and named on disk."""
    return ",".join(f"{d.name}={v:g}" for d, v in zip(dimensions, point, strict=True))


class Evaluator:
    """Builds, trains and scores the points of one variant of one spec."""

    def __init__(self, spec: str, variant: str, dimensions: list[Dimension], out: Path, **options: Any):
        document = load_yaml_file(spec)
        self.data, self.source = document.data, source_map(document)
        self.variant, self.dimensions, self.out = variant, dimensions, out
        self.loaded = build_spec(self.data, self.source, variant)
        self.shipped: Point = tuple(check_dimension(self.loaded, d) for d in dimensions)
        self.episodes: int | None = options.get("episodes")
        self.window: float | None = options.get("window")
        backend = options.get("backend") or Backend()
        self.executor = make_executor(backend, options.get("workers", 1))
        self.modules: dict[Point, Any] = {}

    def close(self) -> None:
        """Release the executor's workers."""
        self.executor.close()

    def spec_for(self, point: Point) -> LoadedSpec:
        """The base spec whose variant carries ``point`` in its overrides (validated for shape)."""
        variants = dict(self.data.get("variants") or {})
        entry = dict(variants[self.variant])
        overrides = entry.get("overrides") or {}
        for dimension, value in zip(self.dimensions, point, strict=True):
            overrides = deep_merge(overrides, _nested(dimension.path, value))
        entry["overrides"] = overrides
        variants[self.variant] = entry
        return build_spec({**self.data, "variants": variants}, self.source)

    def scheme(self, point: Point) -> Any:
        """The generated scheme module of ``point`` (validated, generated and cached once)."""
        if point not in self.modules:
            from drlspec.codegen.pycode import module_name
            from drlspec.codegen.render import build_package
            from drlspec.experiments.cache import cached_package

            base = self.spec_for(point)
            self._check_applied(base, point)
            folder, name = cached_package(build_package(base, self.variant))
            import_package(folder, name)
            module = importlib.import_module(f"{name}.schemes.{module_name(self.variant)}")
            if module.UNSUPPORTED:
                raise UsageError(f"{self.variant} cannot be trained: {', '.join(module.UNSUPPORTED)}")
            self.modules[point] = (folder, module)
        return self.modules[point]

    def _check_applied(self, base: LoadedSpec, point: Point) -> None:
        """Refuse a point an agent's own model override would silently ignore."""
        variant = build_spec(base.data, base.source, self.variant)
        for dimension, value in zip(self.dimensions, point, strict=True):
            for agent, found in model_value(variant, dimension.path).items():
                if found != value:
                    raise UsageError(
                        f"--param {dimension.name}: agents.{agent}.model sets {'.'.join(dimension.path[1:])} "
                        f"itself ({found}), so {dimension.dotted} does not reach it; tune "
                        f"agents.{agent}.model.{'.'.join(dimension.path[1:])} instead"
                    )

    def stored_runs(self, point: Point) -> int:
        """Runs of ``point`` already in its results folder."""
        store = SchemeStore(self.folder(point), self.variant)
        count = 0
        while store.run_file(count).exists():
            count += 1
        return count

    def folder(self, point: Point) -> Path:
        """Where the runs of ``point`` are stored."""
        return self.out / "points" / point_name(self.dimensions, point)

    def estimate(self, point: Point, runs: int) -> Estimate:
        """The objective of ``point`` over its first ``runs`` runs, training those not stored yet."""
        search_path, scheme = self.scheme(point)
        experiment = scheme.EXPERIMENT
        episodes = self.episodes or experiment["episodes"]
        job = SchemeJob(self.variant, scheme.__name__, runs, episodes, experiment["seed"], code_fingerprint(scheme))
        stores = run_jobs([job], search_path, self.folder(point), quiet=True, executor=self.executor)
        store = stores[self.variant]
        returns, steps, _ = store.load_runs(runs)
        ends, terms = (store.load_episode_data(runs, name) for name in ("outcomes", "terms"))
        performance = next(iter(episode_columns(scheme, returns, steps, ends, terms).values()))
        window = final_window(episodes, self.window or experiment["final_window"])
        per_run = performance[:, window].mean(axis=1)
        return Estimate(tuple(float(v) for v in per_run), bool(experiment["performance"]["higher_is_better"]))
