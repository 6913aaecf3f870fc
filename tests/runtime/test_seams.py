"""The runtime's seams: a pure-Python world, a non-SARSA learner, a coordination scheme and an
action source, each one class plus a registration, train through the public :func:`run_one`
without the compiled kernel."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from drlspec.runtime import COORDINATIONS, LEARNERS, SOURCES, WORLDS, api, has_compiled_form, run_one
from drlspec.runtime.config import Coordination, Exploration, LearnerConfig, RunConfig, Schedule
from drlspec.runtime.coordination.independent import Independent
from drlspec.runtime.features import TabularGrid
from drlspec.runtime.registry import Registry

from .reference_configs import envs_3dmc


class Corridor:
    """A plain-Python world (no numba): walk a corridor of cells 0…10 to the right end.

    With probability ``slip`` a step goes the other way (drawn from the run's rng).
    """

    N_STATE = 1
    N_AGENTS = 1
    N_ACTION_DIMS = 1

    def __init__(self, length: int = 10, slip: float = 0.1) -> None:
        self.length = length
        self.slip = slip

    def reset(self, s: np.ndarray, rng: np.random.Generator) -> None:
        s[0] = 0.0

    def step(self, s: np.ndarray, a: np.ndarray, rng: np.random.Generator, s_next: np.ndarray) -> None:
        move = -a[0] if rng.random() < self.slip else a[0]
        s_next[0] = min(max(s[0] + move, 0.0), float(self.length))

    def rewards(self, s: np.ndarray, a: np.ndarray, s_next: np.ndarray, r: np.ndarray) -> None:
        r[0] = 0.0 if self.success(s_next) else -1.0

    def success(self, s_next: np.ndarray) -> bool:
        return s_next[0] >= self.length

    def failure(self, s_next: np.ndarray) -> bool:
        return False


WORLDS.register("toy_corridor", Corridor)


@dataclass(frozen=True, eq=False)
class QConfig:
    """Tabular Q-learning over one integer state variable."""

    n_cells: int
    action_values: np.ndarray
    controls: np.ndarray
    alpha: float = 0.5
    gamma: float = 0.95
    epsilon: float = 0.1

    @property
    def n_actions(self) -> int:
        return len(self.action_values)


class QLearner:
    """Off-policy one-step Q-learning: δ = r + γ max Q(s', ·) − Q(s, a)."""

    def __init__(self, config: QConfig, run: RunConfig) -> None:
        self.config = config
        self.controls = config.controls
        self.action_table = config.action_values
        self.n_actions = config.n_actions
        self.q = np.zeros((config.n_cells, self.n_actions))

    def start_episode(self) -> None:
        pass

    def observe(self, s: np.ndarray) -> int:
        return int(s[0])

    def action_values(self, obs: int) -> np.ndarray:
        return self.q[obs].copy()

    def exploration_value(self, episode: int, episodes: int) -> float:
        return self.config.epsilon

    def act(self, q: np.ndarray, x: float, u: float, tmin: float, rng: np.random.Generator) -> int:
        if u < x:
            return int(rng.integers(self.n_actions))
        return int(np.argmax(q))

    def td_error(self, reward: float, obs: int, action: int, q_next: np.ndarray, next_action: int) -> float:
        return reward + self.config.gamma * float(q_next.max()) - self.q[obs, action]

    def update(self, obs: int, action: int, delta: float, factor: float, accepted: bool) -> None:
        if accepted:
            self.q[obs, action] += factor * self.config.alpha * delta


LEARNERS.register(QConfig, QLearner)


class Halved(Independent):
    """A toy coordination scheme: every step is scaled by ½."""

    def factor(self, q_next: list[np.ndarray], next_actions: list[int], rng: np.random.Generator) -> float:
        return 0.5


COORDINATIONS.register("toy_halved", Halved)


class AlwaysRight:
    """A toy action source: a teacher who always proposes the last action (walk right)."""

    def __init__(self, run: RunConfig) -> None:
        self.run = run

    def select(self, s, proposed, q_values, rng):
        return [len(q) - 1 for q in q_values]


SOURCES.register("toy_teacher", AlwaysRight)

STEPS = np.array([[-1.0], [1.0]])


def _q_run(**kw) -> RunConfig:
    return RunConfig((QConfig(11, STEPS, np.array([0])),), max_steps=200, **kw)


@pytest.fixture
def no_kernel(monkeypatch: pytest.MonkeyPatch) -> None:
    """Fail the test if the compiled kernel is entered."""

    def refuse(*args, **kwargs):
        raise AssertionError("the compiled kernel was used")

    monkeypatch.setattr(api, "_run_compiled", refuse)


def test_pure_python_world_trains_a_sarsa_learner(no_kernel):
    ex = Exploration("egreedy", Schedule(0.2, "multiplicative", 0.95))
    lc = LearnerConfig(TabularGrid((np.arange(11.0),)), np.array([0]), STEPS, np.array([0]), 0.5, 0.95, 0.8, ex)
    run = RunConfig((lc,), max_steps=300)
    world = WORLDS.get("toy_corridor")(slip=0.1)
    assert not has_compiled_form(world, run)
    a = run_one(world, run, 40, np.random.SeedSequence(3))
    b = run_one(world, run, 40, np.random.SeedSequence(3))
    assert np.array_equal(a.steps, b.steps) and np.array_equal(a.returns, b.returns)
    assert a.steps[-10:].mean() < 0.5 * a.steps[:5].mean()
    assert a.steps[-10:].mean() < 16  # 10 cells, some slips and exploration
    assert np.all(a.returns[:, 0] == -(a.steps - 1))


def test_non_sarsa_learner_trains_without_the_kernel(no_kernel):
    qc = QConfig(11, STEPS, np.array([0]))
    assert not has_compiled_form(envs_3dmc, RunConfig((qc, qc)))  # no compiled form, even on a numba world
    result = run_one(Corridor(), _q_run(), 60, np.random.SeedSequence(8))
    again = run_one(Corridor(), _q_run(), 60, np.random.SeedSequence(8))
    assert np.array_equal(result.steps, again.steps) and np.array_equal(result.returns, again.returns)
    assert result.steps[-10:].mean() < 16 < result.steps[:3].mean()


def test_coordination_scheme_is_a_registration(no_kernel):
    plain = run_one(Corridor(), _q_run(), 15, np.random.SeedSequence(4))
    halved = run_one(Corridor(), _q_run(coordination=Coordination("toy_halved")), 15, np.random.SeedSequence(4))
    assert not np.array_equal(plain.steps, halved.steps)


def test_action_source_replaces_the_agents_actions(no_kernel):
    taught = run_one(Corridor(slip=0.0), _q_run(action_source="toy_teacher"), 5, np.random.SeedSequence(0))
    assert np.all(taught.steps == 10)


def test_built_in_pieces_use_the_kernel():
    run = RunConfig(
        (LearnerConfig(TabularGrid((np.linspace(-1.2, 0.6, 5),)), np.array([0]), STEPS, np.array([0]), 0.1, 0.9, 0.0,
                       Exploration("egreedy", Schedule(0.1))),) * 2,
        max_steps=5,
    )  # fmt: skip
    assert has_compiled_form(envs_3dmc, run)
    assert not has_compiled_form(envs_3dmc, RunConfig(run.learners, action_source="toy_teacher", max_steps=5))
    assert not has_compiled_form(envs_3dmc, RunConfig(run.learners, Coordination("toy_halved"), max_steps=5))


def test_unknown_pieces_are_named():
    with pytest.raises(KeyError, match=r"no action source registered for 'nobody' \(known: .*own_policy"):
        run_one(Corridor(), _q_run(action_source="nobody"), 1, np.random.SeedSequence(0))
    registry: Registry = Registry("world")
    with pytest.raises(KeyError, match="no world registered for 'pymunk'"):
        registry.get("pymunk")
