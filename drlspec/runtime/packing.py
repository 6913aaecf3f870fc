"""Pack a :class:`RunConfig` into the plain arrays the compiled kernel reads.

Layout (all int64 / float64, C-contiguous):

* feature groups ``gi[G, G_*]`` — learners with identical features and ``state_idx`` share a
  group, so φ(s) is computed once per step per group (DRL-ObsF: one group for two agents);
* dimensions ``di[D, D_*]`` (columns in :mod:`.features`), flat ``cent``/``inv_width``;
* learners ``li[M, L_*]`` (ints) and ``lf[M, F_*]`` (floats), flat action table ``atab`` and
  ``ctrl`` (indices into the physical action vector);
* run-level ``ip[P_*]`` and ``fp[Q_*]``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .config import LearnerConfig, RunConfig
from .features import RBFGrid, strides

# feature-group columns
G_KIND, G_NDIM, G_DOFF, G_NFEAT, G_FOFF = range(5)
# learner int columns
(
    L_GROUP,
    L_NACT,
    L_WOFF,
    L_FOFF,
    L_AOFF,
    L_NCTRL,
    L_COFF,
    L_TRACE,
    L_DOUBLE,
    L_EXPL,
    L_SMFORM,
    L_TIES,
    L_SCHED,
    L_MAXSUB,
) = range(14)
# learner float columns
F_ALPHA, F_GAMMA, F_LAM, F_X0, F_RATE, F_SMOFF, F_SMSCALE = range(7)
# run-level ints
(P_COORD, P_LAG, P_BIAS, P_CAPROB, P_SYNC, P_BUDGET, P_MAXSTEPS, P_LENPOST, P_LENREJ, P_LENALLNEG) = range(10)
# run-level floats
(Q_CAT, Q_CAOFF, Q_CALO, Q_CAHI, Q_CA0, Q_LENK, Q_LENBETA, Q_CUTOFF, Q_TRTOL, Q_ABORT) = range(10)

KIND_RBF, KIND_TAB = 0, 1
TRACE_ACC, TRACE_REPL, TRACE_NONE = 0, 1, 2
COORD = {"ind": 0, "cadec": 1, "cainc": 2, "lenient": 3}
_TRACE = {"accumulating": TRACE_ACC, "replacing": TRACE_REPL, "none": TRACE_NONE}
_SCHED = {"multiplicative": 0, "exp": 1, "pct5": 2}
_SMFORM = {"plain": 0, "maxabs": 1, "lenient_rbf": 2, "lenient_tabular": 3}


@dataclass(frozen=True, eq=False)
class Packed:
    """The kernel's view of a run configuration."""

    gi: np.ndarray
    di: np.ndarray
    cent: np.ndarray
    inv_width: np.ndarray
    li: np.ndarray
    lf: np.ndarray
    atab: np.ndarray
    ctrl: np.ndarray
    ip: np.ndarray
    fp: np.ndarray
    n_action_dims: int


def _group_key(lc: LearnerConfig) -> tuple:
    f = lc.features
    kind = KIND_RBF if isinstance(f, RBFGrid) else KIND_TAB
    widths = f.widths if isinstance(f, RBFGrid) else ()
    return (kind, tuple(lc.state_idx), tuple(tuple(c) for c in f.centres), tuple(tuple(w) for w in widths))


def _pack_groups(cfg: RunConfig) -> tuple[list[int], np.ndarray, np.ndarray, list, list]:
    keys: dict[tuple, int] = {}
    members: list[int] = []
    g_rows: list[list[int]] = []
    d_rows: list[list[int]] = []
    cent: list[np.ndarray] = []
    width: list[np.ndarray] = []
    c_off = f_off = 0
    for lc in cfg.learners:
        key = _group_key(lc)
        if key not in keys:
            keys[key] = len(g_rows)
            f = lc.features
            st = strides(f.shape)
            g_rows.append([key[0], len(f.shape), len(d_rows), f.n_features, f_off])
            f_off += f.n_features
            for j, c in enumerate(f.centres):
                d_rows.append([int(lc.state_idx[j]), c.size, c_off, int(st[j])])
                cent.append(c)
                width.append(f.widths[j] if isinstance(f, RBFGrid) else np.ones(c.size))
                c_off += c.size
        members.append(keys[key])
    return members, np.array(g_rows, np.int64), np.array(d_rows, np.int64), cent, width


def _learner_rows(cfg: RunConfig, members: list[int], gi: np.ndarray):
    li, lf, atab, ctrl = [], [], [], []
    w_off = f_off = a_off = c_off = 0
    for m, lc in enumerate(cfg.learners):
        nf = int(gi[members[m], G_NFEAT])
        ex = lc.exploration
        trace = TRACE_NONE if lc.lam == 0.0 else _TRACE[lc.trace]
        li.append(
            [
                members[m],
                lc.n_actions,
                w_off,
                f_off,
                a_off,
                lc.controls.size,
                c_off,
                trace,
                int(lc.trace_update == "results_era_double"),
                int(ex.kind == "softmax"),
                _SMFORM[ex.form],
                int(ex.ties == "first"),
                _SCHED[ex.schedule.kind],
                int(ex.max_subtract),
            ]
        )
        lf.append([lc.alpha, lc.gamma, lc.lam, ex.schedule.x0, ex.schedule.rate, ex.offset, ex.scale])
        atab.append(lc.action_values.ravel())
        ctrl.append(lc.controls)
        w_off += nf * lc.n_actions
        f_off += nf
        a_off += lc.action_values.size
        c_off += lc.controls.size
    return (np.array(li, np.int64), np.array(lf, np.float64), np.concatenate(atab), np.concatenate(ctrl))


def _run_params(cfg: RunConfig) -> tuple[np.ndarray, np.ndarray]:
    co = cfg.coordination
    ip = [
        COORD[co.kind],
        co.ca_lag,
        int(co.ca_bias),
        int(co.ca_prob == "executed"),
        int(cfg.sync_exploration),
        cfg.run_step_budget,
        cfg.max_steps,
        int(co.lenient_test == "post_decay"),
        int(co.lenient_trace_on_reject),
        int(co.lenient_accept_all_negative),
    ]
    abort = -float(cfg.max_steps) if cfg.abort_return is None else cfg.abort_return
    fp = [
        co.ca_temperature,
        co.ca_offset,
        co.ca_clip_lo,
        co.ca_clip_hi,
        co.ca_start,
        co.lenient_k,
        co.lenient_beta,
        cfg.rbf_cutoff,
        cfg.trace_tol,
        abort,
    ]
    if not 0 <= co.ca_lag <= 2:
        raise ValueError("ca_lag must be 0, 1 or 2")
    return np.array(ip, np.int64), np.array(fp, np.float64)


def pack(cfg: RunConfig) -> Packed:
    """Pack ``cfg``; the physical action vector has max(controls)+1 entries."""
    if not cfg.learners:
        raise ValueError("a run needs at least one learner")
    members, gi, di, cent, width = _pack_groups(cfg)
    li, lf, atab, ctrl = _learner_rows(cfg, members, gi)
    ip, fp = _run_params(cfg)
    return Packed(
        gi, di, np.concatenate(cent), 1.0 / np.concatenate(width), li, lf, atab, ctrl, ip, fp, int(ctrl.max()) + 1
    )
