"""The CA probability of a softmax learner is that of its own decayed Boltzmann (docs/code-facts.md §4.5, §6.4, §10.1).

The Dec-2015 dribbling code (the thesis figure's CAdec run, whose CA form the CAinc variant
keeps) returns, with every agent's action, the probability of that action under the
distribution it was drawn from, exp((Q − max Q)/(1 + T_i)) with the episode's decayed T_i;
c = clip(1 − min_m(p_m − 1/17) + 1e−3, 0, 1) is used for the next transition (c = 1 at an
episode's start). Pushing (Oct–Dec 2015) does the same with τ = 1e−5 + T_i, per-agent 1/N,
+1e−6 and c = 0 at the start.
"""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

import numpy as np
import pytest

from drlspec.runtime.registry import COORDINATIONS, build_learner

ROOT = Path(__file__).resolve().parents[2]


def _scheme(package: str, name: str):
    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))
    return importlib.import_module(f"generated.{package}.schemes.{name}")


def _boltzmann(q: np.ndarray, tau: float) -> np.ndarray:
    e = np.exp((q - q.max()) / tau)
    return e / e.sum()


@pytest.mark.parametrize(
    ("package", "name", "offset", "bias_offset", "start"),
    [("ball_dribbling", "drl_cainc", 1.0, 1e-3, 1.0), ("ball_pushing", "drl_cainc", 1e-5, 1e-6, 0.0)],
)
def test_ca_uses_the_executed_action_probability_of_the_learners_decayed_softmax(
    package: str, name: str, offset: float, bias_offset: float, start: float
) -> None:
    scheme = _scheme(package, name)
    run = scheme.RUN
    co = run.coordination
    assert (co.ca_prob, co.ca_bias, co.ca_lag, co.ca_start) == ("executed", True, 1, start)
    assert co.ca_offset == pytest.approx(bias_offset)
    learners = [build_learner(lc, run) for lc in run.learners]
    assert all(lc.exploration.offset == pytest.approx(offset) for lc in run.learners)
    coordination = COORDINATIONS.get(co.kind)(co, learners)
    coordination.start_episode()
    rng = np.random.default_rng(7)
    episodes, episode = scheme.EXPERIMENT["episodes"], 10
    temps = [learner.exploration_value(episode, episodes) for learner in learners]
    assert min(temps) > 0.3  # early enough that τ = offset + T_i differs clearly from a fixed τ = 1
    factors, expected = [], [start]
    for _ in range(3):
        # Q spread on the scale of each learner's τ, so that its probabilities are neither flat nor one-hot.
        qs = [rng.normal(0.0, 4.0 * (offset + t), lr.n_actions) for lr, t in zip(learners, temps, strict=True)]
        actions = [learner.act(q, t, rng.random(), 0.0, rng) for learner, q, t in zip(learners, qs, temps, strict=True)]
        factors.append(coordination.factor(qs, actions, rng))
        sigma = min(_boltzmann(q, offset + t)[a] - 1.0 / q.size for q, a, t in zip(qs, actions, temps, strict=True))
        c_new = (1.0 - sigma if co.kind == "cadec" else sigma) + bias_offset
        expected.append(min(max(c_new, 0.0), 1.0))
    # Lag 1: transition t uses the factor computed at s_t, i.e. the previous call's value.
    assert factors == pytest.approx(expected[:3], abs=1e-12)
