"""Per-step stages of the kernel: features, action choice, CA factor, SARSA updates (njit).

Every stage reads the named records of :mod:`.packing` (``fg`` feature groups, ``lr``
learners, ``prm`` run parameters) and the :class:`.workspace.Workspace` ``ws``.
``ws.qbuf[m]`` holds Q_m(s', ·) after :func:`choose_all` and is reused by the later stages.
"""

from __future__ import annotations

import numpy as np

from ._jit import hot
from .codes import (
    COORD_CADEC,
    COORD_CAINC,
    COORD_LENIENT,
    F_ALPHA,
    F_GAMMA,
    F_LAM,
    F_SMOFF,
    F_SMSCALE,
    G_DOFF,
    G_KIND,
    G_NDIM,
    KIND_RBF,
    L_DOUBLE,
    L_EXPL,
    L_FIRST,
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
    SM_LENIENT_RBF,
    SM_PLAIN,
    TRACE_NONE,
)
from .features import rbf_active, tabular_index
from .policy import egreedy, sample, softmax_probs
from .traces import lazy_q_single, lazy_q_values, trace_step
from .updates import ca_factor, lenient_accept, lenient_min_temp, lenient_step, no_trace_update, trace_constants


@hot
def features_all(s, slot, fg, cutoff, ws):
    """φ(s) of every feature group into buffer ``slot`` (0/1) of the active-set arrays."""
    gi = fg.groups
    n_groups = gi.shape[0]
    for g in range(n_groups):
        row = slot * n_groups + g
        if gi[g, G_KIND] == KIND_RBF:
            n, tot = rbf_active(
                s,
                fg.dims,
                gi[g, G_DOFF],
                gi[g, G_NDIM],
                fg.centres,
                fg.inv_widths,
                cutoff,
                ws.mu_buf,
                ws.k_buf,
                ws.act_idx,
                ws.act_phi,
                row,
                2 * n_groups,
            )
        else:
            ws.act_idx[row, 0] = tabular_index(s, fg.dims, gi[g, G_DOFF], gi[g, G_NDIM], fg.centres)
            ws.act_phi[row, 0] = 1.0
            n, tot = 1, 1.0
        ws.act_n[row] = n
        ws.act_sum[row] = tot


@hot
def choose_all(slot, fg, lr, prm, ws, xval, fval, first, a_out, rng):
    """Compute Q_m(s, ·) into ws.qbuf[m] and pick every learner's action at s.

    At an episode's ``first`` state a learner with a first-action schedule is ε-greedy with
    ε = ``fval[m]`` (same test number ``u``, same draw order as its other choices).
    """
    li, lf = lr.ints, lr.floats
    n_g = fg.groups.shape[0]
    sync = prm.ints[P_SYNC] != 0
    u_shared = rng.random() if sync else 0.0
    for m in range(li.shape[0]):
        row = slot * n_g + li[m, L_GROUP]
        n_a, woff = li[m, L_NACT], li[m, L_WOFF]
        n, tot = ws.act_n[row], ws.act_sum[row]
        lazy_q_values(
            ws.W, ws.E, ws.glast, ws.sg[m, 1], woff, li[m, L_FOFF], n_a, ws.act_idx, ws.act_phi, row, n, tot, ws.qbuf, m
        )
        u = u_shared if sync else rng.random()
        if first and li[m, L_FIRST] != 0:
            a_out[m] = egreedy(ws.qbuf, m, n_a, fval[m], u, li[m, L_TIES], rng)
            continue
        if li[m, L_EXPL] == 0:
            a_out[m] = egreedy(ws.qbuf, m, n_a, xval[m], u, li[m, L_TIES], rng)
            continue
        form = li[m, L_SMFORM]
        tmin = 0.0
        if form >= SM_LENIENT_RBF:
            tmin = lenient_min_temp(ws.T, woff, n_a, ws.act_idx, ws.act_phi, row, n, tot)
        softmax_probs(
            ws.qbuf, m, n_a, form, xval[m], lf[m, F_SMOFF], lf[m, F_SMSCALE], tmin, li[m, L_MAXSUB] != 0, ws.probs
        )
        a_out[m] = sample(ws.probs, n_a, u)


@hot
def coord_factor(lr, prm, ws, xval, rng):
    """CA factor for the current transition (1 unless CAdec/CAinc); updates ``ws.c_hist``.

    c_hist[0] = c(s_t), c_hist[1] = c(s_{t−1}); the new value is c(s_{t+1}) computed from
    Q(s_{t+1}, ·) in ``ws.qbuf``; ``P_LAG`` selects which of the three the transition uses.
    The executed action's probability is that of the softmax it was drawn from (the learner's
    form and decayed temperature ``xval``); an ε-greedy learner's is Boltzmann(``Q_CAT``).
    """
    li, lf, ip, fp = lr.ints, lr.floats, prm.ints, prm.floats
    kind = ip[P_COORD]
    if kind != COORD_CADEC and kind != COORD_CAINC:
        return 1.0
    sigma = np.inf
    for m in range(li.shape[0]):
        n_a = li[m, L_NACT]
        if ip[P_CAPROB] != 0 and li[m, L_EXPL] != 0:
            form, offset, scale, shift = li[m, L_SMFORM], lf[m, F_SMOFF], lf[m, F_SMSCALE], li[m, L_MAXSUB] != 0
            softmax_probs(ws.qbuf, m, n_a, form, xval[m], offset, scale, 0.0, shift, ws.probs)
        else:
            softmax_probs(ws.qbuf, m, n_a, SM_PLAIN, fp[Q_CAT], 0.0, 1.0, 0.0, True, ws.probs)
        b = ws.a_nxt[m] if ip[P_CAPROB] != 0 else sample(ws.probs, n_a, rng.random())
        p = ws.probs[b] - (1.0 / n_a if ip[P_BIAS] != 0 else 0.0)
        sigma = min(sigma, p)
    c_new = ca_factor(kind == COORD_CADEC, sigma, fp[Q_CAOFF], fp[Q_CALO], fp[Q_CAHI])
    lag = ip[P_LAG]
    c_hist = ws.c_hist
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
def _td_errors(cur, n_g, lr, ws):
    """δ_m = r_m + γ Q_m(s', a'_m) − Q_m(s, a_m) into ws.deltas; True if every δ < 0."""
    li, lf = lr.ints, lr.floats
    all_neg = True
    for m in range(li.shape[0]):
        row = cur * n_g + li[m, L_GROUP]
        qsa = lazy_q_single(
            ws.W,
            ws.E,
            ws.glast,
            ws.sg[m, 1],
            li[m, L_WOFF],
            li[m, L_FOFF],
            li[m, L_NACT],
            ws.a_cur[m],
            ws.act_idx,
            ws.act_phi,
            row,
            ws.act_n[row],
            ws.act_sum[row],
        )
        ws.deltas[m] = ws.r[m] + lf[m, F_GAMMA] * ws.qbuf[m, ws.a_nxt[m]] - qsa
        all_neg = all_neg and ws.deltas[m] < 0.0
    return all_neg


@hot
def update_all(cur, fg, lr, prm, ws, c, rng, ramp):
    """TD errors of all learners, lenient acceptance, trace and weight updates.

    Learner m's step is (c·ramp[m])·α·δ_m: ``ramp`` holds the per-episode learning-rate
    ramp factors (:mod:`.episode_rules`; 1 without a ramp, which leaves c·α·δ unchanged).
    """
    li, lf, ip, fp = lr.ints, lr.floats, prm.ints, prm.floats
    n_g = fg.groups.shape[0]
    all_neg = _td_errors(cur, n_g, lr, ws) and ip[P_LENALLNEG] != 0
    lenient = ip[P_COORD] == COORD_LENIENT
    for m in range(li.shape[0]):
        row = cur * n_g + li[m, L_GROUP]
        n_a, woff, a = li[m, L_NACT], li[m, L_WOFF], ws.a_cur[m]
        n = ws.act_n[row]
        accepted = True
        if lenient:
            temp = lenient_step(
                ws.T, woff, n_a, a, ws.act_idx, ws.act_phi, row, n, ws.act_sum[row], fp[Q_LENBETA], ip[P_LENPOST] != 0
            )
            accepted = _accept(ws.deltas[m], temp, fp[Q_LENK], all_neg, rng)
        step = (c * ramp[m]) * lf[m, F_ALPHA] * ws.deltas[m] if accepted else 0.0
        mode = li[m, L_TRACE]
        if mode == TRACE_NONE:
            if accepted:
                no_trace_update(ws.W, woff, n_a, a, ws.act_idx, ws.act_phi, row, n, step)
            continue
        gl = lf[m, F_GAMMA] * lf[m, F_LAM]
        decay, gain, run = trace_constants(mode, li[m, L_DOUBLE] != 0, gl, accepted, ip[P_LENREJ] != 0)
        if run:
            ws.nrows[m] = trace_step(
                ws.W,
                ws.E,
                ws.glast,
                ws.sg,
                m,
                woff,
                li[m, L_FOFF],
                n_a,
                a,
                ws.act_idx,
                ws.act_phi,
                row,
                n,
                ws.rows,
                ws.in_list,
                ws.nrows[m],
                mode,
                decay,
                gain,
                step,
                fp[Q_TRTOL],
            )
