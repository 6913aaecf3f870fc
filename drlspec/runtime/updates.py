"""Per-learner update primitives: Q over an active set, SARSA(0), lenient temperatures,
the cooperative-adaptive (CA) factor and the trace-line constants (docs/code-facts.md §2.4, §10.1, §10.2).

Weights and temperatures of learner m live in flat arrays at ``woff`` with row-major
[feature, action] layout (``A`` actions per row).  Traces: :mod:`.traces`.
"""

from __future__ import annotations

import numpy as np

from ._jit import hot
from .codes import TRACE_REPL


@hot
def q_single(W, woff, A, a, act_idx, act_phi, row, n, phisum):
    """Q(s, a) over the active set of s (row ``row``)."""
    acc = 0.0
    for e in range(n):
        acc += act_phi[row, e] * W[woff + act_idx[row, e] * A + a]
    return acc / phisum


@hot
def no_trace_update(W, woff, A, a, act_idx, act_phi, row, n, step):
    """SARSA(0): W[:, a] ← W[:, a] + step·φ (tabular: Q(s,a) ← Q(s,a) + c·α·δ)."""
    for e in range(n):
        W[woff + act_idx[row, e] * A + a] += step * act_phi[row, e]


@hot
def lenient_step(T, woff, A, a, act_idx, act_phi, row, n, phisum, beta, post):
    """Lenient temperature of (s, a) and its decay; returns the temperature for the test.

    T_a(s) = Σφ T[:, a]/Σφ; T[:, a] ← clip(T[:, a] − (1 − β)·T_a(s)·φ, 0, 1).  Returns the
    pre-decay T_a(s), or the post-decay one if ``post`` (tabular: β·T(s, a)).
    """
    ta = q_single(T, woff, A, a, act_idx, act_phi, row, n, phisum)
    k = (1.0 - beta) * ta
    for e in range(n):
        j = woff + act_idx[row, e] * A + a
        T[j] = min(max(T[j] - k * act_phi[row, e], 0.0), 1.0)
    if post:
        return q_single(T, woff, A, a, act_idx, act_phi, row, n, phisum)
    return ta


@hot
def lenient_accept(delta, k, temp, u):
    """Accept if δ > 0 or u > 1 − exp(−k·T)."""
    return delta > 0.0 or u > 1.0 - np.exp(-k * temp)


@hot
def lenient_min_temp(T, woff, A, act_idx, act_phi, row, n, phisum):
    """min_b T_b(s) (interpolated) — the lenient softmax temperature."""
    best = np.inf
    for b in range(A):
        best = min(best, q_single(T, woff, A, b, act_idx, act_phi, row, n, phisum))
    return best


@hot
def ca_factor(kind_dec, sigma, offset, lo, hi):
    """c = 1 − σ + offset (CAdec) or σ + offset (CAinc), clipped to [lo, hi]."""
    c = 1.0 - sigma + offset if kind_dec else sigma + offset
    return min(max(c, lo), hi)


@hot
def trace_constants(mode, double, gl, accepted, trace_on_reject):
    """(decay, gain, run) of the trace line for one transition (docs/code-facts.md §2.4).

    Accumulating single: E ← γλE + Φ.  Results-era double on an accepted update:
    E ← (γλ)²E + (1 + γλ)Φ; on a lenient rejection only the first line runs.  Single form on
    a rejection: the line runs iff ``trace_on_reject``.  Replacing traces always run.
    """
    if mode == TRACE_REPL:
        return gl, 1.0, True
    if accepted:
        if double:
            return gl * gl, 1.0 + gl, True
        return gl, 1.0, True
    return gl, 1.0, bool(double or trace_on_reject)
