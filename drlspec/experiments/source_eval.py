"""``drlspec evaluate-source``: a variant's source of knowledge run alone, scored by the spec's index.

The source executes every step (CoSh with p = 1 throughout, synchronised, so NeASh variants run
their source without noise) and nothing learns (α = 0); everything else — world, start, noise,
discretisation to the agents' actions, episode limits — is the variant's generated code, run by
the same runtime as ``drlspec run``.  Runs are seeded like training runs (label
``<variant>/source``); the index is averaged over every episode of every run and written to
``<results>/<variant>/source.json``.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from pathlib import Path
from types import ModuleType

import numpy as np

from drlspec.errors import UsageError
from drlspec.experiments.metrics import episode_columns
from drlspec.experiments.store import write_json
from drlspec.runtime.api import run_one
from drlspec.runtime.config import RunConfig, Schedule
from drlspec.runtime.results import run_seed

DEFAULT_SOURCE_EPISODES = 1000
"""Episodes per run when neither the command nor a test asks for another number."""


@dataclass(frozen=True)
class SourceEvaluation:
    """What ``source.json`` holds."""

    label: str
    runs: int
    episodes: int
    seed: int
    index: str
    value: float
    """The index averaged over all episodes of all runs."""
    per_run: list[float]
    mean_steps: float
    success_pct: float
    """Episodes ending in the success test, % (goals for kicking)."""

    def text(self) -> str:
        """One line for the terminal."""
        spread = f" (runs {min(self.per_run):.2f}–{max(self.per_run):.2f})" if self.runs > 1 else ""
        return (
            f"{self.label}: source alone {self.index} = {self.value:.2f}{spread} over {self.runs} × {self.episodes} "
            f"episodes (seed {self.seed}; {self.success_pct:.1f} % successes; mean {self.mean_steps:.1f} steps)"
        )


def source_alone(run: RunConfig) -> RunConfig:
    """``run`` with its source executed at every step and no learning."""
    transfer = run.transfer
    if transfer is None:
        raise UsageError("this variant declares no transfer source (model.transfer)")
    always = replace(transfer, kind="cosh", schedule=Schedule(1.0), synchronized=True, space="velocity")
    learners = tuple(replace(lc, alpha=0.0) for lc in run.learners)  # type: ignore[type-var]
    return replace(run, learners=learners, action_source="cosh", transfer=always)


def stacked(arrays: list[np.ndarray | None]) -> np.ndarray | None:
    """The runs' per-episode arrays stacked (``None`` if a run lacks them)."""
    present = [a for a in arrays if a is not None]
    return np.stack(present) if len(present) == len(arrays) else None


def evaluate_scheme_source(
    scheme: ModuleType, label: str, *, episodes: int, runs: int = 1, seed: int = 0
) -> SourceEvaluation:
    """Run ``scheme``'s source alone for ``runs`` × ``episodes`` episodes and score it."""
    if scheme.RUN.transfer is None:
        raise UsageError(f"{label} declares no transfer source (model.transfer); nothing to evaluate")
    run = source_alone(scheme.RUN)
    results = [run_one(scheme, run, episodes, run_seed(seed, f"{label}/source", i)) for i in range(runs)]
    returns = np.stack([r.returns for r in results])
    steps = np.stack([r.steps for r in results])
    outcomes = stacked([r.outcomes for r in results])
    terms = stacked([r.terms for r in results])
    name = scheme.EXPERIMENT["performance"]["name"]
    values = episode_columns(scheme, returns, steps, outcomes, terms)[name]
    successes = 100.0 * float(np.mean((outcomes & 1) != 0)) if outcomes is not None else float("nan")
    return SourceEvaluation(
        label=label,
        runs=runs,
        episodes=episodes,
        seed=seed,
        index=name,
        value=float(values.mean()),
        per_run=[float(v) for v in values.mean(axis=1)],
        mean_steps=float(steps.mean()),
        success_pct=successes,
    )


def evaluate_source(
    folder: Path,
    package: str,
    variant: str,
    out: Path,
    *,
    episodes: int | None = None,
    runs: int = 1,
    seed: int | None = None,
) -> SourceEvaluation:
    """Evaluate ``variant``'s source from a generated package and write ``out/<variant>/source.json``."""
    from drlspec.experiments.cache import import_scheme

    scheme = import_scheme(folder, package, variant)
    chosen_seed = scheme.EXPERIMENT["seed"] if seed is None else seed
    evaluation = evaluate_scheme_source(
        scheme, variant, episodes=episodes or DEFAULT_SOURCE_EPISODES, runs=runs, seed=chosen_seed
    )
    target = out / variant
    if target.is_symlink():  # a received results folder must not aim the write elsewhere
        raise UsageError(f"{target} is a link; results are written only inside the results folder")
    target.mkdir(parents=True, exist_ok=True)
    write_json(target / "source.json", asdict(evaluation))
    return evaluation


def evaluate_spec_source(
    path: str,
    variant: str,
    *,
    episodes: int | None = None,
    runs: int = 1,
    seed: int | None = None,
    out: str | None = None,
) -> SourceEvaluation:
    """Generate the spec's code (as ``drlspec run`` does, into the code cache) and evaluate ``variant``'s source.

    The evaluation is written to ``<out>/<variant>/source.json`` (default ``results/<problem>``).
    """
    from drlspec.codegen.render import build_package
    from drlspec.experiments.cache import cached_package
    from drlspec.experiments.package import default_results
    from drlspec.spec.build import load_spec

    package = build_package(load_spec(path), variant)
    folder, name = cached_package(package)
    results = Path(out) if out else default_results(package.name)
    return evaluate_source(folder, name, variant, results, episodes=episodes, runs=runs, seed=seed)
