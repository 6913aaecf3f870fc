"""CA factor, lenient temperatures, trace-line constants and the lazy sparse traces."""

from __future__ import annotations

import numpy as np
import pytest

from drlspec.runtime.codes import TRACE_ACC, TRACE_REPL
from drlspec.runtime.traces import (
    clear_traces,
    lazy_q_single,
    lazy_q_values,
    sync_active,
    trace_step,
)
from drlspec.runtime.updates import (
    ca_factor,
    lenient_accept,
    lenient_min_temp,
    lenient_step,
    trace_constants,
)


def test_ca_factor_results_era_3dmc():
    assert ca_factor(True, 0.4, 1e-6, -np.inf, np.inf) == pytest.approx(0.6 + 1e-6)
    assert ca_factor(False, 0.4, 1e-6, -np.inf, np.inf) == pytest.approx(0.4 + 1e-6)


def test_ca_factor_bias_and_clip():
    # pushing form: σ = min(p − 1/N), +1e−6, clip [0, 1]
    sigma = min(0.2 - 1 / 3, 0.9 - 1 / 3)
    assert ca_factor(False, sigma, 1e-6, 0.0, 1.0) == 0.0
    assert ca_factor(True, sigma, 1e-6, 0.0, 1.0) == 1.0


def _rbf_case():
    idx = np.array([[0, 2]], np.int64)
    phi = np.array([[1.0, 0.5]])
    return idx, phi, 2, 1.5


def test_lenient_rbf_decay_and_pre_decay_test_value():
    idx, phi, n, tot = _rbf_case()
    T = np.ones(3 * 2)  # 3 features × 2 actions
    T[2 * 2 + 1] = 0.4
    ta = (1.0 * 1.0 + 0.5 * 0.4) / 1.5
    got = lenient_step(T, 0, 2, 1, idx, phi, 0, n, tot, 0.75, False)
    assert got == pytest.approx(ta)
    assert T[0 * 2 + 1] == pytest.approx(1.0 - 0.25 * ta * 1.0)
    assert T[2 * 2 + 1] == pytest.approx(0.4 - 0.25 * ta * 0.5)
    assert T[0] == 1.0 and T[1 * 2 + 1] == 1.0  # other action / inactive feature untouched


def test_lenient_tabular_post_decay_is_beta_times_t():
    T = np.full(4, 0.8)
    got = lenient_step(T, 0, 2, 0, np.array([[1]], np.int64), np.ones((1, 1)), 0, 1, 1.0, 0.9, True)
    assert got == pytest.approx(0.72) and T[2] == pytest.approx(0.72)


def test_lenient_clip_and_accept():
    T = np.full(2, 1.0)
    lenient_step(T, 0, 1, 0, np.array([[0, 1]], np.int64), np.array([[5.0, 5.0]]), 0, 2, 10.0, 0.0, False)
    assert np.all(T == 0.0)
    assert lenient_accept(0.1, 3.0, 1.0, 0.0)
    assert not lenient_accept(-0.1, 3.0, 1.0, 0.9)  # 1 − e^−3 = 0.95
    assert lenient_accept(-0.1, 3.0, 1.0, 0.96)
    assert lenient_accept(-0.1, 3.0, 0.0, 1e-9)  # T = 0: always accept


def test_lenient_min_temp():
    idx, phi, n, tot = _rbf_case()
    T = np.array([1.0, 0.2, 1.0, 1.0, 1.0, 0.5])
    assert lenient_min_temp(T, 0, 2, idx, phi, 0, n, tot) == pytest.approx((0.2 + 0.25) / 1.5)


@pytest.mark.parametrize(
    ("mode", "double", "accepted", "on_reject", "want"),
    [
        (TRACE_ACC, False, True, True, (0.9, 1.0, True)),
        (TRACE_ACC, True, True, True, (0.81, 1.9, True)),
        (TRACE_ACC, True, False, False, (0.9, 1.0, True)),
        (TRACE_ACC, False, False, False, (0.9, 1.0, False)),
        (TRACE_REPL, False, False, False, (0.9, 1.0, True)),
    ],
)
def test_trace_constants(mode, double, accepted, on_reject, want):
    got = trace_constants(mode, double, 0.9, accepted, on_reject)
    assert got[0] == pytest.approx(want[0]) and got[1] == pytest.approx(want[1])
    assert got[2] == want[2]


def _eager(mode, W, E, a, idx, phi, decay, gain, step):
    """Dense reference of the trace line + weight update (docs/code-facts.md §2.4)."""
    if mode == TRACE_ACC:
        E *= decay
        E[idx, a] += gain * phi
        W += step * E
    else:
        E[idx, a] = phi
        W += step * E
        E *= decay


@pytest.mark.parametrize(("mode", "A"), [(TRACE_ACC, 3), (TRACE_REPL, 3), (TRACE_ACC, 5)])
def test_lazy_traces_match_eager_dense(mode, A):
    rng = np.random.default_rng(5)
    F = 40
    W_ref, E_ref = np.zeros((F, A)), np.zeros((F, A))
    W, E, glast = np.zeros(F * A), np.zeros(F * A), np.zeros(F)
    sg = np.array([[1.0, 0.0]])
    rows, in_list, nrows = np.zeros(F, np.int64), np.zeros(F, np.uint8), 0
    for t in range(400):
        if t % 150 == 0:  # episode boundary
            clear_traces(W, E, glast, sg, 0, 0, 0, A, rows, in_list, nrows)
            nrows = 0
            E_ref[:] = 0
        n = int(rng.integers(1, 5))
        idx = rng.choice(F, n, replace=False).astype(np.int64)
        phi = rng.random(n) + (mode == TRACE_REPL)
        a, step = int(rng.integers(A)), float(rng.normal())
        decay, gain = (0.8, 1.0) if t % 3 else (0.64, 1.8)
        _eager(mode, W_ref, E_ref, a, idx, phi, decay, gain, step)
        nrows = trace_step(
            W,
            E,
            glast,
            sg,
            0,
            0,
            0,
            A,
            a,
            idx[None],
            phi[None],
            0,
            n,
            rows,
            in_list,
            nrows,
            mode,
            decay,
            gain,
            step,
            0.0,
        )
        probe = rng.choice(F, 6, replace=False).astype(np.int64)
        w_probe = rng.random((1, 6))
        q = np.zeros((1, A))
        lazy_q_values(W, E, glast, sg[0, 1], 0, 0, A, probe[None], w_probe, 0, 6, 2.0, q, 0)
        want = w_probe[0] @ W_ref[probe] / 2.0
        np.testing.assert_allclose(q[0], want, rtol=1e-9, atol=1e-9)
        q1 = lazy_q_single(W, E, glast, sg[0, 1], 0, 0, A, 1, probe[None], w_probe, 0, 6, 2.0)
        assert q1 == pytest.approx(want[1], rel=1e-9, abs=1e-9)
        sync_active(W, E, glast, 0, 0, A, probe[None], 0, 6, sg[0, 1])
        np.testing.assert_allclose(W.reshape(F, A)[probe], W_ref[probe], rtol=1e-9, atol=1e-9)
