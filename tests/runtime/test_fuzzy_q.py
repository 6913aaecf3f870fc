"""The fuzzy Q-learner of DRL-Hybrid (docs/code-facts.md §5): its update equations by hand, a
dense transcription of the facts as oracle, learning on a toy world, a SARSA + fuzzy run through
the reference loop, and the generated ball-pushing DRL-Hybrid scheme."""

from __future__ import annotations

import importlib
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from drlspec.api import validate
from drlspec.runtime import api, has_compiled_form, run_one
from drlspec.runtime.config import Coordination, Exploration, LearnerConfig, RunConfig, Schedule
from drlspec.runtime.features import RBFGrid
from drlspec.runtime.learners.fuzzy_q import FuzzyQConfig, FuzzyQLearner
from drlspec.runtime.protocols import CommandingLearner
from drlspec.runtime.registry import build_learner

ROOT = Path(__file__).resolve().parents[2]
SPEEDS = np.array([[0.0], [30.0], [60.0]])
TWO_RULES = RBFGrid(centres=(np.array([0.0, 1.0]),), widths=(np.array([1.0, 1.0]),))


def _learner(grid: RBFGrid = TWO_RULES, *, epsilon: float = 0.0, **kw: float | bool) -> FuzzyQLearner:
    ex = Exploration("egreedy", Schedule(epsilon), ties="first")
    args = {"alpha": 0.5, "gamma": 0.9, "lam": 0.8, **kw}
    config = FuzzyQConfig(grid, np.array([0]), SPEEDS, np.array([0]), exploration=ex, **args)  # type: ignore[arg-type]
    learner = build_learner(config, RunConfig((config,), rbf_cutoff=50.0))
    assert isinstance(learner, FuzzyQLearner) and isinstance(learner, CommandingLearner)
    learner.start_episode()
    return learner


def _at(x: float) -> np.ndarray:
    return np.array([x])


def _mu(obs, n_rules: int = 2) -> np.ndarray:
    """μ of every rule (the active set lists rules in no particular order)."""
    mu = np.zeros(n_rules)
    mu[obs.idx[0, : obs.n]] = obs.phi[0, : obs.n] / obs.total
    return mu


def test_update_equations_by_hand():
    """Two rules, three steps: δ pairs r_{t+1} with V(s_t) and the previous Q_v; traces sit on argmax."""
    fq = _learner()
    m = 1.0 / (1.0 + math.exp(-0.5))  # μ of the nearer rule one width away: μ(0) = (m, 1−m), μ(1) = (1−m, m)
    ignored = np.array([123.0, -4.0, 9.0])  # Q at s_{t+1}: the coded δ does not read it
    s0, s1 = fq.observe(_at(0.0)), fq.observe(_at(1.0))
    assert np.array_equal(fq.command(s0, 0), [0.0])  # first step: U = 1, the first speed

    # Step 1, r = −1: V(s0) = 0 and Q_v = 0, so δ = −1; every rule's argmax is the first action.
    delta = fq.td_error(-1.0, s0, 0, ignored, 2)
    assert delta == pytest.approx(-1.0)
    fq.update(s0, 0, delta, 1.0, True)
    assert np.allclose(fq.q, [[-0.5 * m, 0, 0], [-0.5 * (1 - m), 0, 0]])
    assert np.allclose(fq.traces, [[0.8 * m, 0, 0], [0.8 * (1 - m), 0, 0]])  # e ← λe, no γ
    assert np.allclose(fq.command(s1, 0), [30.0])  # both rules now prefer index 1 (first of two zeros)

    # Step 2, r = 2 at s1: V(s1) = 0 and Q_v = 0 ⇒ δ = 2; traces on the argmax (index 1) of each rule.
    delta = fq.td_error(2.0, s1, 1, ignored, 0)
    assert delta == pytest.approx(2.0)
    fq.update(s1, 1, delta, 1.0, True)
    q_expected = [[0.3 * m, 1 - m, 0], [0.3 * (1 - m), m, 0]]
    assert np.allclose(fq.q, q_expected)
    assert np.allclose(fq.traces, 0.8 * np.array([[0.8 * m, 1 - m, 0], [0.8 * (1 - m), m, 0]]))
    q_v = (1 - m) ** 2 + m**2  # Σ μ(s1) q_{i,a_i} with a_i = 1 for both rules

    # Step 3, r = 0 back at s0: δ = γ V(s0) − Q_v(s1) — the value of the *previous* state's blend.
    v_s0 = m * (1 - m) + (1 - m) * m
    assert fq.td_error(0.0, s0, 1, ignored, 0) == pytest.approx(0.9 * v_s0 - q_v)
    assert fq.td_error(0.0, s0, 1, -ignored, 1) == pytest.approx(0.9 * v_s0 - q_v)


def test_traces_follow_the_greedy_actions_while_the_blend_explores():
    fq = _learner(epsilon=1.0)
    fq.q[:] = [[0.0, 5.0, 1.0], [2.0, 0.0, 1.0]]  # argmax: rule 0 → 1, rule 1 → 0
    obs = fq.observe(_at(0.0))
    mu = _mu(obs)
    fq.act(fq.action_values(obs), 1.0, 0.5, 1.0, np.random.default_rng(7))  # u < ε: explore
    drawn = np.random.default_rng(7).integers(3, size=2)
    fq.update(obs, 0, 0.0, 1.0, True)
    assert np.allclose(fq.traces, 0.8 * np.array([[0, mu[0], 0], [mu[1], 0, 0]]))
    assert np.allclose(fq.command(obs, 0), [mu @ SPEEDS[drawn, 0]])
    assert fq.td_error(0.0, obs, 0, np.zeros(3), 0) == pytest.approx(
        0.9 * (5 * mu[0] + 2 * mu[1]) - mu @ fq.q[[0, 1], drawn]
    )


def test_episode_start_resets_the_blend_and_the_value():
    fq = _learner()
    obs = fq.observe(_at(0.5))
    fq.update(obs, 0, fq.td_error(-3.0, obs, 0, np.zeros(3), 0), 1.0, True)
    fq.start_episode()
    assert np.array_equal(fq.command(obs, 0), [0.0]) and not fq.traces.any()
    assert fq.td_error(1.0, obs, 0, np.zeros(3), 0) == pytest.approx(1.0 + 0.9 * _mu(obs) @ fq.q.max(1))


def test_greedy_test_blends_the_current_state_and_does_not_learn():
    fq = _learner(greedy_test=True)
    fq.q[:] = [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]
    for x in (0.0, 0.3, 1.0):
        obs = fq.observe(_at(x))
        mu = _mu(obs)
        assert np.allclose(fq.command(obs, 0), [60.0 * mu[0] + 30.0 * mu[1]])
        fq.update(obs, 0, 5.0, 1.0, True)
    assert np.array_equal(fq.q, [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]])


def _dense_reference(
    grid: RBFGrid, states: np.ndarray, rewards: np.ndarray, alpha: float, gamma: float, lam: float, speeds=SPEEDS
):
    """Facts §5 transcribed over every rule (no truncation): the commands executed and the final q."""
    centres = np.stack(np.meshgrid(*grid.centres, indexing="ij"), -1).reshape(-1, len(grid.centres))
    widths = np.stack(np.meshgrid(*grid.widths, indexing="ij"), -1).reshape(-1, len(grid.widths))
    q, e = np.zeros((len(centres), 3)), np.zeros((len(centres), 3))
    u, q_v, executed = speeds[0, 0], 0.0, []
    for s, r in zip(states, rewards, strict=True):
        executed.append(u)
        phi = np.exp(-0.5 * (((s - centres) / widths) ** 2).sum(1))
        mu = phi / phi.sum()
        best = q.argmax(1)
        delta = r + gamma * mu @ q.max(1) - q_v
        e[np.arange(len(q)), best] += mu
        q += alpha * delta * e
        e *= lam
        best = q.argmax(1)
        u, q_v = mu @ speeds[best, 0], mu @ q[np.arange(len(q)), best]
    return np.array(executed), q


def test_matches_a_dense_transcription_of_the_facts():
    grid = RBFGrid(centres=(np.linspace(0, 1, 3), np.linspace(-1, 1, 4)), widths=(np.full(3, 0.25), np.full(4, 0.3)))
    rng = np.random.default_rng(11)
    states = np.column_stack([rng.uniform(0, 1, 60), rng.uniform(-1, 1, 60)])
    rewards = rng.normal(-0.5, 1.0, 60)
    config = FuzzyQConfig(grid, np.array([0, 1]), SPEEDS, np.array([0]), 0.3, 0.99, 0.95)
    fq = build_learner(config, RunConfig((config,), rbf_cutoff=50.0))
    fq.start_episode()
    executed = []
    for s, r in zip(states, rewards, strict=True):
        obs = fq.observe(s)
        executed.append(fq.command(obs, 0)[0])
        fq.update(obs, 0, fq.td_error(r, obs, 0, np.zeros(3), 0), 1.0, True)
    expected_executed, expected_q = _dense_reference(grid, states, rewards, 0.3, 0.99, 0.95)
    assert np.allclose(executed, expected_executed, rtol=1e-10, atol=1e-10)
    assert np.allclose(fq.q, expected_q, rtol=1e-10, atol=1e-10)
    assert len(set(np.round(executed, 6))) > 3  # blends, not just the three speeds


class Road:
    """Drive from x = 0 to x = 10 at speed a[0] (mild noise); a[1], if present, is the direction.

    Each step costs the remaining distance / 10; arriving pays 10.
    """

    N_STATE = 1

    def __init__(self, agents: int = 1) -> None:
        self.N_AGENTS = self.N_ACTION_DIMS = agents
        self.executed: list[float] = []
        self.visited: list[float] = []
        self.paid: list[float] = []

    def reset(self, s: np.ndarray, rng: np.random.Generator) -> None:
        s[0] = 0.0

    def step(self, s: np.ndarray, a: np.ndarray, rng: np.random.Generator, s_next: np.ndarray) -> None:
        self.executed.append(float(a[0]))
        self.visited.append(float(s[0]))
        direction = a[1] if self.N_ACTION_DIMS > 1 else 1.0
        s_next[0] = min(max(s[0] + direction * a[0] + 0.05 * rng.standard_normal(), 0.0), 10.0)

    def rewards(self, s: np.ndarray, a: np.ndarray, s_next: np.ndarray, r: np.ndarray) -> None:
        r[:] = 10.0 if self.success(s_next) else -(10.0 - s_next[0]) / 10.0
        self.paid.append(float(r[0]))

    def success(self, s_next: np.ndarray) -> bool:
        return bool(s_next[0] >= 10.0)

    def failure(self, s_next: np.ndarray) -> bool:
        return False


ROAD_RULES = RBFGrid(centres=(np.linspace(0, 10, 6),), widths=(np.full(6, 1.0),))
ROAD_SPEEDS = np.array([[0.0], [0.5], [1.0]])
FUZZY = FuzzyQConfig(ROAD_RULES, np.array([0]), ROAD_SPEEDS, np.array([0]), 0.1, 0.9, 0.9)
DIRECTION = LearnerConfig(
    ROAD_RULES, np.array([0]), np.array([[-1.0], [1.0]]), np.array([1]), 0.1, 0.9, 0.9,
    Exploration("egreedy", Schedule(0.1, "multiplicative", 0.98)),
)  # fmt: skip


@pytest.fixture
def no_kernel(monkeypatch: pytest.MonkeyPatch) -> None:
    """Fail the test if the compiled kernel is entered."""

    def refuse(*args, **kwargs):
        raise AssertionError("the compiled kernel was used")

    monkeypatch.setattr(api, "_run_compiled", refuse)


def _random_speed_steps(episodes: int, seed: int) -> float:
    """Mean episode length of uniformly random speeds on the road."""
    rng, road, lengths = np.random.default_rng(seed), Road(), []
    for _ in range(episodes):
        s, n = np.zeros(1), 0
        while not road.success(s) and n < 200:
            s_next = np.zeros(1)
            road.step(s, ROAD_SPEEDS[rng.integers(3)], rng, s_next)
            s, n = s_next, n + 1
        lengths.append(n)
    return float(np.mean(lengths))


def test_learns_the_road_faster_than_random_and_is_deterministic(no_kernel):
    run = RunConfig((FUZZY,), max_steps=200)
    a = run_one(Road(), run, 300, np.random.SeedSequence(0))
    b = run_one(Road(), run, 300, np.random.SeedSequence(0))
    assert np.array_equal(a.steps, b.steps) and np.array_equal(a.returns, b.returns)
    assert not np.array_equal(a.steps, run_one(Road(), run, 300, np.random.SeedSequence(1)).steps)
    assert a.steps[-100:].mean() < 0.8 * _random_speed_steps(300, 0)


def test_sarsa_and_fuzzy_agents_learn_together_through_run_one(no_kernel):
    run = RunConfig((FUZZY, DIRECTION), max_steps=200)
    road = Road(agents=2)
    assert not has_compiled_form(road, run)
    result = run_one(road, run, 300, np.random.SeedSequence(0))
    again = run_one(Road(agents=2), run, 300, np.random.SeedSequence(0))
    assert np.array_equal(result.steps, again.steps) and np.array_equal(result.returns, again.returns)
    assert result.steps[-100:].mean() < 0.85 * result.steps[:50].mean()
    starts = np.cumsum(np.concatenate([[0], result.steps[:-1]]))
    executed = np.array(road.executed)
    assert np.all(executed[starts] == 0.0)  # every episode starts at the first speed
    assert np.all((executed >= 0.0) & (executed <= 1.0)) and np.any((executed % 0.5) > 1e-9)  # blends


def test_the_loop_executes_the_blend_of_the_previous_step(no_kernel):
    """Through run_one, every executed speed is the blend the dense transcription computes, one step late."""
    road = Road()
    run = RunConfig((FUZZY,), max_steps=200, rbf_cutoff=50.0)
    run_one(road, run, 1, np.random.SeedSequence(4))
    states, rewards = np.array(road.visited)[:, None], np.array(road.paid)
    expected, _ = _dense_reference(ROAD_RULES, states, rewards, 0.1, 0.9, 0.9, ROAD_SPEEDS)
    assert len(expected) > 5 and np.allclose(road.executed, expected, rtol=1e-10, atol=1e-10)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"exploration": Exploration("softmax", Schedule(1.0))}, "ε-greedily"),
        ({"exploration": Exploration("egreedy", Schedule(0.1))}, "first-index ties"),
    ],
)
def test_refuses_what_it_does_not_implement(change, message):
    import dataclasses

    config = dataclasses.replace(FUZZY, **change)
    with pytest.raises(ValueError, match=message):
        run_one(Road(), RunConfig((config,), max_steps=5), 1, np.random.SeedSequence(0))


def test_refuses_coordination():
    with pytest.raises(ValueError, match="learns independently"):
        run_one(
            Road(2), RunConfig((FUZZY, DIRECTION), Coordination("cadec"), max_steps=5), 1, np.random.SeedSequence(0)
        )


def test_generated_hybrid_scheme_builds_a_fuzzy_and_a_sarsa_learner():
    sys.path.insert(0, str(ROOT / "generated"))
    try:
        scheme = importlib.import_module("ball_pushing.schemes.drl_hybrid")
    finally:
        sys.path.remove(str(ROOT / "generated"))
    fuzzy, sarsa = scheme.RUN.learners
    assert isinstance(fuzzy, FuzzyQConfig) and isinstance(sarsa, LearnerConfig)
    assert np.array_equal(fuzzy.action_values, SPEEDS) and (fuzzy.alpha, fuzzy.lam, fuzzy.gamma) == (0.3, 0.95, 0.99)
    assert fuzzy.exploration.schedule.x0 == 0.0 and fuzzy.exploration.ties == "first"
    assert not any("fuzzy" in item for item in scheme.UNSUPPORTED)
    learners = [build_learner(lc, scheme.RUN) for lc in scheme.RUN.learners]
    assert learners[0].n_rules == 5 * 5 * 5 * 3 and not has_compiled_form(scheme, scheme.RUN)


def test_validation_names_fuzzy_settings_it_cannot_train(tmp_path):
    spec = (ROOT / "specs" / "ball_pushing.yaml").read_text()
    assert not [f for f in validate(str(ROOT / "specs" / "ball_pushing.yaml"), "DRL-Hybrid") if "fuzzy" in f.message]
    softmax = spec.replace("exploration: {kind: greedy, ties: first}}", "exploration: {kind: softmax, temperature: 1}}")
    path = tmp_path / "pushing.yaml"
    path.write_text(softmax)
    messages = [f.message for f in validate(str(path), "DRL-Hybrid") if f.rule == "runtime-unsupported"]
    assert any(m.startswith("softmax exploration for a fuzzy_q agent") for m in messages), messages
