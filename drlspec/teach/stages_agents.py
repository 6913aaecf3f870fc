"""Stages 4.2–4.4 of the walk-through: goals, rewards, and each agent's state."""

from __future__ import annotations

from collections.abc import Callable
from functools import partial

import yaml

from drlspec.expr import Expr, free_names, parse
from drlspec.teach import texts
from drlspec.teach.checks import expression, yes_no
from drlspec.teach.draft import Draft
from drlspec.teach.session import Invalid, Session


def draft_notes(d: Draft, rule: str) -> list[str]:
    """The validator's messages of ``rule`` for the spec drafted so far."""
    text = yaml.safe_dump(d.document(), sort_keys=False, allow_unicode=True, width=100)
    return [f.message for f in d.findings(text, "<draft>") if f.rule == rule]


def goals_stage(s: Session, d: Draft) -> None:
    """Stage 4.2: the common goal and, for several agents, optional individual goals."""
    s.heading("Stage 4.2 — Common and individual goals")
    s.explain(texts.GOALS)
    s.say()
    scope = set(d.parameters) | set(d.state)

    def condition(text: str) -> str:
        expression(text, scope, condition=True, what="goal")
        return text

    d.common_goal = s.ask("Common goal (a condition on the state)", condition)
    d.goal_ends_episode = s.ask("Does reaching it end the episode (success)", yes_no, "yes")
    if not d.decentralized:
        s.conclude("One agent, so only the common goal.")
        return
    if not s.ask("Give each agent an individual goal", yes_no, "no"):
        s.conclude("Only a common goal: every agent works toward it, guided by one reward.")
        return
    for agent, spec in d.agents.items():
        d.individual_goals[agent] = s.ask(
            f"Individual goal of {agent} (it controls {', '.join(spec['controls'])})", condition
        )
    notes = draft_notes(d, "goals-imply-common")
    if notes:
        s.conclude(notes[0][0].upper() + notes[0][1:] + ".")


def unobservable(d: Draft, agent: str, tree: Expr, state: list[str]) -> tuple[list[str], list[str]]:
    """Reward variables ``agent`` does not observe: (neither controlled, only controlled)."""
    return d.view().unseen(agent, free_names(tree), state)


def rewards_stage(s: Session, d: Draft) -> None:
    """Stage 4.3: the global reward and, with individual goals, one reward per agent."""
    s.heading("Stage 4.3 — Reward functions")
    s.explain(texts.REWARDS)
    s.say()
    scope = set(d.parameters) | set(d.state) | set(d.dimensions)
    global_users = [a for a in d.agents if a not in d.individual_goals]

    def reward(users: list[str]) -> Callable[[str], str]:
        def check(text: str) -> str:
            tree = expression(text, scope, condition=False, what="reward")
            for agent in users:
                blind, _ = unobservable(d, agent, tree, d.state_of(agent))
                if blind:
                    raise Invalid(
                        f"{agent}'s reward would use {', '.join(blind)}, which {agent} neither "
                        "observes (hidden) nor influences with its actions; an agent cannot "
                        "learn from what it cannot see or change"
                    )
            return text

        return check

    question = "Global reward (a number each step)"
    if not global_users:
        question += ", kept as the team's score and for a centralized comparison"
    d.global_reward = s.ask(question, reward(global_users), f"0 if {d.common_goal} else -1")
    for agent, goal in d.individual_goals.items():
        d.individual_rewards[agent] = s.ask(f"Individual reward of {agent}", reward([agent]), f"0 if {goal} else -1")
    if d.individual_rewards:
        s.conclude("Individual rewards: each agent is paid for its own sub-goal.")
    else:
        s.conclude("One global reward, shared by every agent.")


def states_stage(s: Session, d: Draft) -> None:
    """Stage 4.4: joint or individual state vectors, with Proposition 2's verdict."""
    s.heading("Stage 4.4 — Is it fully decentralizable? (each agent's state)")
    s.explain(texts.STATES)
    s.say()
    if not d.decentralized:
        s.conclude(
            "A single agent observes the joint state "
            f"[{', '.join(d.observable)}]; Proposition 2 is about several agents."
        )
        return
    for note in draft_notes(d, "prop2-full-decentralization"):
        if "(inferred)" in note:
            s.say("From the rewards, goals and dynamics, the analysis finds:")
            s.say(f"  {note.removeprefix('Proposition 2 (inferred): ')}")
            s.say()
    for agent in d.agents:
        d.agents[agent]["state"] = s.ask(
            f"State observed by {agent}: `joint` or variable names",
            partial(_state_answer, d, agent),
            "joint",
        )
        _, unseen = unobservable(d, agent, _reward_of(d, agent), d.state_of(agent))
        if unseen:
            s.say(
                f"  note: {agent}'s reward uses {', '.join(unseen)}, which it influences but "
                "does not observe; it may struggle to tell good states from bad ones."
            )
    s.conclude(_declared_verdict(d))


def _declared_verdict(d: Draft) -> str:
    """Proposition 2's verdict on the declared state vectors, as the validator gives it."""
    prefix = "Proposition 2 (declared): "
    for note in draft_notes(d, "prop2-full-decentralization"):
        if note.startswith(prefix):
            return f"Proposition 2: {note.removeprefix(prefix)}."
    return "Proposition 2: the validator gave no verdict for this draft (see the final validation)."


def _state_answer(d: Draft, agent: str, text: str) -> str | list[str]:
    if text.lower() == "joint":
        return "joint"
    names = text.replace(",", " ").replace("[", " ").replace("]", " ").split()
    if not names:
        raise Invalid("name at least one variable, or answer `joint`")
    for name in names:
        if name not in d.state:
            raise Invalid(f"'{name}' is not a state variable (they are {', '.join(d.state)})")
        if not d.state[name].get("observable", True):
            raise Invalid(f"'{name}' is hidden: no agent can observe it")
    if len(set(names)) != len(names):
        raise Invalid("a variable is listed twice")
    ordered = [name for name in d.state if name in names]
    blind, _ = unobservable(d, agent, _reward_of(d, agent), ordered)
    if blind:
        raise Invalid(
            f"{agent}'s reward uses {', '.join(blind)}, which it would neither observe nor "
            "influence with its actions; include it in the state"
        )
    return "joint" if ordered == d.observable else ordered


def _reward_of(d: Draft, agent: str) -> Expr:
    return parse(d.view().reward_of(agent)[1] or "0")
