"""The rule registry, the per-spec context rules read, and the runner that locates findings."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from functools import cached_property

from drlspec.errors import Finding, Severity
from drlspec.spec.build import LoadedSpec
from drlspec.spec.learning import Model
from drlspec.spec.merge import Path, dotted
from drlspec.spec.models import Spec
from drlspec.validate.analysis import ProblemGraph


@dataclass(frozen=True)
class Issue:
    """What a rule found, before it is located in the file."""

    severity: Severity
    path: Path
    message: str
    at_key: bool = False


def error(path: Path, message: str, *, at_key: bool = False) -> Issue:
    """An issue that makes the spec invalid."""
    return Issue("error", path, message, at_key)


def warning(path: Path, message: str) -> Issue:
    """An issue worth the user's attention that does not block anything."""
    return Issue("warning", path, message)


def info(path: Path, message: str) -> Issue:
    """A conclusion of the analysis (propositions, inferred subsets, resources)."""
    return Issue("info", path, message)


@dataclass(frozen=True)
class Context:
    """Everything a rule may look at: the loaded spec, its agents' models and its graph."""

    loaded: LoadedSpec

    @property
    def spec(self) -> Spec:
        """The validated spec."""
        return self.loaded.spec

    @property
    def models(self) -> dict[str, Model]:
        """Each agent's effective stage-4.5 model."""
        return self.loaded.models

    @cached_property
    def graph(self) -> ProblemGraph:
        """The dependency structure of the problem."""
        return ProblemGraph(self.spec)

    def reward_of(self, agent: str) -> tuple[Path, str | None]:
        """Where the reward an agent learns from is declared, and its text."""
        choice = self.spec.agents[agent].reward
        individual = self.spec.rewards.individual
        if choice == "individual" or (choice is None and agent in individual):
            return ("rewards", "individual", agent), individual.get(agent)
        return ("rewards", "global"), self.spec.rewards.global_

    def goal_of(self, agent: str) -> tuple[Path, str | None]:
        """Where the goal an agent pursues is declared, and its text."""
        choice = self.spec.agents[agent].goal
        individual = self.spec.goals.individual
        if choice == "individual" or (choice is None and agent in individual):
            return ("goals", "individual", agent), individual.get(agent)
        return ("goals", "common"), self.spec.goals.common

    def joint_state(self) -> list[str]:
        """Every observable state variable and derived quantity: the joint state vector."""
        observable = [name for name, var in self.spec.state.items() if var.observable]
        return observable + [name for name, derived in self.spec.derived.items() if derived.observable]

    def state_of(self, agent: str) -> list[str]:
        """The variables an agent observes (``joint`` = the joint state vector)."""
        state = self.spec.agents[agent].state
        return self.joint_state() if state == "joint" else list(state)

    def model_path(self, agent: str, *keys: str) -> Path:
        """The path of a model key: the agent's override if it sets it, else the shared model."""
        node: object = self.spec.agents[agent].model
        for key in keys:
            if not isinstance(node, dict) or key not in node:
                return ("model", *keys)
            node = node[key]
        return ("agents", agent, "model", *keys)

    @property
    def is_decentralized(self) -> bool:
        """More than one agent learns."""
        return len(self.spec.agents) > 1


RuleFunction = Callable[[Context], Iterable[Issue]]


@dataclass(frozen=True)
class Rule:
    """A named check of one methodology stage."""

    id: str
    stage: str
    check: RuleFunction


RULES: list[Rule] = []


def rule(rule_id: str, stage: str) -> Callable[[RuleFunction], RuleFunction]:
    """Register ``check`` under the stable id ``rule_id`` for the stage it belongs to."""

    def register(check: RuleFunction) -> RuleFunction:
        RULES.append(Rule(rule_id, stage, check))
        return check

    return register


def run_rules(loaded: LoadedSpec, rules: Iterable[Rule] | None = None) -> Iterator[Finding]:
    """Every finding of every rule, located in the spec's file."""
    context = Context(loaded)
    for current in rules if rules is not None else RULES:
        for issue in current.check(context):
            finding = Finding(current.id, issue.severity, dotted(issue.path), issue.message)
            yield loaded.source.place(finding, issue.path, key=issue.at_key)
