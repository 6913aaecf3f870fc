"""Who influences whom in a spec's problem: its one-step dependency graph.

Nothing here runs the problem. Dependencies come from the expressions' free names
(equations), from casadi's structural Jacobian (kinematic chains), or from the
simulator catalogue's declared couplings.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import cached_property

from drlspec.envs.kinematics import tool_dependence
from drlspec.expr import free_names, parse
from drlspec.resolved.simulators import SIMULATORS
from drlspec.spec.models import Spec
from drlspec.spec.problem import EquationsDynamics, KinematicChainDynamics, SimulatorDynamics

Graph = dict[str, frozenset[str]]


def names_in(text: str | None) -> frozenset[str]:
    """Free names of an expression text (empty for ``None``)."""
    return free_names(parse(text)) if text else frozenset()


def _equations_step(dynamics: EquationsDynamics, state: Iterable[str]) -> tuple[Graph, Graph]:
    """Provenance of every state variable after one step, and of every local."""
    current: dict[str, frozenset[str]] = {name: frozenset({name}) for name in state}
    for step in dynamics.update:
        ((target, text),) = step.items()
        deps: set[str] = set()
        for name in names_in(text):
            deps |= current.get(name, frozenset({name}))
        current[target] = frozenset(deps)
    states = set(state)
    return (
        {name: deps for name, deps in current.items() if name in states},
        {name: deps for name, deps in current.items() if name not in states},
    )


@dataclass(frozen=True)
class ProblemGraph:
    """The one-step dependency structure of a spec's problem."""

    spec: Spec

    @cached_property
    def parameters(self) -> frozenset[str]:
        """Named constants."""
        return frozenset(self.spec.parameters)

    @cached_property
    def actions(self) -> frozenset[str]:
        """Action dimension names."""
        return frozenset(self.spec.actions.dimensions)

    @cached_property
    def outputs(self) -> frozenset[str]:
        """Quantities the dynamics provide besides the declared state (tool position, …)."""
        dynamics = self.spec.dynamics
        if isinstance(dynamics, KinematicChainDynamics):
            return frozenset(dynamics.tool)
        if isinstance(dynamics, SimulatorDynamics) and dynamics.name in SIMULATORS:
            return frozenset(SIMULATORS[dynamics.name].variables) - frozenset(self.spec.state)
        return frozenset()

    @cached_property
    def events(self) -> frozenset[str]:
        """Simulator outputs that flag an event (a goal), not a quantity to observe."""
        dynamics = self.spec.dynamics
        if isinstance(dynamics, SimulatorDynamics) and dynamics.name in SIMULATORS:
            return SIMULATORS[dynamics.name].events
        return frozenset()

    @cached_property
    def locals(self) -> frozenset[str]:
        """Intermediate names assigned inside equations dynamics."""
        dynamics = self.spec.dynamics
        if not isinstance(dynamics, EquationsDynamics):
            return frozenset()
        return frozenset(self._equations[1])

    @cached_property
    def variables(self) -> frozenset[str]:
        """State variables and dynamics outputs: what changes from step to step."""
        return frozenset(self.spec.state) | self.outputs

    @cached_property
    def _equations(self) -> tuple[Graph, Graph]:
        dynamics = self.spec.dynamics
        assert isinstance(dynamics, EquationsDynamics)
        return _equations_step(dynamics, self.spec.state)

    @cached_property
    def step(self) -> Graph:
        """For each variable, the variables and actions of step t its value at t+1 needs."""
        dynamics, keep = self.spec.dynamics, self.variables | self.actions
        if isinstance(dynamics, EquationsDynamics):
            graph = self._equations[0]
        elif isinstance(dynamics, KinematicChainDynamics):
            graph = {name: frozenset({name}) for name in self.spec.state}
            for joint, action in dynamics.actuation.items():
                graph[joint] = frozenset({joint, action})
        else:
            info = SIMULATORS.get(dynamics.name)
            depends = info.depends if info else {}
            graph = {name: depends.get(name, frozenset({name})) for name in self.variables}
        return {name: deps & keep for name, deps in graph.items()}

    @cached_property
    def instant(self) -> Graph:
        """Derived quantities and outputs, in terms of same-step variables."""
        graph: dict[str, frozenset[str]] = {}
        dynamics = self.spec.dynamics
        if isinstance(dynamics, KinematicChainDynamics):
            graph.update(tool_dependence(dynamics))
        for name, derived in self.spec.derived.items():
            graph[name] = names_in(derived.expr) - self.parameters
        return graph

    def expand(self, names: Iterable[str]) -> frozenset[str]:
        """Replace derived quantities by the variables and actions they are computed from."""
        result: set[str] = set()
        pending = list(names)
        seen: set[str] = set()
        while pending:
            name = pending.pop()
            if name in seen:
                continue
            seen.add(name)
            if name in self.instant:
                pending.extend(self.instant[name])
            elif name in self.variables or name in self.actions:
                result.add(name)
        return frozenset(result)

    def influenced_by(self, actions: Iterable[str]) -> frozenset[str]:
        """Variables (and derived quantities) that the given actions reach, over any horizon."""
        reached = set(actions)
        changed = True
        while changed:
            changed = False
            for name, deps in (*self.step.items(), *self.instant.items()):
                if name not in reached and deps & reached:
                    reached.add(name)
                    changed = True
        return frozenset(reached - set(actions))

    def relevance(self, names: Iterable[str]) -> dict[str, str | None]:
        """The variables needed to predict ``names``, each with the variable whose update reads it.

        ``None`` marks the variables ``names`` use directly; the rest is their backward
        closure through the one-step dynamics, in breadth-first order.
        """
        reasons: dict[str, str | None] = dict.fromkeys(self.ordered(self.expand(names) & self.variables))
        frontier = list(reasons)
        while frontier:
            name = frontier.pop(0)
            for dep in self.ordered(self.step.get(name, frozenset()) & self.variables):
                if dep not in reasons:
                    reasons[dep] = name
                    frontier.append(dep)
        return reasons

    def relevant_to(self, names: Iterable[str]) -> frozenset[str]:
        """The variables needed to predict ``names``: their backward closure through the dynamics."""
        return frozenset(self.relevance(names))

    def ordered(self, names: Iterable[str]) -> list[str]:
        """``names`` in the order the spec declares them (state, then outputs, then derived)."""
        order = [*self.spec.state, *sorted(self.outputs), *self.spec.derived]
        wanted = set(names)
        return [name for name in order if name in wanted]
