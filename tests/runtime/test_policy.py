"""Exploration: schedules, tie-breaking, softmax forms."""

from __future__ import annotations

import numpy as np
import pytest

from drlspec.runtime.codes import (
    SCHED_EXP,
    SCHED_MULT,
    SCHED_PCT5,
    SM_LENIENT_RBF,
    SM_LENIENT_TAB,
    SM_MAXABS,
    SM_PLAIN,
    TIES_FIRST,
    TIES_RANDOM,
)
from drlspec.runtime.policy import (
    egreedy,
    greedy,
    sample,
    schedule_value,
    softmax_probs,
)


def test_schedules():
    assert schedule_value(SCHED_MULT, 0.06, 0.99, 0, 300) == 0.06
    assert schedule_value(SCHED_MULT, 0.06, 0.99, 300, 300) == pytest.approx(0.06 * 0.99**300)
    assert schedule_value(SCHED_EXP, 2.0, 3.0, 150, 300) == pytest.approx(2 * np.exp(-1.5))
    # "5 % after E/decay": x0·0.05 at i = E/decay
    assert schedule_value(SCHED_PCT5, 1.0, 4.0, 75, 300) == pytest.approx(0.05)


def test_random_ties_are_uniform():
    rng = np.random.Generator(np.random.PCG64(3))
    q = np.array([1.0, 3.0, 3.0, 0.0, 3.0])
    picks = np.array([greedy(q[None], 0, 5, TIES_RANDOM, rng) for _ in range(6000)])
    counts = np.bincount(picks, minlength=5)
    assert counts[0] == counts[3] == 0
    assert all(abs(c - 2000) < 200 for c in counts[[1, 2, 4]])


def test_first_index_ties():
    rng = np.random.Generator(np.random.PCG64(3))
    q = np.array([1.0, 3.0, 3.0])
    assert {greedy(q[None], 0, 3, TIES_FIRST, rng) for _ in range(50)} == {1}


def test_egreedy_uses_supplied_u():
    rng = np.random.Generator(np.random.PCG64(0))
    q = np.array([0.0, 1.0, 0.0])
    assert egreedy(q[None], 0, 3, 0.1, 0.5, TIES_RANDOM, rng) == 1
    picks = {egreedy(q[None], 0, 3, 0.1, 0.05, TIES_RANDOM, rng) for _ in range(200)}
    assert picks == {0, 1, 2}


def _probs(q, form, temp=0.0, offset=0.0, scale=1.0, tmin=0.0, maxsub=True):
    out = np.zeros(len(q))
    q2 = np.asarray(q, float)[None]
    softmax_probs(q2, 0, len(q), form, temp, offset, scale, tmin, maxsub, out)
    return out


def test_softmax_forms():
    q = np.array([-1.0, 0.5, 0.2])
    ref = np.exp((q - q.max()) / (1.0 + 0.3))
    assert np.allclose(_probs(q, SM_PLAIN, 0.3, 1.0), ref / ref.sum())
    ref = np.exp((q - q.max()) / 1.0 / 0.5)
    assert np.allclose(_probs(q, SM_MAXABS, 0.5), ref / ref.sum())
    ref = np.exp(q / (0.01 + 0.2))
    assert np.allclose(_probs(q, SM_LENIENT_RBF, 0, 0.01, 1.0, 0.2), ref / ref.sum())
    ref = np.exp((q - q.max()) * 1.5 * (1e-5 + 1 - 0.4))
    assert np.allclose(_probs(q, SM_LENIENT_TAB, 0, 1e-5, 1.5, 0.4), ref / ref.sum())


def test_softmax_underflow_falls_back_to_uniform():
    p = _probs([-2000.0, -3000.0], SM_LENIENT_RBF, 0, 0.01, 1.0, 0.0, maxsub=False)
    assert np.allclose(p, 0.5)


def test_sample_inverse_cdf():
    p = np.array([0.2, 0.5, 0.3])
    assert [sample(p, 3, u) for u in (0.1, 0.2, 0.69, 0.71, 0.999999)] == [0, 1, 1, 2, 2]
