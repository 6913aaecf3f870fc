"""Sparse, lazy eligibility traces (docs/code-facts.md §2.4) — O(active set) work per step.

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

from ._jit import hot
from .codes import TRACE_ACC

RENORM = 1e-3
"""Trace scale below which Ẽ is renormalised (≈ every 50–110 steps for γλ ≈ 0.88–0.94);
bounds the cancellation error of the lazy sums to ~1e−13 relative."""


@hot
def sync_active(W, E, glast, woff, foff, A, act_idx, row, n, g_now):
    """Bring the weights of the active rows up to date before reading Q:
    W[i] += Ẽ[i]·(G − G_last[i]) for every active row i.

    (Row loops are written out inline everywhere: a numba call per row costs ~25 ns.)
    """
    for e in range(n):
        i = act_idx[row, e]
        d = g_now - glast[foff + i]
        if d != 0.0:
            base = woff + i * A
            for b in range(A):
                W[base + b] += E[base + b] * d
            glast[foff + i] = g_now


@hot
def renormalise(W, E, glast, woff, foff, A, rows, in_list, nrows, g_now, scale, tol):
    """Flush all pending weight changes, fold ``scale`` into Ẽ and drop rows with
    max|e| ≤ tol; afterwards σ = 1 and G = 0.  Returns the new row count."""
    keep = 0
    for r in range(nrows):
        i = rows[foff + r]
        d = g_now - glast[foff + i]
        glast[foff + i] = 0.0
        base = woff + i * A
        big = 0.0
        for b in range(A):
            W[base + b] += E[base + b] * d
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


@hot
def _lazy_q3(W, E, glast, g_now, woff, foff, act_idx, act_phi, row, n, inv, out, m):
    """:func:`lazy_q_values` for three actions with register accumulators."""
    q0 = 0.0
    q1 = 0.0
    q2 = 0.0
    for e in range(n):
        i = act_idx[row, e]
        j = woff + i * 3
        d = g_now - glast[foff + i]
        p = act_phi[row, e]
        q0 += p * (W[j] + E[j] * d)
        q1 += p * (W[j + 1] + E[j + 1] * d)
        q2 += p * (W[j + 2] + E[j + 2] * d)
    out[m, 0] = q0 * inv
    out[m, 1] = q1 * inv
    out[m, 2] = q2 * inv


@hot
def lazy_q_values(W, E, glast, g_now, woff, foff, A, act_idx, act_phi, row, n, phisum, out, m):
    """out[m, a] = Σφ W_true[i, a]/Σφ with W_true = W + Ẽ·(G − G_last) computed on the fly
    (read-only: rows are synced only before their traces change)."""
    inv = 1.0 / phisum
    if A == 3:
        _lazy_q3(W, E, glast, g_now, woff, foff, act_idx, act_phi, row, n, inv, out, m)
        return
    for a in range(A):
        acc = 0.0
        for e in range(n):
            i = act_idx[row, e]
            j = woff + i * A + a
            acc += act_phi[row, e] * (W[j] + E[j] * (g_now - glast[foff + i]))
        out[m, a] = acc * inv


@hot
def lazy_q_single(W, E, glast, g_now, woff, foff, A, a, act_idx, act_phi, row, n, phisum):
    """Q(s, a) with on-the-fly weights (see :func:`lazy_q_values`)."""
    acc = 0.0
    for e in range(n):
        i = act_idx[row, e]
        j = woff + i * A + a
        acc += act_phi[row, e] * (W[j] + E[j] * (g_now - glast[foff + i]))
    return acc / phisum


@hot
def trace_step(
    W, E, glast, sg, m, woff, foff, A, a, act_idx, act_phi, row, n, rows, in_list, nrows, mode, decay, gain, step, tol
):
    """One trace line + weight update of learner m; returns the new trace-row count.

    ``mode`` TRACE_ACC: E ← decay·E + gain·Φ_a(s); W ← W + step·E.
    ``mode`` TRACE_REPL: E(s, a) ← φ (other actions of s untouched); W ← W + step·E;
    E ← decay·E.  ``step`` = c·α·δ (0 on a rejected update: traces only).
    """
    sig, g_now = sg[m, 0], sg[m, 1]
    if mode == TRACE_ACC:
        sig *= decay
        if sig < RENORM:
            nrows = renormalise(W, E, glast, woff, foff, A, rows, in_list, nrows, g_now, sig, tol)
            sig, g_now = 1.0, 0.0
    gs = gain / sig
    rs = 1.0 / sig
    for e in range(n):
        i = act_idx[row, e]
        base = woff + i * A
        if in_list[foff + i] == 0:  # new row: Ẽ row is 0, so the sync below adds 0
            in_list[foff + i] = 1
            rows[foff + nrows] = i
            nrows += 1
        d = g_now - glast[foff + i]
        glast[foff + i] = g_now
        for b in range(A):
            W[base + b] += E[base + b] * d
        p = act_phi[row, e]
        if mode == TRACE_ACC:
            E[base + a] += gs * p
        elif p > 0.0:
            E[base + a] = p * rs
    g_now += step * sig
    if mode != TRACE_ACC:
        sig *= decay
        if sig < RENORM:
            nrows = renormalise(W, E, glast, woff, foff, A, rows, in_list, nrows, g_now, sig, tol)
            sig, g_now = 1.0, 0.0
    sg[m, 0] = sig
    sg[m, 1] = g_now
    return nrows


@hot
def clear_traces(W, E, glast, sg, m, woff, foff, A, rows, in_list, nrows):
    """Flush pending weight changes and zero the traces of learner m (episode start)."""
    renormalise(W, E, glast, woff, foff, A, rows, in_list, nrows, sg[m, 1], 0.0, np.inf)
    sg[m, 0] = 1.0
    sg[m, 1] = 0.0
