"""Saved policies: every run's learned action values beside its results, and the greedy agent they define.

``runs/run_001.policy.npz`` (written atomically just before ``run_001.npz``, so a finished run
always has its policy) holds, per learner m, ``values_m`` (float64[n_features, n_actions]:
SARSA weights or fuzzy rule values) and ``kind_m`` (the learner config's class), and for the
run: the scheme ``label``, the generated ``module`` that trained it, where that module was
found (``search_path``, a record only: code is never imported from it) and ``code``, the
fingerprint of the generated code (:func:`drlspec.experiments.package.code_fingerprint`).  Features, action tables and
parameters are not copied: they come from the generated module, and a policy whose
fingerprint or layout differs from the module's is refused (:class:`PolicyError`).

The greedy agent (:class:`GreedyAgent`) is the thesis's test: no exploration, no learning
(the fuzzy learner in its ``greedy_test`` mode); :func:`greedy_episode` runs one episode of it.
"""

from __future__ import annotations

import dataclasses
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

from drlspec.errors import DrlspecError
from drlspec.runtime.codes import OUTCOME_FAILURE, OUTCOME_SUCCESS, TIES
from drlspec.runtime.policy import greedy
from drlspec.runtime.reference import joint_action
from drlspec.runtime.registry import build_learner
from drlspec.runtime.tally import world_tally, world_terms

POLICY_FORMAT = 1
"""Version of the policy file layout."""


class PolicyError(DrlspecError):
    """A stored policy that is missing, damaged or made by other generated code; exit code 1."""


def policy_file(run_file: Path) -> Path:
    """The policy stored beside a run file: ``run_001.npz`` → ``run_001.policy.npz``."""
    return run_file.with_name(f"{run_file.stem}.policy.npz")


def policy_arrays(scheme: ModuleType, label: str, weights: tuple[np.ndarray, ...]) -> dict[str, Any]:
    """The arrays of a policy file for ``weights`` (one block per learner) learnt by ``scheme``."""
    from drlspec.experiments.package import code_fingerprint  # package imports the runner, which imports us

    arrays: dict[str, Any] = {
        "format": np.int64(POLICY_FORMAT),
        "label": np.str_(label),
        "module": np.str_(scheme.__name__),
        "search_path": np.str_(str(Path(str(scheme.__file__)).parents[len(scheme.__name__.split(".")) - 1])),
        "code": np.str_(code_fingerprint(scheme)),
        "n_learners": np.int64(len(weights)),
    }
    for m, (values, config) in enumerate(zip(weights, scheme.RUN.learners, strict=True)):
        arrays[f"values_{m}"] = np.asarray(values, dtype=np.float64)
        arrays[f"kind_{m}"] = np.str_(type(config).__name__)
    return arrays


def save_policy(path: Path, arrays: dict[str, Any]) -> None:
    """Write a policy file atomically (a reader never sees half of it)."""
    from drlspec.experiments.store import atomic_write

    atomic_write(path, lambda handle: np.savez(handle, **arrays), mode="wb")


@dataclass(frozen=True)
class StoredPolicy:
    """A policy file read back."""

    path: Path
    label: str
    module: str
    search_path: str
    code: str
    kinds: tuple[str, ...]
    values: tuple[np.ndarray, ...] = field(repr=False)


def load_policy(path: Path) -> StoredPolicy:
    """Read a policy file; a missing or damaged one is a :class:`PolicyError` saying what to do."""
    if not path.exists():
        run_file = path.with_name(path.name.replace(".policy.npz", ".npz"))
        raise PolicyError(
            f"{path}: no stored policy (the run was trained before drlspec saved policies); "
            f"delete {run_file} and `drlspec run` again to retrain it"
        )
    try:
        with np.load(path, allow_pickle=False) as data:
            if int(data["format"]) != POLICY_FORMAT:
                raise PolicyError(f"{path}: policy format {int(data['format'])}, expected {POLICY_FORMAT}")
            count = int(data["n_learners"])
            return StoredPolicy(
                path=path,
                label=str(data["label"]),
                module=str(data["module"]),
                search_path=str(data["search_path"]),
                code=str(data["code"]),
                kinds=tuple(str(data[f"kind_{m}"]) for m in range(count)),
                values=tuple(np.array(data[f"values_{m}"], dtype=np.float64) for m in range(count)),
            )
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile) as err:
        raise PolicyError(f"{path} is damaged ({type(err).__name__}); train the run again") from None


def import_trained_scheme(policy: StoredPolicy, spec: str | None = None) -> ModuleType:
    """The generated scheme module that trained ``policy``, checked against it.

    From drlspec's code cache, or generated again from ``spec`` (else the spec copy kept with the
    results): never from the folder the policy file names (:mod:`drlspec.experiments.trusted`).
    """
    from drlspec.experiments.trusted import trusted_scheme

    return trusted_scheme(policy, spec)


def check_policy(policy: StoredPolicy, scheme: ModuleType) -> None:
    """Refuse a policy learnt by other generated code, or whose learners do not fit the scheme's."""
    from drlspec.experiments.package import code_fingerprint

    if policy.code != code_fingerprint(scheme):
        raise PolicyError(
            f"{policy.path} is stale: it was learnt by other generated code than the spec's {policy.label} "
            "has now; train the scheme again (or use the spec it was trained with)"
        )
    configs = scheme.RUN.learners
    if len(configs) != len(policy.values):
        raise PolicyError(f"{policy.path}: {len(policy.values)} learners stored, the scheme has {len(configs)}")
    for m, (config, kind, values) in enumerate(zip(configs, policy.kinds, policy.values, strict=True)):
        shape = (config.features.n_features, config.n_actions)
        if kind != type(config).__name__ or values.shape != shape:
            raise PolicyError(
                f"{policy.path}: learner {m} is a {kind} of shape {values.shape}, "
                f"the scheme's is a {type(config).__name__} of shape {shape}"
            )


class GreedyAgent:
    """The scheme's learners with a stored policy's values, acting greedily and never learning."""

    def __init__(self, scheme: ModuleType, policy: StoredPolicy) -> None:
        check_policy(policy, scheme)
        self.run = scheme.RUN
        self.learners = [build_learner(_greedy_config(config), self.run) for config in self.run.learners]
        for learner, values in zip(self.learners, policy.values, strict=True):
            learner.load_values(values)
        self.n_action_dims = int(scheme.N_ACTION_DIMS)

    def actions(self, s: np.ndarray, rng: np.random.Generator) -> tuple[list[int], np.ndarray]:
        """Every learner's greedy action at ``s`` and the physical action vector they make."""
        observations = [learner.observe(s) for learner in self.learners]
        chosen = [_greedy_index(learner, obs, rng) for learner, obs in zip(self.learners, observations, strict=True)]
        return chosen, joint_action(self.learners, observations, chosen, self.n_action_dims)


def _greedy_config(config: Any) -> Any:
    """The fuzzy learner in its test mode (greedy blend at the current state); others unchanged."""
    return dataclasses.replace(config, greedy_test=True) if hasattr(config, "greedy_test") else config


def _greedy_index(learner: Any, obs: Any, rng: np.random.Generator) -> int:
    """argmax of Q(s, ·), ties broken as the learner's exploration breaks them."""
    q = learner.action_values(obs)
    ties = TIES[learner.config.exploration.ties]
    return int(greedy(q[None], 0, learner.n_actions, ties, rng))


@dataclass
class GreedyEpisode:
    """One greedy episode: returns per agent, steps, outcome bits, index terms, visited states."""

    returns: np.ndarray
    steps: int
    outcome: int
    terms: np.ndarray
    states: list[np.ndarray]
    actions: list[np.ndarray]


def greedy_episode(world: Any, agent: GreedyAgent, rng: np.random.Generator, *, record: bool = False) -> GreedyEpisode:
    """Run one episode of ``agent`` on ``world`` (at most the scheme's ``max_steps`` steps).

    With ``record`` the states s_0 … s_T and the executed actions are kept (for rendering).
    """
    s = np.zeros(int(world.N_STATE))
    world.reset(s, rng)
    tally = world_tally(world)
    returns = np.zeros(len(agent.learners))
    rewards = np.zeros(len(agent.learners))
    terms = np.zeros(world_terms(world))
    states, actions = ([s.copy()], []) if record else ([], [])
    for t in range(agent.run.max_steps):
        _, a = agent.actions(s, rng)
        s_next = np.zeros_like(s)
        world.step(s, a, rng, s_next)
        tally(s_next, terms)
        world.rewards(s, a, s_next, rewards)
        returns += rewards
        if record:
            states.append(s_next.copy())
            actions.append(a)
        outcome = OUTCOME_SUCCESS * bool(world.success(s_next)) + OUTCOME_FAILURE * bool(world.failure(s_next))
        s = s_next
        if outcome:
            return GreedyEpisode(returns, t + 1, outcome, terms, states, actions)
    return GreedyEpisode(returns, agent.run.max_steps, 0, terms, states, actions)
