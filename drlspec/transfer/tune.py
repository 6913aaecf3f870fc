"""``drlspec tune-source``: fit a linear source's gains to a saved policy's greedy actions (beyond the thesis).

The thesis hand-tuned its linear sources.  Here the saved policy (a trained run's
``run_NNN.policy.npz``) is run greedily on the variant's world; at every visited state each linear
source dimension is fitted by least squares (casadi ``Opti``, solved with IPOPT) to the action the
policy executes there: ``offset + Σ K_j·x_j ≈ a`` over the source's own (clipped) inputs.  The
tuned gains are written into a copy of the spec (``<out>/<variant>/tuned_spec.yaml``), whose code
is generated like any spec's; the source is evaluated alone before and after
(:mod:`drlspec.experiments.source_eval`), and with ``train_runs`` the variant is trained from both
sources to show what the tuned source does to CoSh/NeASh learning.
"""

from __future__ import annotations

import copy
from dataclasses import asdict, dataclass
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
from drlspec.experiments.store import write_json
from drlspec.experiments.summary import final_window
from drlspec.resolved import ResolvedSpec
from drlspec.resolved import variable_ranges as declared_ranges
from drlspec.runtime.api import run_one
from drlspec.runtime.results import run_seed
from drlspec.spec.build import LoadedSpec
from drlspec.spec.learning import LinearSource, Transfer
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
    rms_before: float
    rms_after: float
    """Root-mean-square difference of the (clipped) source to the policy's actions over the visited states."""


@dataclass(frozen=True)
class TuneResult:
    """What ``tuned.json`` holds."""

    label: str
    policy: str
    samples: int
    fitted: list[FittedDimension]
    before: SourceEvaluation
    after: SourceEvaluation
    learning: dict[str, float]
    """Final-window index of the variant trained from the original and from the tuned source (if asked)."""

    def text(self) -> str:
        """Lines for the terminal."""
        lines = [f"{self.label}: linear source fitted to {self.policy} over {self.samples} visited states"]
        for f in self.fitted:
            before = ", ".join(f"{g:g}" for g in f.gains_before)
            after = ", ".join(f"{g:.4g}" for g in f.gains_after)
            lines.append(
                f"  {f.dimension} ({f.agent}) on [{', '.join(f.inputs)}]: gains [{before}] + {f.offset_before:g} → "
                f"[{after}] + {f.offset_after:.4g}; rms to the policy {f.rms_before:.2f} → {f.rms_after:.2f}"
            )
        lines.append(f"  source alone: {self.before.index} {self.before.value:.2f} → {self.after.value:.2f}")
        for name, value in self.learning.items():
            lines.append(f"  {name}: {value:.2f}")
        return "\n".join(lines)


def _linear_sources(loaded: LoadedSpec) -> dict[str, tuple[str, LinearSource]]:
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
    for dim, (agent, source) in _linear_sources(loaded).items():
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
    agents = tuned["variants"][variant].setdefault("overrides", {}).setdefault("agents", {})
    for agent in {f.agent for f in fitted}:
        mine = [f for f in fitted if f.agent == agent]
        source = {
            "kind": "linear",
            "inputs": mine[0].inputs,
            "gains": {f.dimension: [round(g, 6) for g in f.gains_after] for f in mine},
            "offset": {f.dimension: round(f.offset_after, 6) for f in mine},
        }
        node = agents.setdefault(agent, {}) or {}
        agents[agent] = node
        node.setdefault("model", {}).setdefault("transfer", {})["source"] = source
    return tuned


def learning_index(scheme: ModuleType, label: str, runs: int, episodes: int, seed: int) -> float:
    """The variant's final-window index, mean over ``runs`` runs seeded as ``drlspec run`` seeds them."""
    results = [run_one(scheme, scheme.RUN, episodes, run_seed(seed, label, i)) for i in range(runs)]
    returns, steps = np.stack([r.returns for r in results]), np.stack([r.steps for r in results])
    outcomes, terms = stacked([r.outcomes for r in results]), stacked([r.terms for r in results])
    values = episode_columns(scheme, returns, steps, outcomes, terms)[scheme.EXPERIMENT["performance"]["name"]]
    return float(values[:, final_window(episodes, scheme.EXPERIMENT["final_window"])].mean())


def write_tuned_spec(out: Path, label: str, tuned: dict[str, Any]) -> Path:
    """``<out>/<label>/tuned_spec.yaml``: the spec with the fitted source (returned)."""
    folder = out / label
    folder.mkdir(parents=True, exist_ok=True)
    spec = folder / "tuned_spec.yaml"
    spec.write_text(yaml.safe_dump(tuned, sort_keys=False, allow_unicode=True), encoding="utf-8")
    return spec


def write_result(result: TuneResult, out: Path) -> None:
    """``<out>/<variant>/tuned.json``."""
    write_json(out / result.label / "tuned.json", asdict(result))


__all__ = [
    "FittedDimension",
    "TuneResult",
    "fit_linear",
    "fit_sources",
    "tuned_spec_data",
    "visited",
    "write_result",
    "write_tuned_spec",
]
