"""The compiled kernel's transfer stage: CoSh / NeASh after the learners' choice (njit).

Same rule and the same random draws, in the same order, as the Python sources
:mod:`.sources.cosh`, :mod:`.sources.neash` and :mod:`.sources.neash_index` (the reference
loop's), over the kernel's packed records: the source of knowledge is a first-class function
``source(s, v)`` (:data:`SOURCE_SIG`) and its settings a :class:`TransferPack`.  A run without
transfer passes :func:`no_source` and a pack of kind :data:`XFER_NONE`, for which the stage does
nothing and draws nothing.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit, types

from ._jit import hot
from .codes import L_AOFF, L_COFF, L_NACT, L_NCTRL, L_TIES, SCHED, TIES
from .config import RunConfig
from .policy import greedy, schedule_value
from .transfer import index_proposal, nearest_row, noise_draw, perturb

XFER_NONE, XFER_COSH, XFER_NEASH, XFER_NEASH_INDEX = 0, 1, 2, 3
XFER = {"own_policy": XFER_NONE, "cosh": XFER_COSH, "neash": XFER_NEASH, "neash_index": XFER_NEASH_INDEX}
"""Action sources the compiled kernel knows."""
XI_KIND, XI_SYNC, XI_TRIANGULAR, XI_SCHED, XI_EPS_SCHED, XI_TIES = range(6)
XF_X0, XF_RATE, XF_SCALE, XF_P, XF_EPS0, XF_EPS_RATE, XF_EPS, XF_STEPS_SRC, XF_STEPS_TGT = range(9)
N_XI, N_XF = 6, 9

_f1 = types.float64[::1]
SOURCE_SIG = types.void(_f1, _f1)
"""Signature a source of knowledge is compiled to before it reaches the kernel."""


class TransferPack(NamedTuple):
    """Transfer settings (``ints[XI_*]``, ``floats[XF_*]``), action ranges and three work vectors.

    ``floats[XF_P]`` holds the current episode's p and ``floats[XF_EPS]`` its ε (index-space
    NeASh), both written by :func:`transfer_probability`.
    """

    ints: np.ndarray
    floats: np.ndarray
    low: np.ndarray
    high: np.ndarray
    v_src: np.ndarray
    v_tgt: np.ndarray
    v_out: np.ndarray


TRANSFER_TYPE = types.NamedTuple((types.int64[::1], *([_f1] * 6)), TransferPack)
"""The numba type of a :class:`TransferPack` (part of the kernel's fixed signature)."""


@njit(cache=True)
def no_source(s, v):
    """The source of a run without transfer: never called by the stage."""


def pack_transfer(run: RunConfig, n_action_dims: int) -> TransferPack:
    """The kernel's view of ``run``'s action source (kind :data:`XFER_NONE` for ``own_policy``)."""
    kind = XFER[run.action_source]
    t = run.transfer
    if kind == XFER_NONE or t is None:
        zeros = np.zeros(n_action_dims)
        ints = np.zeros(N_XI, np.int64)
        return TransferPack(ints, np.zeros(N_XF), zeros, *(zeros.copy() for _ in range(4)))
    if t.n_action_dims != n_action_dims:
        raise ValueError(f"the transfer source has {t.n_action_dims} action dimensions, the world {n_action_dims}")
    if (kind == XFER_NEASH_INDEX) != (t.space == "index"):
        raise ValueError(f"action source {run.action_source!r} does not match transfer space {t.space!r}")
    eps = t.epsilon if t.epsilon is not None else t.schedule
    ints = np.array(
        [
            kind,
            int(t.synchronized),
            int(t.noise == "triangular"),
            SCHED[t.schedule.kind],
            SCHED[eps.kind],
            TIES[t.index_ties],
        ],
        np.int64,
    )
    floats = np.array(
        [t.schedule.x0, t.schedule.rate, t.noise_scale, t.schedule.x0, eps.x0, eps.rate, eps.x0, *t.index_steps],
        np.float64,
    )
    work = [np.zeros(n_action_dims) for _ in range(3)]
    return TransferPack(ints, floats, t.low.copy(), t.high.copy(), *work)


@hot
def transfer_probability(xf, ep, n_ep):
    """Write p and ε of 0-based episode ``ep`` into ``xf.floats[XF_P]`` and ``xf.floats[XF_EPS]``."""
    xf.floats[XF_P] = schedule_value(xf.ints[XI_SCHED], xf.floats[XF_X0], xf.floats[XF_RATE], ep, n_ep)
    xf.floats[XF_EPS] = schedule_value(xf.ints[XI_EPS_SCHED], xf.floats[XF_EPS0], xf.floats[XF_EPS_RATE], ep, n_ep)


@hot
def _source_action(lr, m, v):
    li = lr.ints
    return nearest_row(lr.action_table, li[m, L_AOFF], li[m, L_NACT], lr.controls, li[m, L_COFF], li[m, L_NCTRL], v)


@hot
def _cosh(xf, lr, a_out, rng):
    """CoSh: one shared test number (synchronized) or one per agent; u < p ⇒ the source's action."""
    p = xf.floats[XF_P]
    sync = xf.ints[XI_SYNC] != 0
    shared = rng.random() if sync else 0.0
    for m in range(lr.ints.shape[0]):
        u = shared if sync else rng.random()
        if u < p:
            a_out[m] = _source_action(lr, m, xf.v_src)


@hot
def _neash(xf, lr, ws, a_out, rng):
    """NeASh: noise n and test u (shared or per agent); source or greedy-target proposal by u < p."""
    li = lr.ints
    p, scale = xf.floats[XF_P], xf.floats[XF_SCALE]
    sync, tri = xf.ints[XI_SYNC] != 0, xf.ints[XI_TRIANGULAR] != 0
    n = noise_draw(rng, tri) if sync else 0.0
    u = rng.random() if sync else 0.0
    for m in range(li.shape[0]):
        if not sync:
            n = noise_draw(rng, tri)
            u = rng.random()
        if u < p:
            perturb(xf.v_src, xf.low, xf.high, scale, n, 1.0 - p, xf.v_out)
        else:
            g = greedy(ws.qbuf, m, li[m, L_NACT], li[m, L_TIES], rng)
            nc, coff, aoff = li[m, L_NCTRL], li[m, L_COFF], li[m, L_AOFF]
            for j in range(nc):
                xf.v_tgt[lr.controls[coff + j]] = lr.action_table[aoff + g * nc + j]
            perturb(xf.v_tgt, xf.low, xf.high, scale, n, p, xf.v_out)
        a_out[m] = _source_action(lr, m, xf.v_out)


@hot
def _neash_index(xf, lr, ws, a_out, rng):
    """Index-space NeASh: draws n, n′, u (shared or per agent); source or greedy index, nudged and clipped."""
    li = lr.ints
    p, eps = xf.floats[XF_P], xf.floats[XF_EPS]
    sync = xf.ints[XI_SYNC] != 0
    n = rng.standard_normal() if sync else 0.0
    n_tgt = rng.standard_normal() if sync else 0.0
    u = rng.random() if sync else 0.0
    for m in range(li.shape[0]):
        if not sync:
            n = rng.standard_normal()
            n_tgt = rng.standard_normal()
            u = rng.random()
        n_act = li[m, L_NACT]
        if u < p:
            a_out[m] = index_proposal(_source_action(lr, m, xf.v_src), xf.floats[XF_STEPS_SRC], n, 1.0 - p, n_act)
        else:
            g = greedy(ws.qbuf, m, n_act, xf.ints[XI_TIES], rng)
            a_out[m] = index_proposal(g, xf.floats[XF_STEPS_TGT], n_tgt, eps, n_act)


@hot
def transfer_select(source, xf, s, lr, ws, a_out, rng):
    """Replace the learners' choices ``a_out`` at ``s`` by the transfer rule (Q values in ``ws.qbuf``)."""
    kind = xf.ints[XI_KIND]
    if kind == XFER_NONE:
        return
    source(s, xf.v_src)
    if kind == XFER_COSH:
        _cosh(xf, lr, a_out, rng)
    elif kind == XFER_NEASH:
        _neash(xf, lr, ws, a_out, rng)
    else:
        _neash_index(xf, lr, ws, a_out, rng)
