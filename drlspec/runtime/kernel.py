"""The compiled SARSA kernel: one call runs one whole run (all episodes).

Environment functions are passed as numba *first-class functions* (``types.FunctionType``)
with fixed signatures (:data:`ENV_SIGS`), and the configuration as the named array records
of :mod:`.packing`, so the kernel is compiled once for every environment and configuration
and cached on disk (``cache=True``); a per-dispatcher specialisation would not be cacheable.
Per step (docs/code-facts.md §9): all learners act at s; the env executes the joint action; each learner
picks a' at s' (which CoSh/NeASh may replace, :mod:`.kernel_transfer`);
δ_m = r_m + γ Q_m(s', a'_m) − Q_m(s, a_m) (bootstrap also on the terminal step); coordination
(CA factor / lenient test); trace + weight update.  The same algorithm, written as readable
Python over the runtime's protocols, is :mod:`.reference`.

Performance notes: all work arrays are allocated once per run (:class:`.workspace.Workspace`);
every per-step helper is compiled without NRT reference counting (``_jit.hot``), so it cannot
allocate and pays no atomic inc/dec per array argument; feature work is proportional to the
sparse active set, and traces are lazy (:mod:`.traces`), so a step costs O(active set)
independently of how many trace rows are alive.  One kernel handles RBF and tabular
learners (a tabular cell is an active set of one feature with φ = 1).
"""

from __future__ import annotations

import numpy as np
from numba import njit, types

from ._jit import hot
from .codes import (
    F_FRATE,
    F_FX0,
    F_QINIT,
    F_RATE,
    F_X0,
    G_NFEAT,
    L_AOFF,
    L_COFF,
    L_FOFF,
    L_FSCHED,
    L_GROUP,
    L_NACT,
    L_NCTRL,
    L_SCHED,
    L_WOFF,
    OUTCOME_FAILURE,
    OUTCOME_SUCCESS,
    P_BUDGET,
    P_CUTSTEPS,
    P_MAXSTEPS,
    Q_ABORT,
    Q_CA0,
    Q_CUTAFTER,
    Q_CUTOFF,
)
from .episode_rules import abort_from, advance_ramps, fix_first_actions, start_ramp
from .kernel_steps import choose_all, coord_factor, features_all, update_all
from .kernel_transfer import transfer_probability, transfer_select
from .policy import schedule_value
from .traces import clear_traces
from .workspace import new_workspace

_arr = types.float64[::1]
_gen = types.NumPyRandomGeneratorType("gen")
ENV_SIGS = {
    "reset": types.void(_arr, _gen),
    "step": types.void(_arr, _arr, _gen, _arr),
    "rewards": types.void(_arr, _arr, _arr, _arr),
    "success": types.boolean(_arr),
    "failure": types.boolean(_arr),
    "tally": types.void(_arr, _arr),
}
"""Signatures every environment function is compiled to before it reaches the kernel."""


@hot
def _joint_action(lr, ws):
    """The physical action vector of the learners' current actions ``ws.a_cur``."""
    li = lr.ints
    for j in range(ws.avec.shape[0]):
        ws.avec[j] = 0.0
    for m in range(li.shape[0]):
        nc = li[m, L_NCTRL]
        for j in range(nc):
            ws.avec[lr.controls[li[m, L_COFF] + j]] = lr.action_table[li[m, L_AOFF] + ws.a_cur[m] * nc + j]


@hot
def _flush_traces(lr, ws):
    """Apply every learner's pending weight changes and zero its traces (episode start, run end)."""
    li = lr.ints
    for m in range(li.shape[0]):
        clear_traces(
            ws.W,
            ws.E,
            ws.glast,
            ws.sg,
            m,
            li[m, L_WOFF],
            li[m, L_FOFF],
            li[m, L_NACT],
            ws.rows,
            ws.in_list,
            ws.nrows[m],
        )
        ws.nrows[m] = 0


@hot
def _start_episode(reset, source, fg, lr, prm, xf, ws, rng, xval, fval):
    """Clear traces, reset the world, choose the first actions, reset the CA history."""
    _flush_traces(lr, ws)
    reset(ws.s, rng)
    features_all(ws.s, 0, fg, prm.floats[Q_CUTOFF], ws)
    choose_all(0, fg, lr, prm, ws, xval, fval, True, ws.a_cur, rng)
    transfer_select(source, xf, ws.s, lr, ws, ws.a_cur, rng)
    ws.c_hist[0] = prm.floats[Q_CA0]
    ws.c_hist[1] = prm.floats[Q_CA0]


@hot
def _episode(
    reset,
    step,
    rewards,
    success,
    failure,
    tally,
    source,
    fg,
    lr,
    prm,
    xf,
    ws,
    rng,
    xval,
    fval,
    ret,
    cum,
    rec,
    gate,
    rules,
):
    """Run one episode; returns (steps, aborted, outcome) and accumulates returns into ``ret``.

    ``tally(s', rec)`` adds the world's per-step index terms of every post-step state into
    ``rec``; the outcome has the bits ``OUTCOME_*`` of success and failure of the last state.
    A step updates only where ``gate(s, a, s')``; ``rules`` = (ramp, gaps, limit)
    (:mod:`.episode_rules`): the learning-rate ramp factors and gaps, and the episode's step limit.
    """
    ramp, gaps, limit = rules
    n_l = lr.ints.shape[0]
    _start_episode(reset, source, fg, lr, prm, xf, ws, rng, xval, fval)
    fix_first_actions(lr, ws.a_cur)
    start_ramp(lr, ramp, gaps)
    cur = 0
    budget, max_steps = prm.ints[P_BUDGET], limit
    s, s2 = ws.s, ws.s2
    for t in range(max_steps):
        _joint_action(lr, ws)
        step(s, ws.avec, rng, s2)
        tally(s2, rec)
        rewards(s, ws.avec, s2, ws.r)
        for m in range(n_l):
            ret[m] += ws.r[m]
        cum[0] += 1
        nxt = 1 - cur
        features_all(s2, nxt, fg, prm.floats[Q_CUTOFF], ws)
        choose_all(nxt, fg, lr, prm, ws, xval, fval, False, ws.a_nxt, rng)
        transfer_select(source, xf, s2, lr, ws, ws.a_nxt, rng)
        if gate(s, ws.avec, s2):
            c = coord_factor(lr, prm, ws, xval, rng)
            update_all(cur, fg, lr, prm, ws, c, rng, ramp)
        advance_ramps(lr, ramp, gaps)
        outcome = (OUTCOME_SUCCESS if success(s2) else 0) + (OUTCOME_FAILURE if failure(s2) else 0)
        for j in range(s.shape[0]):
            s[j] = s2[j]
        for m in range(n_l):
            ws.a_cur[m] = ws.a_nxt[m]
        cur = nxt
        if outcome != 0:
            return t + 1, False, outcome
        if budget > 0 and cum[0] > budget:
            return t + 1, True, 0
    return max_steps, False, 0


@njit(cache=True)
def _workspace(n_state, n_adims, fg, lr):
    """The run's work arrays, weights initialised to each learner's ``q_init``."""
    gi, li = fg.groups, lr.ints
    n_g, n_l = gi.shape[0], li.shape[0]
    fmax, n_w, n_f, amax = 1, 0, 0, 1
    for g in range(n_g):
        fmax = max(fmax, gi[g, G_NFEAT])
    for m in range(n_l):
        nf = gi[li[m, L_GROUP], G_NFEAT]
        n_w += nf * li[m, L_NACT]
        n_f += nf
        amax = max(amax, li[m, L_NACT])
    ws = new_workspace(n_state, n_adims, n_l, n_g, fmax, fg.centres.shape[0], n_w, n_f, amax)
    for m in range(n_l):
        size = gi[li[m, L_GROUP], G_NFEAT] * li[m, L_NACT]
        ws.W[li[m, L_WOFF] : li[m, L_WOFF] + size] = lr.floats[m, F_QINIT]
    return ws


@njit(cache=True)
def run_kernel(
    reset,
    step,
    rewards,
    success,
    failure,
    tally,
    source,
    n_state,
    n_adims,
    fg,
    lr,
    prm,
    xf,
    rng,
    out_ret,
    out_steps,
    out_end,
    rec,
    gate,
    abort_unless,
):
    """Run all ``out_steps.shape[0]`` episodes of one run; returns the learners' final weights.

    The returned flat array holds learner m's [feature, action] weights from its offset ``L_WOFF``.

    Fills out_ret[E, M], out_steps[E], the outcome bits out_end[E] and the world's index
    terms rec[E, K] (zeroed per episode, written by ``tally``).  ``gate`` and ``abort_unless`` are
    the world's update gate and early-abort test (:mod:`.episode_rules`).
    """
    li, lf = lr.ints, lr.floats
    n_l = li.shape[0]
    ws = _workspace(n_state, n_adims, fg, lr)
    n_ep = out_steps.shape[0]
    xval = np.zeros(n_l)
    fval = np.zeros(n_l)
    cum = np.zeros(1, np.int64)
    ramp, gaps = np.ones(n_l), np.zeros(n_l)
    cut_from, reached = abort_from(prm.floats[Q_CUTAFTER], n_ep), False
    aborted = False
    for ep in range(n_ep):
        if aborted:
            out_steps[ep] = prm.ints[P_MAXSTEPS]
            out_ret[ep, :] = prm.floats[Q_ABORT]
            continue
        for m in range(n_l):
            xval[m] = schedule_value(li[m, L_SCHED], lf[m, F_X0], lf[m, F_RATE], ep, n_ep)
            fval[m] = schedule_value(li[m, L_FSCHED], lf[m, F_FX0], lf[m, F_FRATE], ep, n_ep)
        transfer_probability(xf, ep, n_ep)
        ret = out_ret[ep]
        ret[:] = 0.0
        terms = rec[ep]
        terms[:] = 0.0
        limit = prm.ints[P_MAXSTEPS] if ep < cut_from or reached else min(prm.ints[P_CUTSTEPS], prm.ints[P_MAXSTEPS])
        rules = (ramp, gaps, limit)
        steps, aborted, outcome = _episode(
            reset,
            step,
            rewards,
            success,
            failure,
            tally,
            source,
            fg,
            lr,
            prm,
            xf,
            ws,
            rng,
            xval,
            fval,
            ret,
            cum,
            terms,
            gate,
            rules,
        )
        reached = reached or abort_unless(ws.s)
        out_steps[ep] = steps
        out_end[ep] = outcome
        if aborted:
            out_steps[ep] = prm.ints[P_MAXSTEPS]
            out_ret[ep, :] = prm.floats[Q_ABORT]
    _flush_traces(lr, ws)
    return ws.W
