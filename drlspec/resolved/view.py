"""Who controls, observes and is rewarded by what: a spec with its choices resolved.

A spec leaves much implicit: ``state: joint`` means every observable quantity, an agent
without ``reward`` uses its individual reward when one is declared, a model key an agent
does not override comes from the shared model. :class:`SpecView` answers those questions
once, for the validator, the code generator and the walk-through alike.
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import cached_property

from drlspec.resolved.graph import ProblemGraph
from drlspec.spec.build import LoadedSpec
from drlspec.spec.learning import Model
from drlspec.spec.merge import Path
from drlspec.spec.models import Spec


class SpecView:
    """The resolved meaning of a checked spec (or a variant of it)."""

    def __init__(self, spec: Spec):
        self.spec = spec

    @cached_property
    def graph(self) -> ProblemGraph:
        """The dependency structure of the problem."""
        return ProblemGraph(self.spec)

    @property
    def is_decentralized(self) -> bool:
        """More than one agent learns."""
        return len(self.spec.agents) > 1

    def owner_of(self, dimension: str) -> str:
        """The agent that controls an action dimension."""
        return next(name for name, agent in self.spec.agents.items() if dimension in agent.controls)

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

    def computed_from(self, names: Iterable[str]) -> set[str]:
        """Names that the given derived quantities (and outputs) are, transitively, computed from."""
        instant = self.graph.instant
        found: set[str] = set()
        pending = [name for name in names if name in instant]
        while pending:
            for dep in instant.get(pending.pop(), frozenset()):
                if dep not in found:
                    found.add(dep)
                    pending.append(dep)
        return found

    def unseen(self, agent: str, names: Iterable[str], state: list[str] | None = None) -> tuple[list[str], list[str]]:
        """Of the quantities ``names`` (say, a reward's), those ``agent`` does not observe.

        Returns ``(blind, influenced)``: the ones it neither observes nor changes with its
        actions, and the ones it changes but does not observe. ``state`` defaults to the
        agent's declared state. Event flags and quantities computed only from observed
        variables count as seen.
        """
        graph = self.graph
        observed_names = self.state_of(agent) if state is None else state
        observed = set(observed_names) | self.computed_from(observed_names)
        controlled = graph.influenced_by(self.spec.agents[agent].controls)
        blind: list[str] = []
        influenced: list[str] = []
        candidates = set(names) & (graph.variables | set(self.spec.derived))
        for name in sorted(candidates - graph.events):
            if name in observed or (name in graph.instant and graph.expand([name]) <= observed):
                continue
            (influenced if name in controlled else blind).append(name)
        return blind, influenced


class ResolvedSpec(SpecView):
    """A loaded spec resolved: the view above plus each agent's effective stage-4.5 model."""

    def __init__(self, loaded: LoadedSpec):
        super().__init__(loaded.spec)
        self.loaded = loaded

    @property
    def models(self) -> dict[str, Model]:
        """Each agent's effective stage-4.5 model."""
        return self.loaded.models

    def model_path(self, agent: str, *keys: str) -> Path:
        """The path of a model key: the agent's override if it sets it, else the shared model."""
        node: object = self.spec.agents[agent].model
        for key in keys:
            if not isinstance(node, dict) or key not in node:
                return ("model", *keys)
            node = node[key]
        return ("agents", agent, "model", *keys)
