"""Sparse, lazy eligibility traces (facts §2.4) — O(active set) work per step.

Learner m's traces share the weights' row-major [feature, action] layout.  ``rows`` lists
the feature rows with a (possibly) non-zero trace (``in_list`` flags them).  True traces
are E = σ·Ẽ with a per-learner scale σ = ``sg[m, 0]``; true weights are
W + Ẽ·(G − G_last[row]) with G = ``sg[m, 1]`` = Σ_k step_k·σ_k.  Decay is then O(1) and
the weight update of all traced rows is deferred until a row is read (:func:`sync_active`)
or the scale is renormalised — algebraically identical to the eager update, with rounding
differences only.  At renormalisation rows with max|e| ≤ ``tol`` are dropped.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .packing import TRACE_ACC

RENORM = 1e-3
"""Trace scale below which Ẽ is renormalised (≈ every 50–110 steps for γλ ≈ 0.88–0.94);
bounds the cancellation error of the lazy sums to ~1e−13 relative."""


@njit(cache=True, inline="always")
def sync_row(W, E, glast, woff, foff, A, i, g_now):
    """Apply the pending weight change of row i: W[i] += Ẽ[i]·(G − G_last[i])."""
    d = g_now - glast[foff + i]
    if d != 0.0:
        base = woff + i * A
        for b in range(A):
            W[base + b] += E[base + b] * d
        glast[foff + i] = g_now


@njit(cache=True)
def sync_active(W, E, glast, woff, foff, A, idx, n, g_now):
    """Bring the weights of the active rows up to date before reading Q."""
    for e in range(n):
        sync_row(W, E, glast, woff, foff, A, idx[e], g_now)


@njit(cache=True)
def renormalise(W, E, glast, woff, foff, A, rows, in_list, nrows, g_now, scale, tol):
    """Flush all pending weight changes, fold ``scale`` into Ẽ and drop rows with
    max|e| ≤ tol; afterwards σ = 1 and G = 0.  Returns the new row count."""
    keep = 0
    for r in range(nrows):
        i = rows[foff + r]
        sync_row(W, E, glast, woff, foff, A, i, g_now)
        glast[foff + i] = 0.0
        base = woff + i * A
        big = 0.0
        for b in range(A):
            E[base + b] *= scale
            big = max(big, abs(E[base + b]))
        if big <= tol:
            in_list[foff + i] = 0
            for b in range(A):
                E[base + b] = 0.0
        else:
            rows[foff + keep] = i
            keep += 1
    return keep


@njit(cache=True)
def _touch(W, E, glast, woff, foff, A, idx, n, rows, in_list, nrows, g_now):
    """Sync the active rows and add new ones to the trace list; returns the row count."""
    for e in range(n):
        i = idx[e]
        if in_list[foff + i] == 0:
            in_list[foff + i] = 1
            rows[foff + nrows] = i
            nrows += 1
            glast[foff + i] = g_now
        else:
            sync_row(W, E, glast, woff, foff, A, i, g_now)
    return nrows


@njit(cache=True)
def trace_step(W, E, glast, sg, m, woff, foff, A, a, idx, phi, n, rows, in_list, nrows,
               mode, decay, gain, step, tol):
    """One trace line + weight update of learner m; returns the new trace-row count.

    ``mode`` TRACE_ACC: E ← decay·E + gain·Φ_a(s); W ← W + step·E.
    ``mode`` TRACE_REPL: E(s, a) ← φ (other actions of s untouched); W ← W + step·E;
    E ← decay·E.  ``step`` = c·α·δ (0 on a rejected update: traces only).
    """
    sig, g_now = sg[m, 0], sg[m, 1]
    if mode == TRACE_ACC:
        sig *= decay
        if sig < RENORM:
            nrows = renormalise(W, E, glast, woff, foff, A, rows, in_list, nrows, g_now,
                                sig, tol)
            sig, g_now = 1.0, 0.0
    nrows = _touch(W, E, glast, woff, foff, A, idx, n, rows, in_list, nrows, g_now)
    for e in range(n):
        j = woff + idx[e] * A + a
        if mode == TRACE_ACC:
            E[j] += gain * phi[e] / sig
        elif phi[e] > 0.0:
            E[j] = phi[e] / sig
    g_now += step * sig
    if mode != TRACE_ACC:
        sig *= decay
        if sig < RENORM:
            nrows = renormalise(W, E, glast, woff, foff, A, rows, in_list, nrows, g_now,
                                sig, tol)
            sig, g_now = 1.0, 0.0
    sg[m, 0] = sig
    sg[m, 1] = g_now
    return nrows


@njit(cache=True)
def clear_traces(W, E, glast, sg, m, woff, foff, A, rows, in_list, nrows):
    """Flush pending weight changes and zero the traces of learner m (episode start)."""
    renormalise(W, E, glast, woff, foff, A, rows, in_list, nrows, sg[m, 1], 0.0, np.inf)
    sg[m, 0] = 1.0
    sg[m, 1] = 0.0
