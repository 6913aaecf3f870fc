"""``drlspec tune-source``: the command's steps — generate, fit (to a policy or by rollouts), regenerate, compare."""

from __future__ import annotations

import dataclasses
import time
from pathlib import Path
from types import ModuleType
from typing import Literal

import yaml

from drlspec.codegen.render import build_package
from drlspec.errors import UsageError
from drlspec.experiments.cache import cached_scheme
from drlspec.experiments.package import default_results
from drlspec.experiments.source_eval import DEFAULT_SOURCE_EPISODES, evaluate_scheme_source
from drlspec.spec.build import LoadedSpec, load_spec
from drlspec.transfer.tune import (
    FittedDimension,
    TuneResult,
    fit_sources,
    learning_outcome,
    tuned_spec_data,
    visited,
    write_result,
    write_tuned_spec,
)

Method = Literal["policy", "rollouts"]


@dataclasses.dataclass(frozen=True)
class TuneRequest:
    """How to fit, and how much to evaluate and train."""

    rollouts: int = 20
    """``policy``: greedy episodes of the saved policy whose states the fit uses."""
    episodes: int = DEFAULT_SOURCE_EPISODES
    """Episodes of each source-alone evaluation."""
    runs: int = 1
    seed: int | None = None
    train_runs: int = 0
    """Runs of the variant trained from each source (0: no training)."""
    train_episodes: int | None = None
    out: str | None = None
    horizon: int = 25
    """``rollouts``: steps H of every rollout."""
    starts: int = 48
    """``rollouts``: start states K."""
    start_episodes: int = 4
    """``rollouts``: episodes of the shipped source the start states are drawn from."""
    max_iterations: int = 400
    """``rollouts``: IPOPT's iteration limit."""
    threshold: float | None = None
    """Time-to-threshold level of the training comparison (default the spec's)."""


def _scheme(path: str, variant: str) -> tuple[ModuleType, str]:
    package = build_package(load_spec(path), variant)
    return cached_scheme(package, variant), package.name


def choose_method(method: str | None, policy: str | None) -> Method:
    """``policy`` when a policy is given, else ``rollouts``; refuses a method without what it needs."""
    chosen: Method
    if method is None:
        chosen = "policy" if policy else "rollouts"
    elif method in ("policy", "rollouts"):
        chosen = "policy" if method == "policy" else "rollouts"
    else:
        raise UsageError(f"unknown --method {method!r}; use policy or rollouts")
    if chosen == "policy" and not policy:
        raise UsageError("--method policy fits the source to a saved policy: give --policy RUN.policy.npz")
    if chosen == "rollouts" and policy:
        raise UsageError("--method rollouts needs no saved policy; drop --policy (or use --method policy)")
    return chosen


def _fit(
    loaded: LoadedSpec, scheme: ModuleType, method: Method, policy: str | None, request: TuneRequest, seed: int
) -> tuple[list[FittedDimension], str, int, dict[str, float | int | str]]:
    """(fitted dimensions, what they were fitted to, samples, NLP facts) for either method."""
    if method == "policy":
        assert policy is not None
        states, actions = visited(scheme, Path(policy), request.rollouts, seed)
        return fit_sources(loaded, states, actions), f"{policy} over {len(states)} visited states", len(states), {}
    from drlspec.transfer.tune_rollout import RolloutSettings, fit_rollouts

    settings = RolloutSettings(request.horizon, request.starts, request.start_episodes, request.max_iterations)
    fit = fit_rollouts(scheme, loaded, settings, seed)
    samples = fit.starts
    what = (
        f"{samples} start states × {request.horizon} steps of the smooth kinematic world "
        f"(NLP: surrogate {scheme.EXPERIMENT['performance']['name']}, casadi + IPOPT)"
    )
    nlp: dict[str, float | int | str] = {
        "surrogate_before": fit.surrogate_before,
        "surrogate_after": fit.surrogate_after,
        "status": fit.status,
        "iterations": fit.iterations,
        "seconds": fit.seconds,
        "horizon": request.horizon,
    }
    return fit.fitted, what, samples, nlp


def tune_spec_source(
    path: str, variant: str, policy: str | None = None, request: TuneRequest = TuneRequest(), method: str | None = None
) -> TuneResult:
    """Fit ``variant``'s linear source (to ``policy``, or by rollouts); compare the sources alone (and in training)."""
    clock = time.perf_counter()
    chosen = choose_method(method, policy)
    loaded = load_spec(path, variant)
    if chosen == "rollouts":
        from drlspec.transfer.tune_rollout import check_supported

        check_supported(loaded)
    original, problem = _scheme(path, variant)
    seed = original.EXPERIMENT["seed"] if request.seed is None else request.seed
    fitted, fitted_to, samples, nlp = _fit(loaded, original, chosen, policy, request, seed)
    data = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    out = Path(request.out) if request.out else default_results(problem)
    tuned_path = write_tuned_spec(out, variant, tuned_spec_data(data, variant, fitted))
    tuned, _ = _scheme(str(tuned_path), variant)
    alone = {"runs": request.runs, "seed": seed, "episodes": request.episodes}
    before = evaluate_scheme_source(original, variant, **alone)
    after = evaluate_scheme_source(tuned, variant, **alone)
    learning = []
    if request.train_runs:
        episodes = request.train_episodes or int(original.EXPERIMENT["episodes"])
        for what, scheme in (("original", original), ("tuned", tuned)):
            learning.append(learning_outcome(scheme, what, request.train_runs, episodes, seed, request.threshold))
    higher = bool(original.EXPERIMENT["performance"]["higher_is_better"])
    result = TuneResult(
        variant, chosen, fitted_to, samples, fitted, before, after, learning, nlp, time.perf_counter() - clock, higher
    )
    write_result(result, out)
    return result
