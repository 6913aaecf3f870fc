"""``drlspec tune-source``: a linear source's gains fitted with casadi, and what the fit does (beyond the thesis).

The thesis hand-tuned its linear sources.  Two fits, both casadi NLPs solved with IPOPT:

* ``--method policy`` (here): a saved policy (a trained run's ``run_NNN.policy.npz``) is run
  greedily on the variant's world; at every visited state each linear source dimension is fitted by
  least squares to the action the policy executes there: ``offset + Σ K_j·x_j ≈ a`` over the
  source's own (clipped) inputs;
* ``--method rollouts`` (:mod:`drlspec.transfer.tune_rollout`): no policy; the gains minimise a
  smooth surrogate of the performance index over short rollouts of a smooth symbolic world.

The tuned gains are written into a copy of the spec (``<out>/<variant>/tuned_spec.yaml``), whose code
is generated like any spec's; the source is evaluated alone before and after
(:mod:`drlspec.experiments.source_eval`), and with ``train_runs`` the variant is trained from both
sources to show what the tuned source does to CoSh/NeASh learning.
"""

from __future__ import annotations

import copy
from dataclasses import asdict, dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any

import casadi
import numpy as np
import yaml

from drlspec.codegen.env_plan import vector_layout
from drlspec.errors import UsageError
from drlspec.experiments.metrics import episode_columns
from drlspec.experiments.policies import GreedyAgent, greedy_episode, import_trained_scheme, load_policy
from drlspec.experiments.source_eval import SourceEvaluation, stacked
from drlspec.experiments.store import atomic_write, write_json
from drlspec.experiments.summary import ThresholdRule, final_window, first_episode
from drlspec.resolved import ResolvedSpec
from drlspec.resolved import variable_ranges as declared_ranges
from drlspec.runtime.api import run_one
from drlspec.runtime.results import run_seed
from drlspec.spec.build import LoadedSpec
from drlspec.spec.transfer import LinearSource, Transfer
from drlspec.transfer.source import action_limits


@dataclass(frozen=True)
class FittedDimension:
    """One action dimension's linear source before and after the fit."""

    agent: str
    dimension: str
    inputs: list[str]
    gains_before: list[float]
    offset_before: float
    gains_after: list[float]
    offset_after: float
    rms_before: float | None = None
    rms_after: float | None = None
    """Root-mean-square difference of the (clipped) source to the policy's actions over the visited states
    (``--method policy`` only)."""


@dataclass(frozen=True)
class LearningOutcome:
    """The variant trained from one source: its final-window index and time to threshold (run-mean curve)."""

    source: str
    """``original`` or ``tuned``."""
    runs: int
    episodes: int
    window: float
    """The spec's final window (fraction of the last episodes)."""
    final: float
    final_se: float
    """Standard error of the final-window index over runs."""
    threshold: float | None
    episodes_to_threshold: int | None
    """First episode whose run-mean index reaches the threshold (``None``: never)."""

    def text(self, label: str, index: str) -> str:
        """One line for the terminal."""
        reached = "never" if self.episodes_to_threshold is None else f"episode {self.episodes_to_threshold}"
        at = f"; {index} reaches {self.threshold:g} at {reached}" if self.threshold is not None else ""
        return (
            f"  {label} trained from the {self.source} source ({self.runs} × {self.episodes}): "
            f"final {index} (last {100 * self.window:g} %) {self.final:.2f} ± {self.final_se:.2f}{at}"
        )


@dataclass(frozen=True)
class TuneResult:
    """What ``tuned.json`` holds."""

    label: str
    method: str
    """``policy`` (least squares to a saved policy) or ``rollouts`` (NLP over short rollouts)."""
    fitted_to: str
    """What the gains were fitted to, in words."""
    samples: int
    """Visited states (policy) or start states (rollouts) the fit used."""
    fitted: list[FittedDimension]
    before: SourceEvaluation
    after: SourceEvaluation
    learning: list[LearningOutcome]
    """The variant trained from the original and from the tuned source (if asked)."""
    nlp: dict[str, float | int | str] = field(default_factory=dict)
    """``--method rollouts``: the surrogate before/after, IPOPT's status and iterations, seconds."""
    seconds: float = 0.0
    """Wall time of the whole command."""
    higher_is_better: bool = False
    """The index's direction (the spec's experiment.performance)."""

    def text(self) -> str:
        """Lines for the terminal."""
        lines = [f"{self.label}: linear source fitted to {self.fitted_to}"]
        for f in self.fitted:
            before = ", ".join(f"{g:g}" for g in f.gains_before)
            after = ", ".join(f"{g:.4g}" for g in f.gains_after)
            rms = "" if f.rms_before is None else f"; rms to the policy {f.rms_before:.2f} → {f.rms_after:.2f}"
            lines.append(
                f"  {f.dimension} ({f.agent}) on [{', '.join(f.inputs)}]: gains [{before}] + {f.offset_before:g} → "
                f"[{after}] + {f.offset_after:.4g}{rms}"
            )
        if self.nlp:
            lines.append(
                f"  NLP surrogate {self.before.index} {self.nlp['surrogate_before']:.2f} → "
                f"{self.nlp['surrogate_after']:.2f} (IPOPT {self.nlp['status']}, {self.nlp['iterations']} iterations, "
                f"{self.nlp['seconds']:.1f} s)"
            )
        lines.append(f"  source alone: {self.before.index} {self.before.value:.2f} → {self.after.value:.2f}")
        lines.extend(outcome.text(self.label, self.before.index) for outcome in self.learning)
        if not self.improved():
            lines.append(f"  the tuned source does not improve the true {self.before.index} of the source alone")
        lines.append(f"  ({self.seconds:.1f} s)")
        return "\n".join(lines)

    def improved(self) -> bool:
        """Whether the tuned source alone scores better than the original (in the index's direction)."""
        if self.higher_is_better:
            return self.after.value > self.before.value
        return self.after.value < self.before.value


def linear_sources(loaded: LoadedSpec) -> dict[str, tuple[str, LinearSource]]:
    """Per controlled dimension: (agent, its linear source); refuses sources without gains."""
    ctx = ResolvedSpec(loaded)
    found: dict[str, tuple[str, LinearSource]] = {}
    for agent, model in ctx.models.items():
        if not isinstance(model.transfer, Transfer):
            raise UsageError(f"{loaded.variant}: {agent} has no transfer source to tune")
        if not isinstance(model.transfer.source, LinearSource):
            raise UsageError(f"{loaded.variant}: {agent}'s source is not linear; only linear sources have gains to fit")
        for dim in ctx.spec.agents[agent].controls:
            found[dim] = (agent, model.transfer.source)
    return found


def visited(scheme: ModuleType, policy_path: Path, episodes: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """States the saved policy visits greedily on ``scheme``'s world, and the joint action it executes there."""
    policy = load_policy(policy_path)
    agent = GreedyAgent(import_trained_scheme(policy), policy)
    if agent.n_action_dims != int(scheme.N_ACTION_DIMS):
        raise UsageError(f"{policy_path} acts on {agent.n_action_dims} action dimensions, the variant on others")
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))
    states = [s for _ in range(episodes) for s in greedy_episode(scheme, agent, rng, record=True).states[:-1]]
    actions = [agent.actions(s, rng)[1] for s in states]
    return np.array(states), np.array(actions)


def fit_linear(x: np.ndarray, target: np.ndarray) -> tuple[np.ndarray, float]:
    """Least-squares gains and offset of ``offset + x·K ≈ target`` (casadi Opti, IPOPT)."""
    opti = casadi.Opti()
    gains, offset = opti.variable(x.shape[1]), opti.variable()
    residual = casadi.mtimes(casadi.DM(x), gains) + offset - casadi.DM(target)
    opti.minimize(casadi.sumsqr(residual) + 1e-9 * casadi.sumsqr(gains))
    opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "sb": "yes"})
    solution = opti.solve()
    return np.atleast_1d(np.array(solution.value(gains), dtype=float)), float(solution.value(offset))


def _inputs(loaded: LoadedSpec, source: LinearSource, states: np.ndarray, clip: bool) -> np.ndarray:
    layout, ranges = vector_layout(loaded), declared_ranges(loaded.spec)
    columns = []
    for name in source.inputs:
        column = states[:, layout.index(name)]
        if clip and name in ranges:
            column = np.clip(column, *ranges[name])
        columns.append(column)
    return np.stack(columns, axis=1)


def fit_sources(loaded: LoadedSpec, states: np.ndarray, actions: np.ndarray) -> list[FittedDimension]:
    """Every linear source dimension fitted to the policy's actions at the visited states."""
    transfer = ResolvedSpec(loaded).models[next(iter(loaded.spec.agents))].transfer
    clip = isinstance(transfer, Transfer) and transfer.clip_inputs
    dims = list(loaded.spec.actions.dimensions)
    low, high = action_limits(ResolvedSpec(loaded))
    fitted = []
    for dim, (agent, source) in linear_sources(loaded).items():
        j = dims.index(dim)
        x, target = _inputs(loaded, source, states, clip), actions[:, j]
        before_gains, before_offset = np.array(source.gains[dim], dtype=float), float(source.offset.get(dim, 0.0))
        gains, offset = fit_linear(x, target)

        def rms(k: np.ndarray, b: float, j: int = j, x: np.ndarray = x, target: np.ndarray = target) -> float:
            return float(np.sqrt(np.mean((np.clip(x @ k + b, low[j], high[j]) - target) ** 2)))

        fitted.append(
            FittedDimension(
                agent,
                dim,
                list(source.inputs),
                before_gains.tolist(),
                before_offset,
                gains.tolist(),
                offset,
                rms(before_gains, before_offset),
                rms(gains, offset),
            )
        )
    return fitted


def tuned_spec_data(data: dict[str, Any], variant: str, fitted: list[FittedDimension]) -> dict[str, Any]:
    """The spec's data with the variant's linear sources replaced by the fitted ones."""
    tuned = copy.deepcopy(data)
    # A YAML anchor may share the overrides with other variants: only this variant's copy changes.
    tuned["variants"][variant] = copy.deepcopy(tuned["variants"][variant])
    agents = tuned["variants"][variant].setdefault("overrides", {}).setdefault("agents", {})
    for agent in {f.agent for f in fitted}:
        mine = [f for f in fitted if f.agent == agent]
        source = {
            "kind": "linear",
            "inputs": mine[0].inputs,
            "gains": {f.dimension: [round(g, 6) for g in f.gains_after] for f in mine},
        }
        offsets = {f.dimension: round(f.offset_after, 6) for f in mine if f.offset_after}
        if offsets:
            source["offset"] = offsets
        node = agents.setdefault(agent, {}) or {}
        agents[agent] = node
        node.setdefault("model", {}).setdefault("transfer", {})["source"] = source
    return tuned


def learning_outcome(
    scheme: ModuleType, source: str, runs: int, episodes: int, seed: int, threshold: float | None = None
) -> LearningOutcome:
    """The variant trained ``runs`` times (seeded as ``drlspec run`` seeds them): final window and time to threshold.

    ``threshold`` defaults to the spec's ``experiment.performance.threshold``.
    """
    label = str(scheme.LABEL)
    results = [run_one(scheme, scheme.RUN, episodes, run_seed(seed, label, i)) for i in range(runs)]
    returns, steps = np.stack([r.returns for r in results]), np.stack([r.steps for r in results])
    outcomes, terms = stacked([r.outcomes for r in results]), stacked([r.terms for r in results])
    performance = scheme.EXPERIMENT["performance"]
    values = episode_columns(scheme, returns, steps, outcomes, terms)[performance["name"]]
    window = float(scheme.EXPERIMENT["final_window"])
    finals = values[:, final_window(episodes, window)].mean(axis=1)
    level = performance.get("threshold") if threshold is None else threshold
    reached = None
    if level is not None:
        rule = ThresholdRule(bool(performance.get("threshold_strict")), int(performance.get("threshold_count") or 1))
        reached = first_episode(values.mean(axis=0), float(level), bool(performance["higher_is_better"]), rule)
    se = float(finals.std(ddof=1) / np.sqrt(runs)) if runs > 1 else 0.0
    return LearningOutcome(source, runs, episodes, window, float(finals.mean()), se, level, reached)


def write_tuned_spec(out: Path, label: str, tuned: dict[str, Any]) -> Path:
    """``<out>/<label>/tuned_spec.yaml``: the spec with the fitted source (returned)."""
    spec = out / label / "tuned_spec.yaml"
    text = yaml.safe_dump(tuned, sort_keys=False, allow_unicode=True)
    atomic_write(spec, lambda handle: handle.write(text))
    return spec


def write_result(result: TuneResult, out: Path) -> None:
    """``<out>/<variant>/tuned.json``."""
    write_json(out / result.label / "tuned.json", asdict(result))


__all__ = [
    "FittedDimension",
    "LearningOutcome",
    "TuneResult",
    "fit_linear",
    "fit_sources",
    "learning_outcome",
    "linear_sources",
    "tuned_spec_data",
    "visited",
    "write_result",
    "write_tuned_spec",
]
