"""The compiled SARSA kernel: one call runs one whole run (all episodes).

Environment functions are passed as numba *first-class functions* (``types.FunctionType``)
with fixed signatures (:data:`ENV_SIGS`), so the kernel is compiled once for every
environment and cached on disk (``cache=True``); a per-dispatcher specialisation would not
be cacheable.  Per step (facts §9): all learners act at s; the env executes the joint
action; each learner picks a' at s'; δ_m = r_m + γ Q_m(s', a'_m) − Q_m(s, a_m) (bootstrap
also on the terminal step); coordination (CA factor / lenient test); trace + weight update.

Performance notes: all work arrays are allocated once per run by :func:`run_kernel`; every
per-step helper is compiled without NRT reference counting (``_jit.hot``), so it cannot
allocate and pays no atomic inc/dec per array argument; feature work is proportional to the
sparse active set, and traces are lazy (:mod:`.traces`), so a step costs O(active set)
independently of how many trace rows are alive.  One kernel handles RBF and tabular
learners (a tabular cell is an active set of one feature with φ = 1).
"""

from __future__ import annotations

import numpy as np
from numba import njit, types

from ._jit import hot
from .features import rbf_active, tabular_index
from .kernel_steps import choose_all, coord_factor, update_all
from .packing import (
    F_RATE,
    F_X0,
    G_DOFF,
    G_KIND,
    G_NDIM,
    G_NFEAT,
    KIND_RBF,
    L_AOFF,
    L_COFF,
    L_FOFF,
    L_GROUP,
    L_NACT,
    L_NCTRL,
    L_SCHED,
    L_WOFF,
    P_BUDGET,
    P_MAXSTEPS,
    Q_ABORT,
    Q_CA0,
    Q_CUTOFF,
)
from .policy import schedule_value
from .traces import clear_traces

_arr = types.float64[::1]
_gen = types.NumPyRandomGeneratorType("gen")
ENV_SIGS = {
    "reset": types.void(_arr, _gen),
    "step": types.void(_arr, _arr, _gen, _arr),
    "rewards": types.void(_arr, _arr, _arr, _arr),
    "success": types.boolean(_arr),
    "failure": types.boolean(_arr),
}
"""Signatures every environment function is compiled to before it reaches the kernel."""


@hot
def features_all(s, slot, gi, di, cent, inv_width, cutoff, mu_buf, k_buf, act_idx, act_phi, act_n, act_sum):
    """φ(s) of every feature group into buffer ``slot`` (0/1) of the active-set arrays
    (rows slot·G + g; the last row is scratch space)."""
    n_groups = gi.shape[0]
    for g in range(n_groups):
        row = slot * n_groups + g
        if gi[g, G_KIND] == KIND_RBF:
            n, tot = rbf_active(
                s,
                di,
                gi[g, G_DOFF],
                gi[g, G_NDIM],
                cent,
                inv_width,
                cutoff,
                mu_buf,
                k_buf,
                act_idx,
                act_phi,
                row,
                2 * n_groups,
            )
        else:
            act_idx[row, 0] = tabular_index(s, di, gi[g, G_DOFF], gi[g, G_NDIM], cent)
            act_phi[row, 0] = 1.0
            n, tot = 1, 1.0
        act_n[row] = n
        act_sum[row] = tot


@hot
def _episode(
    reset, step, rewards, success, failure, ws, gi, di, cent, inv_width, li, lf, atab, ctrl, ip, fp, rng, xval, ret, cum
):
    """Run one episode; returns (steps, aborted) and accumulates returns into ``ret``."""
    (
        s,
        s2,
        avec,
        r,
        act_idx,
        act_phi,
        act_n,
        act_sum,
        mu_buf,
        k_buf,
        W,
        E,
        T,
        rows,
        in_list,
        nrows,
        qbuf,
        probs,
        a_cur,
        a_nxt,
        deltas,
        glast,
        sg,
        c_hist,
    ) = ws
    n_l = li.shape[0]
    for m in range(n_l):
        clear_traces(W, E, glast, sg, m, li[m, L_WOFF], li[m, L_FOFF], li[m, L_NACT], rows, in_list, nrows[m])
        nrows[m] = 0
    reset(s, rng)
    cutoff = fp[Q_CUTOFF]
    features_all(s, 0, gi, di, cent, inv_width, cutoff, mu_buf, k_buf, act_idx, act_phi, act_n, act_sum)
    choose_all(0, gi, li, lf, ip, W, E, glast, sg, T, act_idx, act_phi, act_n, act_sum, xval, qbuf, probs, a_cur, rng)
    c_hist[0] = fp[Q_CA0]
    c_hist[1] = fp[Q_CA0]
    cur = 0
    budget = ip[P_BUDGET]
    for t in range(ip[P_MAXSTEPS]):
        for j in range(avec.shape[0]):
            avec[j] = 0.0
        for m in range(n_l):
            nc = li[m, L_NCTRL]
            for j in range(nc):
                avec[ctrl[li[m, L_COFF] + j]] = atab[li[m, L_AOFF] + a_cur[m] * nc + j]
        step(s, avec, rng, s2)
        rewards(s, avec, s2, r)
        for m in range(n_l):
            ret[m] += r[m]
        cum[0] += 1
        nxt = 1 - cur
        features_all(s2, nxt, gi, di, cent, inv_width, cutoff, mu_buf, k_buf, act_idx, act_phi, act_n, act_sum)
        choose_all(
            nxt, gi, li, lf, ip, W, E, glast, sg, T, act_idx, act_phi, act_n, act_sum, xval, qbuf, probs, a_nxt, rng
        )
        c = coord_factor(nxt, gi, li, ip, fp, qbuf, probs, a_nxt, c_hist, rng)
        update_all(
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
        )
        done = success(s2) or failure(s2)
        for j in range(s.shape[0]):
            s[j] = s2[j]
        for m in range(n_l):
            a_cur[m] = a_nxt[m]
        cur = nxt
        if done:
            return t + 1, False
        if budget > 0 and cum[0] > budget:
            return t + 1, True
    return ip[P_MAXSTEPS], False


@njit(cache=True)
def run_kernel(
    reset,
    step,
    rewards,
    success,
    failure,
    n_state,
    n_adims,
    gi,
    di,
    cent,
    inv_width,
    li,
    lf,
    atab,
    ctrl,
    ip,
    fp,
    rng,
    out_ret,
    out_steps,
):
    """Run all ``out_steps.shape[0]`` episodes of one run; fills out_ret[E, M], out_steps[E]."""
    n_g, n_l = gi.shape[0], li.shape[0]
    fmax = 1
    n_w = 0
    n_f = 0
    amax = 1
    for g in range(n_g):
        fmax = max(fmax, gi[g, G_NFEAT])
    for m in range(n_l):
        nf = gi[li[m, L_GROUP], G_NFEAT]
        n_w += nf * li[m, L_NACT]
        n_f += nf
        amax = max(amax, li[m, L_NACT])
    sg = np.zeros((n_l, 2))
    sg[:, 0] = 1.0
    ws = (
        np.zeros(n_state),
        np.zeros(n_state),
        np.zeros(n_adims),
        np.zeros(n_l),
        np.zeros((2 * n_g + 1, fmax), np.int64),
        np.zeros((2 * n_g + 1, fmax)),
        np.zeros(2 * n_g, np.int64),
        np.zeros(2 * n_g),
        np.zeros(cent.shape[0]),
        np.zeros(cent.shape[0], np.int64),
        np.zeros(n_w),
        np.zeros(n_w),
        np.ones(n_w),
        np.zeros(n_f, np.int64),
        np.zeros(n_f, np.uint8),
        np.zeros(n_l, np.int64),
        np.zeros((n_l, amax)),
        np.zeros(amax),
        np.zeros(n_l, np.int64),
        np.zeros(n_l, np.int64),
        np.zeros(n_l),
        np.zeros(n_f),
        sg,
        np.zeros(2),
    )
    n_ep = out_steps.shape[0]
    xval = np.zeros(n_l)
    cum = np.zeros(1, np.int64)
    aborted = False
    for ep in range(n_ep):
        if aborted:
            out_steps[ep] = ip[P_MAXSTEPS]
            out_ret[ep, :] = fp[Q_ABORT]
            continue
        for m in range(n_l):
            xval[m] = schedule_value(li[m, L_SCHED], lf[m, F_X0], lf[m, F_RATE], ep, n_ep)
        ret = out_ret[ep]
        ret[:] = 0.0
        steps, aborted = _episode(
            reset,
            step,
            rewards,
            success,
            failure,
            ws,
            gi,
            di,
            cent,
            inv_width,
            li,
            lf,
            atab,
            ctrl,
            ip,
            fp,
            rng,
            xval,
            ret,
            cum,
        )
        out_steps[ep] = steps
        if aborted:
            out_steps[ep] = ip[P_MAXSTEPS]
            out_ret[ep, :] = fp[Q_ABORT]
