"""The reference loop: multi-agent SARSA(λ) over the runtime's protocols, in plain Python.

This is the readable statement of the algorithm the compiled kernel (:mod:`.kernel`) runs,
and its test oracle: for the same seed both give identical per-episode returns and steps,
because they draw random numbers in the same order (listed in :func:`choose_actions` and
the coordination schemes) and call the same arithmetic helpers.  It also runs any world,
learner, coordination scheme or action source registered in :mod:`.registry` — a pure-Python
world (pymunk), a non-SARSA learner — that the kernel cannot compile.

Per step (docs/code-facts.md §9): the joint action of every learner's action at s is executed; each
learner observes s' and picks a' (the action source may replace it); the coordination
scheme gives a factor c (CA); each learner's TD error δ_m; the scheme accepts or rejects
each update (lenience); each learner takes its trace and weight step c·α·δ_m.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .codes import OUTCOME_FAILURE, OUTCOME_SUCCESS
from .config import RunConfig
from .episode_rules import abort_from, ramp_advance, ramp_factor, world_abort_unless, world_gate
from .protocols import ActionSource, CoordinationScheme, Learner, World
from .registry import COORDINATIONS, SOURCES, build_learner
from .results import RunResult
from .tally import world_tally, world_terms


def choose_actions(
    learners: list[Learner],
    observations: list[Any],
    explore: list[float],
    coordination: CoordinationScheme,
    sync: bool,
    rng: np.random.Generator,
    first: list[float | None] | None = None,
) -> tuple[list[np.ndarray], list[int]]:
    """Q values and actions of every learner.

    Random draws, in order: one shared test number if ``sync``; then per learner its test
    number (unless shared) and whatever its policy draws (ε-greedy: a random action or a
    random tie-break; softmax: none beyond the test number).  ``first`` (at an episode's
    first state): learner m with a first-action ε ``first[m]`` chooses ε-greedily with it.
    """
    shared = rng.random() if sync else 0.0
    q_values, actions = [], []
    for m, learner in enumerate(learners):
        q = learner.action_values(observations[m])
        u = shared if sync else rng.random()
        if first is not None and first[m] is not None:
            actions.append(learner.act_first(q, first[m], u, rng))  # type: ignore[attr-defined]
        else:
            tmin = coordination.min_temperature(m, observations[m])
            actions.append(learner.act(q, explore[m], u, tmin, rng))
        q_values.append(q)
    return q_values, actions


def first_action_values(learners: list[Learner], episode: int, episodes: int) -> list[float | None]:
    """Each learner's first-action ε of this episode (``None``: it has no first-action rule)."""
    return [getattr(learner, "first_action_value", lambda e, n: None)(episode, episodes) for learner in learners]


def joint_action(
    learners: list[Learner], observations: list[Any], actions: list[int], n_action_dims: int
) -> np.ndarray:
    """The physical action vector: each learner writes its action's row into its controls.

    A :class:`~.protocols.CommandingLearner` writes its ``command(obs, action)`` instead (a
    value it computes, e.g. the fuzzy learner's blend of its rules' actions).
    """
    a = np.zeros(n_action_dims)
    for learner, obs, k in zip(learners, observations, actions, strict=True):
        command = getattr(learner, "command", None)
        a[learner.controls] = learner.action_table[k] if command is None else command(obs, k)
    return a


def follow_source(learners: list[Learner], observations: list[Any], actions: list[int], source: ActionSource) -> None:
    """A commanding learner whose action the source replaced executes that action's row (``follow``)."""
    for m, replaced in enumerate(getattr(source, "replaced", ())):
        follow = getattr(learners[m], "follow", None)
        if replaced and follow is not None:
            follow(observations[m], actions[m])


def run_episode(
    world: World,
    learners: list[Learner],
    coordination: CoordinationScheme,
    source: ActionSource,
    run: RunConfig,
    explore: list[float],
    rng: np.random.Generator,
    totals: dict[str, Any],
) -> tuple[int, bool, int]:
    """One episode; returns (steps, budget exceeded, outcome bits ``OUTCOME_*`` of the last state).

    Adds the rewards into ``totals["returns"]`` and the world's per-step index terms
    (``tally``) into ``totals["terms"]``; ``totals["first"]`` holds the first-action ε values,
    ``totals["limit"]`` the episode's step limit. A step updates only where the world's update
    gate holds, with learner m's factor c·ramp_m (:mod:`.episode_rules`).
    """
    for learner in learners:
        learner.start_episode()
    coordination.start_episode()
    s = np.zeros(int(world.N_STATE))
    world.reset(s, rng)
    obs = [learner.observe(s) for learner in learners]
    q, actions = choose_actions(learners, obs, explore, coordination, run.sync_exploration, rng, totals["first"])
    actions = source.select(s, actions, q, rng)
    follow_source(learners, obs, actions, source)
    actions = fixed_first_actions(run, actions)
    gaps = [1.0 - float(getattr(lc, "ramp_start", 1.0)) for lc in run.learners]
    keeps = [float(getattr(lc, "ramp_keep", 0.5)) for lc in run.learners]
    tally, gate = world_tally(world), world_gate(world)
    rewards = np.zeros(len(learners))
    for t in range(totals["limit"]):
        a = joint_action(learners, obs, actions, totals["n_action_dims"])
        s_next = np.zeros_like(s)
        world.step(s, a, rng, s_next)
        tally(s_next, totals["terms"])
        world.rewards(s, a, s_next, rewards)
        totals["returns"] += rewards
        totals["steps"] += 1

        obs_next = [learner.observe(s_next) for learner in learners]
        q_next, next_actions = choose_actions(learners, obs_next, explore, coordination, run.sync_exploration, rng)
        next_actions = source.select(s_next, next_actions, q_next, rng)

        if gate(s, a, s_next):
            c = coordination.factor(q_next, next_actions, rng)
            deltas = [
                learner.td_error(rewards[m], obs[m], actions[m], q_next[m], next_actions[m])
                for m, learner in enumerate(learners)
            ]
            accepted = coordination.accept(obs, actions, deltas, rng)
            for m, learner in enumerate(learners):
                learner.update(obs[m], actions[m], deltas[m], c * ramp_factor(gaps[m]), accepted[m])
        gaps = [ramp_advance(gap, keep) for gap, keep in zip(gaps, keeps, strict=True)]
        follow_source(learners, obs_next, next_actions, source)

        outcome = OUTCOME_SUCCESS * bool(world.success(s_next)) + OUTCOME_FAILURE * bool(world.failure(s_next))
        s, obs, actions = s_next, obs_next, next_actions
        totals["last"] = s
        if outcome:
            return t + 1, False, outcome
        if run.run_step_budget > 0 and totals["steps"] > run.run_step_budget:
            return t + 1, True, 0
    return totals["limit"], False, 0


def fixed_first_actions(run: RunConfig, actions: list[int]) -> list[int]:
    """The episode's first actions: a learner's fixed first action replaces what was chosen or proposed."""
    fixed = [getattr(getattr(lc, "exploration", None), "fixed_first", None) for lc in run.learners]
    return [a if f is None else f for a, f in zip(actions, fixed, strict=True)]


def action_dims(world: World, run: RunConfig) -> int:
    """Length of the physical action vector: the world's, else max(controls) + 1."""
    own = max(int(np.max(lc.controls)) for lc in run.learners) + 1
    return int(getattr(world, "N_ACTION_DIMS", own))


def run_reference(world: World, run: RunConfig, episodes: int, seed_seq: np.random.SeedSequence) -> RunResult:
    """Run ``episodes`` episodes of one run in plain Python; same seed ⇒ the kernel's results.

    Once the run's cumulative steps exceed ``run_step_budget`` (> 0), the current and every
    later episode is recorded as ``max_steps`` steps returning ``abort_value`` (docs/code-facts.md §3.2).
    """
    rng = np.random.Generator(np.random.PCG64(seed_seq))
    learners = [build_learner(lc, run) for lc in run.learners]
    coordination = COORDINATIONS.get(run.coordination.kind)(run.coordination, learners)
    source = SOURCES.get(run.action_source)(run)
    returns = np.zeros((episodes, len(learners)))
    steps = np.zeros(episodes, np.int64)
    outcomes = np.zeros(episodes, np.int64)
    terms = np.zeros((episodes, world_terms(world)))
    totals: dict[str, Any] = {"steps": 0, "n_action_dims": action_dims(world, run)}
    cut_from, reached, unless = abort_from(run.early_abort_after, episodes), False, world_abort_unless(world)
    aborted = False
    for episode in range(episodes):
        if not aborted:
            cut = episode >= cut_from and not reached
            totals["limit"] = min(run.early_abort_steps, run.max_steps) if cut else run.max_steps
            explore = [learner.exploration_value(episode, episodes) for learner in learners]
            getattr(source, "start_episode", lambda e, n: None)(episode, episodes)
            totals.update(returns=returns[episode], terms=terms[episode])
            totals["first"] = first_action_values(learners, episode, episodes)
            steps[episode], aborted, outcomes[episode] = run_episode(
                world, learners, coordination, source, run, explore, rng, totals
            )
            reached = reached or bool(unless(totals["last"]))
        if aborted:
            steps[episode] = run.max_steps
            returns[episode] = run.abort_value
    return RunResult(returns, steps, outcomes, terms, final_values(learners))


def final_values(learners: list[Learner]) -> tuple[np.ndarray, ...] | None:
    """Every learner's action values at the end of the run (``None`` if a learner cannot give them)."""
    if not all(hasattr(learner, "final_values") for learner in learners):
        return None
    return tuple(learner.final_values() for learner in learners)  # type: ignore[attr-defined]
