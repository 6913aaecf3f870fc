"""Propositions 1 and 2 of the methodology, and the reward-observability rule."""

from __future__ import annotations

from collections.abc import Iterator

from drlspec.resolved import ResolvedSpec, names_in
from drlspec.validate.core import Issue, error, info, rule, warning


def _listing(names: list[str] | set[str] | frozenset[str]) -> str:
    return ", ".join(sorted(names)) if isinstance(names, set | frozenset) else ", ".join(names)


@rule("prop1-parallel-actions", "4.1")
def parallel_actions(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Proposition 1: M ≥ 2 action dimensions that act in parallel make a problem decentralizable."""
    dims = list(ctx.spec.actions.dimensions)
    parallel = ctx.spec.actions.parallel and len(dims) >= 2
    if not ctx.is_decentralized:
        verdict = "holds" if parallel else "does not hold"
        yield info(("actions",), f"Proposition 1 {verdict} for the action space ({_listing(dims)})")
        return
    if len(dims) < 2:
        yield error(
            ("actions", "dimensions"),
            (
                f"Proposition 1 fails: the action space has a single dimension ('{dims[0]}'), which "
                "cannot be split into parallel agents; a DRL model needs M ≥ 2 action dimensions "
                "that act in the same step. Use one centralized agent instead"
            ),
        )
    elif not ctx.spec.actions.parallel:
        yield error(
            ("actions", "parallel"),
            (
                f"Proposition 1 fails: the actions {_listing(dims)} are mutually exclusive (only one "
                "can act per step), so they cannot be learned by agents acting in parallel; declare "
                "dimensions that act together (as the 9-action 3DMC does) or use one centralized agent"
            ),
        )
    else:
        yield info(
            ("actions",),
            (
                f"Proposition 1 holds: M = {len(dims)} action dimensions ({_listing(dims)}) act in "
                f"parallel, so the problem is decentralizable into {len(ctx.spec.agents)} agents"
            ),
        )
    for name, agent in ctx.spec.agents.items():
        if agent.actions != "product":
            yield error(
                ("agents", name, "actions"),
                (
                    f"a DRL agent cannot choose from the mutually exclusive set '{agent.actions}': "
                    "Proposition 1 requires each agent to act on its own dimension in parallel"
                ),
            )


@rule("prop1-decentralized-scheme", "4.1")
def decentralized_scheme(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Proposition 1: a variant declared decentralized needs M ≥ 2 agents acting in parallel."""
    variant, info_ = ctx.loaded.variant, ctx.loaded.variant_info
    if variant is None or info_ is None or info_.scheme != "decentralized":
        return
    if info_.joint_actions != "product":
        yield error(
            ("variants", variant, "joint_actions"),
            "joint_actions picks the action set of the derived centralized agent, so it needs scheme: centralized",
        )
    if ctx.is_decentralized:
        return
    dims = list(ctx.spec.actions.dimensions)
    yield error(
        ("variants", variant, "scheme"),
        (
            f"Proposition 1: a decentralized scheme needs M ≥ 2 agents acting on parallel action "
            f"dimensions, but this variant has one agent over {len(dims)} dimension(s) ({_listing(dims)}): "
            "declare scheme: centralized (the default scheme is decentralized)"
        ),
    )


@rule("prop1-one-agent-per-dimension", "4.1")
def one_agent_per_dimension(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Every action dimension is controlled by exactly one agent."""
    owners: dict[str, list[str]] = {dim: [] for dim in ctx.spec.actions.dimensions}
    for name, agent in ctx.spec.agents.items():
        for dim in agent.controls:
            owners.setdefault(dim, []).append(name)
    for dim, agents in owners.items():
        if not agents:
            yield error(("actions", "dimensions", dim), f"no agent controls '{dim}'", at_key=True)
        elif len(agents) > 1:
            yield error(
                ("agents", agents[1], "controls"),
                (
                    f"'{dim}' is controlled by {' and '.join(agents)}; each action dimension must "
                    "be controlled by exactly one agent"
                ),
            )


def _needs(ctx: ResolvedSpec, agent: str) -> set[str]:
    """Names an agent's reward and goal are written in."""
    _, reward = ctx.reward_of(agent)
    _, goal = ctx.goal_of(agent)
    return set(names_in(reward) | names_in(goal)) - set(ctx.spec.parameters)


def inferred_state(ctx: ResolvedSpec, agent: str) -> list[str]:
    """The minimal observable state an agent needs.

    That is every observable variable in the backward closure of its reward and goal through
    the dynamics, plus every observable derived quantity computed from that closure (what an
    agent can see of hidden variables, like SCARA's signs of the tool-to-goal offset).
    """
    graph = ctx.graph
    needs = _needs(ctx, agent)
    relevant = set(graph.relevant_to(needs))
    observable = set(ctx.joint_state())
    chosen = {name for name in needs if name in observable} | (relevant & observable)
    for name in ctx.spec.derived:
        if name in observable and graph.expand([name]) & relevant:
            chosen.add(name)
    return graph.ordered(chosen)


def _declared_verdict(ctx: ResolvedSpec, declared: dict[str, list[str]]) -> str:
    everything = ctx.joint_state()
    vectors = {frozenset(state) for state in declared.values()}
    if len(vectors) > 1:
        return "fully decentralized, each agent has its own state vector"
    (shared,) = vectors
    if shared == set(everything):
        return f"not fully decentralized, every agent observes the joint state [{_listing(everything)}]"
    return f"not fully decentralized, every agent observes the same state [{_listing(next(iter(declared.values())))}]"


@rule("prop2-full-decentralization", "4.4")
def full_decentralization(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Proposition 2, as declared (individual state vectors) and as inferred from the dynamics."""
    if not ctx.is_decentralized:
        return
    declared = {name: ctx.state_of(name) for name in ctx.spec.agents}
    yield info(("agents",), f"Proposition 2 (declared): {_declared_verdict(ctx, declared)}")
    inferred = {name: inferred_state(ctx, name) for name in ctx.spec.agents}
    individual = len({frozenset(state) for state in inferred.values()}) > 1
    smaller = any(set(state) < set(ctx.joint_state()) for state in inferred.values())
    summary = "; ".join(f"{name}: [{_listing(state)}]" for name, state in inferred.items())
    verdict = "fully decentralizable" if individual or smaller else "not fully decentralizable"
    yield info(("agents",), f"Proposition 2 (inferred): {verdict}; minimal state subsets {summary}")
    for name in ctx.spec.agents:
        yield info(("agents", name), _why(ctx, name, inferred[name]))
        yield from _compare_subsets(ctx, name, declared[name], inferred[name])


def _why(ctx: ResolvedSpec, agent: str, needed: list[str]) -> str:
    """Why each variable is in an agent's inferred state subset."""
    reasons = ctx.graph.relevance(_needs(ctx, agent))
    parts = []
    for name in needed:
        if name not in reasons:
            parts.append(f"{name} (what it can observe of {_listing(ctx.graph.expand([name]) & set(reasons))})")
            continue
        source = reasons.get(name)
        parts.append(
            f"{name} (its reward or goal uses it)" if source is None else f"{name} (the update of {source} reads it)"
        )
    return f"{agent} needs " + ", ".join(parts) if parts else f"{agent}'s reward and goal need no state variable"


def _compare_subsets(ctx: ResolvedSpec, agent: str, declared: list[str], needed: list[str]) -> Iterator[Issue]:
    graph = ctx.graph
    observed = set(declared) | graph.expand(declared)
    missing = [name for name in needed if name not in observed]
    if missing:
        yield warning(
            ("agents", agent, "state"),
            (
                f"{agent}'s reward and goal depend on {_listing(missing)} (through the dynamics), "
                f"which its state [{_listing(declared)}] does not include; the agent sees an "
                "ambiguous, non-Markov state (as DRL-ObsL does in the thesis)"
            ),
        )
    others = {dim for other, a in ctx.spec.agents.items() if other != agent for dim in a.controls}
    for dim in sorted(others):
        reached = graph.ordered(graph.influenced_by([dim]) & set(needed))
        if reached:
            owner = next(name for name, a in ctx.spec.agents.items() if dim in a.controls)
            yield info(
                ("agents", agent),
                f"{dim} ({owner}'s action) also changes {_listing(reached)}, which {agent} needs: "
                "the agents are coupled through the dynamics",
            )


@rule("prop2-agent-influence", "4.4")
def agent_influence(ctx: ResolvedSpec) -> Iterator[Issue]:
    """An agent whose actions cannot change anything its reward or goal depends on cannot learn."""
    graph = ctx.graph
    for name, agent in ctx.spec.agents.items():
        needs = graph.expand(_needs(ctx, name))
        reach = graph.influenced_by(agent.controls)
        if needs and not (needs & (reach | set(agent.controls))):
            why = ""
            if ctx.spec.dynamics.kind == "kinematic_chain":
                why = (
                    ": the Jacobian of the tool position with respect to the joint(s) "
                    f"{_listing(graph.ordered(reach))} is structurally zero"
                )
            yield warning(
                ("agents", name, "controls"),
                (
                    f"{name}'s actions ({_listing(agent.controls)}) cannot influence anything its "
                    f"reward or goal depends on ({_listing(needs)}){why}; it cannot learn to help"
                ),
            )


@rule("observability-reward", "4.3")
def reward_observability(ctx: ResolvedSpec) -> Iterator[Issue]:
    """Every variable in an agent's reward must be observable or controllable by that agent."""
    for name in ctx.spec.agents:
        path, reward = ctx.reward_of(name)
        blind, influenced = ctx.unseen(name, names_in(reward))
        for var in influenced:
            yield warning(path, f"{name}'s reward uses '{var}', which {name} controls but does not observe")
        for var in blind:
            yield error(path, f"{name}'s reward uses '{var}', which {name} neither observes nor controls")
