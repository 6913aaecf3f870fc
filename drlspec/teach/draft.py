"""What the walk-through has learned so far, and the spec document it becomes."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from drlspec.errors import Finding, SpecError
from drlspec.resolved import SpecView
from drlspec.spec.build import load_spec_text
from drlspec.spec.models import Spec
from drlspec.validate import check

DEFAULT_CORES = 7
"""RBF cores (or table cells) per variable until stage 4.5 says otherwise."""


@dataclass
class Draft:
    """Plain answers, one field per part of the spec; ``document()`` assembles them."""

    name: str = "problem"
    title: str = ""
    state: dict[str, dict[str, Any]] = field(default_factory=dict)
    parameters: dict[str, int | float] = field(default_factory=dict)
    reset: dict[str, str | int | float] = field(default_factory=dict)
    max_steps: int = 1000
    dimensions: dict[str, dict[str, Any]] = field(default_factory=dict)
    parallel: bool = True
    exclusive: dict[str, dict[str, dict[str, float]]] = field(default_factory=dict)
    update: list[dict[str, str]] = field(default_factory=list)
    agents: dict[str, dict[str, Any]] = field(default_factory=dict)
    common_goal: str = "True"
    goal_ends_episode: bool = True
    individual_goals: dict[str, str] = field(default_factory=dict)
    global_reward: str | None = None
    individual_rewards: dict[str, str] = field(default_factory=dict)
    model: dict[str, Any] = field(default_factory=dict)
    experiment: dict[str, Any] = field(default_factory=dict)

    @property
    def decentralized(self) -> bool:
        """More than one agent learns."""
        return len(self.agents) > 1

    @property
    def observable(self) -> list[str]:
        """State variables an agent may observe, in declaration order (asked before agents exist)."""
        return [name for name, var in self.state.items() if var.get("observable", True)]

    def state_of(self, agent: str) -> list[str]:
        """The variables ``agent`` observes, as the spec drafted so far resolves them."""
        return self.view().state_of(agent)

    def observed(self) -> list[str]:
        """Every variable some agent observes, in declaration order."""
        wanted = {var for agent in self.agents for var in self.state_of(agent)}
        return [name for name in self.state if name in wanted]

    def document(self) -> dict[str, Any]:
        """The spec as plain data, in the order a person would write it."""
        problem: dict[str, Any] = {"name": self.name}
        if self.title:
            problem["title"] = self.title
        problem["source"] = "written with `drlspec teach`"
        problem["max_steps"] = self.max_steps
        problem["reset"] = dict(self.reset)
        if self.goal_ends_episode:
            problem["terminal"] = {"success": self.common_goal}
        doc: dict[str, Any] = {"drlspec": 1, "problem": problem}
        if self.parameters:
            doc["parameters"] = dict(self.parameters)
        doc["state"] = {name: dict(var) for name, var in self.state.items()}
        doc["dynamics"] = {"kind": "equations", "update": [dict(s) for s in self.update]}
        actions: dict[str, Any] = {"parallel": self.parallel, "dimensions": self.dimensions}
        if self.exclusive:
            actions["exclusive"] = self.exclusive
        doc["actions"] = actions
        goals: dict[str, Any] = {"common": self.common_goal}
        if self.individual_goals:
            goals["individual"] = dict(self.individual_goals)
        doc["goals"] = goals
        rewards: dict[str, Any] = {}
        if self.global_reward is not None:
            rewards["global"] = self.global_reward
        if self.individual_rewards:
            rewards["individual"] = dict(self.individual_rewards)
        doc["rewards"] = rewards
        doc["agents"] = {name: self._agent(name) for name in self.agents}
        doc["model"] = self.model or self.default_model()
        doc["experiment"] = self.experiment or {
            "runs": 25,
            "episodes": 200,
            "seed": 0,
            "performance": {"kind": "return"},
        }
        return doc

    def _agent(self, name: str) -> dict[str, Any]:
        agent = self.agents[name]
        result: dict[str, Any] = {"controls": list(agent["controls"])}
        if agent.get("actions", "product") != "product":
            result["actions"] = agent["actions"]
        result["state"] = agent.get("state", "joint")
        result["reward"] = "individual" if name in self.individual_rewards else "global"
        result["goal"] = "individual" if name in self.individual_goals else "common"
        return result

    def default_model(self) -> dict[str, Any]:
        """A placeholder stage-4.5 model, used for drafts before that stage is answered."""
        return {
            "algorithm": "sarsa_lambda",
            "features": {"kind": "rbf", "cores": dict.fromkeys(self.state, DEFAULT_CORES)},
            "exploration": {"kind": "epsilon_greedy", "epsilon": 0.1},
            "learning": {"alpha": 0.1, "gamma": 0.99, "lambda": 0.9},
        }

    def spec(self) -> Spec:
        """The draft as a checked spec object (raises pydantic's error if it is malformed)."""
        return Spec.model_validate(self.document())

    def view(self) -> SpecView:
        """The draft resolved: who controls, observes and is rewarded by what, and who influences whom."""
        return SpecView(self.spec())

    def findings(self, text: str, file: str) -> list[Finding]:
        """Every validator finding for the YAML ``text`` of this draft."""
        try:
            return check(load_spec_text(text, file))
        except SpecError as err:
            return err.findings
