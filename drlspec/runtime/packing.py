"""Pack a :class:`RunConfig` into the named array records the compiled kernel reads.

Records (all arrays int64 / float64, C-contiguous; columns named in :mod:`.codes`):

* :class:`FeatureGroups` — ``groups[G, G_*]``: learners with identical features and
  ``state_idx`` share a group, so φ(s) is computed once per step per group (DRL-ObsF: one
  group for two agents); ``dims[D, D_*]``, flat ``centres`` / ``inv_widths``;
* :class:`Learners` — ``ints[M, L_*]``, ``floats[M, F_*]``, the flat action table and
  ``controls`` (indices into the physical action vector);
* :class:`Params` — run-level ``ints[P_*]`` and ``floats[Q_*]``.

numba passes NamedTuples of arrays to nopython code as plain structs, so the kernel's
signature stays fixed (and its disk cache valid) whatever the configuration.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from .codes import COORD, G_NFEAT, KIND_RBF, KIND_TAB, SCHED, SMFORM, TIES, TRACE, TRACE_NONE
from .config import LearnerConfig, RunConfig
from .features import RBFGrid, TabularGrid, strides


class FeatureGroups(NamedTuple):
    """Feature groups and the 1-D grids (dimensions) they are built from."""

    groups: np.ndarray
    dims: np.ndarray
    centres: np.ndarray
    inv_widths: np.ndarray


class Learners(NamedTuple):
    """Per-learner options and the action tables."""

    ints: np.ndarray
    floats: np.ndarray
    action_table: np.ndarray
    controls: np.ndarray


class Params(NamedTuple):
    """Run-level options (coordination, budget, cutoff, …)."""

    ints: np.ndarray
    floats: np.ndarray


class Packed(NamedTuple):
    """The kernel's view of a run configuration."""

    features: FeatureGroups
    learners: Learners
    params: Params
    n_action_dims: int


Observed = tuple[RBFGrid | TabularGrid, np.ndarray]
"""Features over the state variables they observe (``state_idx``)."""


def _group_key(f: RBFGrid | TabularGrid, state_idx: np.ndarray) -> tuple:
    kind = KIND_RBF if isinstance(f, RBFGrid) else KIND_TAB
    widths = f.widths if isinstance(f, RBFGrid) else ()
    return (kind, tuple(state_idx), tuple(tuple(c) for c in f.centres), tuple(tuple(w) for w in widths))


def pack_groups(observed: Sequence[Observed]) -> tuple[list[int], FeatureGroups]:
    """Feature groups of the (features, state_idx) pairs and each pair's group index."""
    keys: dict[tuple, int] = {}
    members: list[int] = []
    g_rows: list[list[int]] = []
    d_rows: list[list[int]] = []
    cent: list[np.ndarray] = []
    width: list[np.ndarray] = []
    c_off = f_off = 0
    for f, state_idx in observed:
        key = _group_key(f, state_idx)
        if key not in keys:
            keys[key] = len(g_rows)
            st = strides(f.shape)
            g_rows.append([key[0], len(f.shape), len(d_rows), f.n_features, f_off])
            f_off += f.n_features
            for j, c in enumerate(f.centres):
                d_rows.append([int(state_idx[j]), c.size, c_off, int(st[j])])
                cent.append(c)
                width.append(f.widths[j] if isinstance(f, RBFGrid) else np.ones(c.size))
                c_off += c.size
        members.append(keys[key])
    groups = FeatureGroups(
        np.array(g_rows, np.int64), np.array(d_rows, np.int64), np.concatenate(cent), 1.0 / np.concatenate(width)
    )
    return members, groups


def _learner_ints(lc: LearnerConfig, group: int, offsets: tuple[int, int, int, int]) -> list[int]:
    w_off, f_off, a_off, c_off = offsets
    ex = lc.exploration
    trace = TRACE_NONE if lc.lam == 0.0 else TRACE[lc.trace]
    return [
        group,
        lc.n_actions,
        w_off,
        f_off,
        a_off,
        lc.controls.size,
        c_off,
        trace,
        int(lc.trace_update == "results_era_double"),
        int(ex.kind == "softmax"),
        SMFORM[ex.form],
        TIES[ex.ties],
        SCHED[ex.schedule.kind],
        int(ex.max_subtract),
        int(ex.first_action is not None),
        SCHED[ex.first_action.kind] if ex.first_action is not None else 0,
        -1 if ex.fixed_first is None else ex.fixed_first,
    ]


def _pack_learners(sarsa: tuple[LearnerConfig, ...], members: list[int], groups: FeatureGroups) -> Learners:
    li, lf, atab, ctrl = [], [], [], []
    w_off = f_off = a_off = c_off = 0
    for m, lc in enumerate(sarsa):
        nf = int(groups.groups[members[m], G_NFEAT])
        ex = lc.exploration
        li.append(_learner_ints(lc, members[m], (w_off, f_off, a_off, c_off)))
        first = ex.first_action or ex.schedule
        schedule = (ex.schedule.x0, ex.schedule.rate)
        ramp = (lc.ramp_start, lc.ramp_keep)
        lf.append([lc.alpha, lc.gamma, lc.lam, *schedule, ex.offset, ex.scale, lc.q_init, first.x0, first.rate, *ramp])
        atab.append(lc.action_values.ravel())
        ctrl.append(lc.controls)
        w_off += nf * lc.n_actions
        f_off += nf
        a_off += lc.action_values.size
        c_off += lc.controls.size
    return Learners(np.array(li, np.int64), np.array(lf, np.float64), np.concatenate(atab), np.concatenate(ctrl))


def _pack_params(cfg: RunConfig) -> Params:
    co = cfg.coordination
    if co.kind not in COORD:
        raise ValueError(f"coordination {co.kind!r} has no compiled form")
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
        cfg.early_abort_steps if cfg.early_abort_after > 0.0 else 0,
    ]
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
        cfg.abort_value,
        cfg.early_abort_after,
    ]
    return Params(np.array(ip, np.int64), np.array(fp, np.float64))


def sarsa_learners(cfg: RunConfig) -> tuple[LearnerConfig, ...]:
    """The learners of ``cfg`` if all are of the compiled SARSA family, else ()."""
    if all(isinstance(lc, LearnerConfig) for lc in cfg.learners):
        return tuple(lc for lc in cfg.learners if isinstance(lc, LearnerConfig))
    return ()


def pack(cfg: RunConfig) -> Packed:
    """Pack ``cfg``; the physical action vector has max(controls)+1 entries."""
    sarsa = sarsa_learners(cfg)
    if not sarsa:
        raise ValueError("the compiled kernel needs at least one learner, all of the SARSA family (LearnerConfig)")
    members, groups = pack_groups([(lc.features, lc.state_idx) for lc in sarsa])
    learners = _pack_learners(sarsa, members, groups)
    return Packed(groups, learners, _pack_params(cfg), int(learners.controls.max()) + 1)
