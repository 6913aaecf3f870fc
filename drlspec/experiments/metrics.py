"""Per-episode performance indices of a scheme's runs: the spec's index first, then its companions.

Kinds (``experiment.performance.kind``):

* ``return`` — the mean of the agents' returns (``mean_over_agents``) or the first agent's
  (``global``); ``steps`` — the episode length;
* ``success_rate`` — 100 if the episode's last state passes the success test, else 0 (so the
  mean over episodes is a % of successes). Success wins when the failure test fires on the
  same step (the pushing goal step, where the ball is below y = 0);
* ``simulator`` — an index the simulator computes from the episode's outcome, length and the
  terms its ``tally`` recorded (the dribbling fitness F with %SFmax and %TFS).
"""

from __future__ import annotations

from types import ModuleType

import numpy as np

from drlspec.errors import UsageError
from drlspec.experiments.summary import ThresholdRule, trailing_mean
from drlspec.runtime.codes import OUTCOME_SUCCESS


def _needed(array: np.ndarray | None, what: str, kind: str) -> np.ndarray:
    if array is None:
        raise UsageError(f"the {kind!r} performance index needs each episode's {what}, which these runs lack")
    return array


def episode_columns(
    scheme: ModuleType,
    returns: np.ndarray,
    steps: np.ndarray,
    outcomes: np.ndarray | None = None,
    terms: np.ndarray | None = None,
) -> dict[str, np.ndarray]:
    """(runs × episodes) arrays by column name; the first is the spec's performance index."""
    index = scheme.EXPERIMENT["performance"]
    kind, name = index["kind"], index["name"]
    if kind == "steps":
        return {name: steps.astype(np.float64)}
    if kind == "return":
        return {name: returns.mean(axis=2) if index["aggregate"] == "mean_over_agents" else returns[..., 0]}
    ends = _needed(outcomes, "outcome", kind)
    if kind == "success_rate":
        return {name: 100.0 * ((ends & OUTCOME_SUCCESS) != 0), "steps": steps.astype(np.float64)}
    if kind != "simulator" or not hasattr(scheme, "episode_indices"):
        raise UsageError(f"the {kind!r} performance index is not computed by this scheme's world")
    columns = scheme.episode_indices(ends, steps, _needed(terms, "index terms", kind))
    if name not in columns:
        raise UsageError(f"the simulator computes {', '.join(columns)}, not {name!r}")
    return {name: columns[name], **{k: v for k, v in columns.items() if k != name}, "steps": steps.astype(np.float64)}


def whole_run_mean(performance: np.ndarray) -> tuple[float, float]:
    """Mean and SE over runs of each run's mean over all its episodes (pushing: cumulative % at the end)."""
    per_run = performance.mean(axis=1)
    sem = per_run.std(ddof=1) / np.sqrt(per_run.size) if per_run.size > 1 else 0.0
    return float(per_run.mean()), float(sem)


def run_curves(performance: np.ndarray, index: dict) -> np.ndarray:
    """Each run's curve: the index's trailing mean over ``curve_window`` episodes, else the values themselves."""
    window = index.get("curve_window")
    return performance if window is None else trailing_mean(performance, int(window))


def threshold_rule(index: dict) -> ThresholdRule:
    """What reaching the index's threshold means (``threshold_strict``, ``threshold_count``)."""
    return ThresholdRule(bool(index.get("threshold_strict", False)), int(index.get("threshold_count", 1)))
