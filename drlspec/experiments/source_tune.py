"""``drlspec tune-source``: the command's steps — generate, roll the saved policy out, fit, regenerate, compare."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from types import ModuleType

import yaml

from drlspec.codegen.render import build_package
from drlspec.experiments.cache import cached_package
from drlspec.experiments.package import default_results
from drlspec.experiments.source_eval import DEFAULT_SOURCE_EPISODES, evaluate_scheme_source, scheme_module
from drlspec.spec.build import load_spec
from drlspec.transfer.tune import (
    TuneResult,
    fit_sources,
    learning_index,
    tuned_spec_data,
    visited,
    write_result,
    write_tuned_spec,
)


@dataclasses.dataclass(frozen=True)
class TuneRequest:
    """How much to roll out, evaluate and train."""

    rollouts: int = 20
    """Greedy episodes of the saved policy whose states the fit uses."""
    episodes: int = DEFAULT_SOURCE_EPISODES
    """Episodes of each source-alone evaluation."""
    runs: int = 1
    seed: int | None = None
    train_runs: int = 0
    """Runs of the variant trained from each source (0: no training)."""
    train_episodes: int | None = None
    out: str | None = None


def _scheme(path: str, variant: str) -> tuple[ModuleType, str]:
    package = build_package(load_spec(path), variant)
    folder, name = cached_package(package)
    return scheme_module(folder, name, variant), package.name


def tune_spec_source(path: str, variant: str, policy: str, request: TuneRequest = TuneRequest()) -> TuneResult:
    """Fit ``variant``'s linear source to the saved ``policy``; compare the sources alone (and in training)."""
    loaded = load_spec(path, variant)
    original, problem = _scheme(path, variant)
    seed = original.EXPERIMENT["seed"] if request.seed is None else request.seed
    states, actions = visited(original, Path(policy), request.rollouts, seed)
    fitted = fit_sources(loaded, states, actions)
    data = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    out = Path(request.out) if request.out else default_results(problem)
    tuned_path = write_tuned_spec(out, variant, tuned_spec_data(data, variant, fitted))
    tuned, _ = _scheme(str(tuned_path), variant)
    alone = {"runs": request.runs, "seed": seed, "episodes": request.episodes}
    before = evaluate_scheme_source(original, variant, **alone)
    after = evaluate_scheme_source(tuned, variant, **alone)
    learning = {}
    if request.train_runs:
        episodes = request.train_episodes or int(original.EXPERIMENT["episodes"])
        for what, scheme in (("original", original), ("tuned", tuned)):
            name = f"{variant} trained from the {what} source ({request.train_runs} × {episodes}, final window)"
            learning[name] = learning_index(scheme, variant, request.train_runs, episodes, seed)
    result = TuneResult(variant, policy, len(states), fitted, before, after, learning)
    write_result(result, out)
    return result
