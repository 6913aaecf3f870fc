"""Per-step stages of the kernel: action choice, CA factor, SARSA updates (all njit).

Active sets live in two buffers (``slot`` 0/1 = s or s'); row ``slot·G + g`` holds group g.
``qbuf[m]`` holds Q_m(s', ·) after :func:`choose_all` and is reused by the later stages.
"""

from __future__ import annotations

import numpy as np

from ._jit import hot
from .packing import (
    COORD,
    F_ALPHA,
    F_GAMMA,
    F_LAM,
    F_SMOFF,
    F_SMSCALE,
    L_DOUBLE,
    L_EXPL,
    L_FOFF,
    L_GROUP,
    L_MAXSUB,
    L_NACT,
    L_SMFORM,
    L_TIES,
    L_TRACE,
    L_WOFF,
    P_BIAS,
    P_CAPROB,
    P_COORD,
    P_LAG,
    P_LENALLNEG,
    P_LENPOST,
    P_LENREJ,
    P_SYNC,
    Q_CAHI,
    Q_CALO,
    Q_CAOFF,
    Q_CAT,
    Q_LENBETA,
    Q_LENK,
    Q_TRTOL,
    TRACE_NONE,
)
from .policy import SM_LENIENT_RBF, SM_PLAIN, egreedy, sample, softmax_probs
from .traces import lazy_q_single, lazy_q_values, trace_step
from .updates import (
    ca_factor,
    lenient_accept,
    lenient_min_temp,
    lenient_step,
    no_trace_update,
    trace_constants,
)

CO_CADEC, CO_CAINC, CO_LENIENT = COORD["cadec"], COORD["cainc"], COORD["lenient"]


@hot
def choose_all(
    slot, gi, li, lf, ip, W, E, glast, sg, T, act_idx, act_phi, act_n, act_sum, xval, qbuf, probs, a_out, rng
):
    """Compute Q_m(s, ·) into qbuf[m] and pick every learner's action at s."""
    n_g = gi.shape[0]
    sync = ip[P_SYNC] != 0
    u_shared = rng.random() if sync else 0.0
    for m in range(li.shape[0]):
        row = slot * n_g + li[m, L_GROUP]
        n_a, woff = li[m, L_NACT], li[m, L_WOFF]
        n, tot = act_n[row], act_sum[row]
        lazy_q_values(W, E, glast, sg[m, 1], woff, li[m, L_FOFF], n_a, act_idx, act_phi, row, n, tot, qbuf, m)
        u = u_shared if sync else rng.random()
        if li[m, L_EXPL] == 0:
            a_out[m] = egreedy(qbuf, m, n_a, xval[m], u, li[m, L_TIES], rng)
            continue
        form = li[m, L_SMFORM]
        tmin = 0.0
        if form >= SM_LENIENT_RBF:
            tmin = lenient_min_temp(T, woff, n_a, act_idx, act_phi, row, n, tot)
        softmax_probs(qbuf, m, n_a, form, xval[m], lf[m, F_SMOFF], lf[m, F_SMSCALE], tmin, li[m, L_MAXSUB] != 0, probs)
        a_out[m] = sample(probs, n_a, u)


@hot
def coord_factor(slot, gi, li, ip, fp, qbuf, probs, a_nxt, c_hist, rng):
    """CA factor for the current transition (1 unless CAdec/CAinc); updates ``c_hist``.

    c_hist[0] = c(s_t), c_hist[1] = c(s_{t−1}); the new value is c(s_{t+1}) computed from
    Q(s_{t+1}, ·) in ``qbuf``; ``P_LAG`` selects which of the three the transition uses.
    """
    kind = ip[P_COORD]
    if kind != CO_CADEC and kind != CO_CAINC:
        return 1.0
    sigma = np.inf
    for m in range(li.shape[0]):
        n_a = li[m, L_NACT]
        softmax_probs(qbuf, m, n_a, SM_PLAIN, fp[Q_CAT], 0.0, 1.0, 0.0, True, probs)
        b = a_nxt[m] if ip[P_CAPROB] != 0 else sample(probs, n_a, rng.random())
        p = probs[b] - (1.0 / n_a if ip[P_BIAS] != 0 else 0.0)
        sigma = min(sigma, p)
    c_new = ca_factor(kind == CO_CADEC, sigma, fp[Q_CAOFF], fp[Q_CALO], fp[Q_CAHI])
    lag = ip[P_LAG]
    c = c_new if lag == 0 else (c_hist[0] if lag == 1 else c_hist[1])
    c_hist[1] = c_hist[0]
    c_hist[0] = c_new
    return c


@hot
def _accept(delta, temp, k, forced, rng):
    """Lenient acceptance; draws u only for non-positive δ."""
    if forced or delta > 0.0:
        return True
    return lenient_accept(delta, k, temp, rng.random())


@hot
def update_all(
    cur,
    gi,
    li,
    lf,
    ip,
    fp,
    W,
    E,
    glast,
    sg,
    T,
    rows,
    in_list,
    nrows,
    act_idx,
    act_phi,
    act_n,
    act_sum,
    qbuf,
    r,
    a_cur,
    a_nxt,
    deltas,
    c,
    rng,
):
    """TD errors of all learners, lenient acceptance, trace and weight updates."""
    n_g, n_l = gi.shape[0], li.shape[0]
    all_neg = ip[P_LENALLNEG] != 0
    for m in range(n_l):
        row = cur * n_g + li[m, L_GROUP]
        woff, n_a = li[m, L_WOFF], li[m, L_NACT]
        qsa = lazy_q_single(
            W, E, glast, sg[m, 1], woff, li[m, L_FOFF], n_a, a_cur[m], act_idx, act_phi, row, act_n[row], act_sum[row]
        )
        deltas[m] = r[m] + lf[m, F_GAMMA] * qbuf[m, a_nxt[m]] - qsa
        all_neg = all_neg and deltas[m] < 0.0
    lenient = ip[P_COORD] == CO_LENIENT
    for m in range(n_l):
        row = cur * n_g + li[m, L_GROUP]
        n_a, woff, a = li[m, L_NACT], li[m, L_WOFF], a_cur[m]
        n, tot = act_n[row], act_sum[row]
        accepted = True
        if lenient:
            temp = lenient_step(T, woff, n_a, a, act_idx, act_phi, row, n, tot, fp[Q_LENBETA], ip[P_LENPOST] != 0)
            accepted = _accept(deltas[m], temp, fp[Q_LENK], all_neg, rng)
        step = c * lf[m, F_ALPHA] * deltas[m] if accepted else 0.0
        mode = li[m, L_TRACE]
        if mode == TRACE_NONE:
            if accepted:
                no_trace_update(W, woff, n_a, a, act_idx, act_phi, row, n, step)
            continue
        gl = lf[m, F_GAMMA] * lf[m, F_LAM]
        decay, gain, run = trace_constants(mode, li[m, L_DOUBLE] != 0, gl, accepted, ip[P_LENREJ] != 0)
        if run:
            nrows[m] = trace_step(
                W,
                E,
                glast,
                sg,
                m,
                woff,
                li[m, L_FOFF],
                n_a,
                a,
                act_idx,
                act_phi,
                row,
                n,
                rows,
                in_list,
                nrows[m],
                mode,
                decay,
                gain,
                step,
                fp[Q_TRTOL],
            )
