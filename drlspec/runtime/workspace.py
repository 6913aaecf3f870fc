"""The kernel's per-run work arrays as one named record (allocated once per run, in njit).

Active sets live in two buffers (``slot`` 0/1 = s or s'); row ``slot·G + g`` of
``act_idx`` / ``act_phi`` holds feature group g, and the last row is scratch space.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit


class Workspace(NamedTuple):
    """Work arrays of one run of the compiled kernel."""

    s: np.ndarray
    """float64[N_STATE]: the current state."""
    s2: np.ndarray
    """float64[N_STATE]: the next state."""
    avec: np.ndarray
    """float64[N_ACTION_DIMS]: the joint physical action."""
    r: np.ndarray
    """float64[M]: the rewards of the last step."""
    act_idx: np.ndarray
    """int64[2G + 1, Fmax]: active feature indices per (slot, group)."""
    act_phi: np.ndarray
    """float64[2G + 1, Fmax]: their memberships φ."""
    act_n: np.ndarray
    """int64[2G]: active-set sizes."""
    act_sum: np.ndarray
    """float64[2G]: Σφ of every active set."""
    mu_buf: np.ndarray
    """float64[total centres]: 1-D memberships (scratch)."""
    k_buf: np.ndarray
    """int64[total centres]: 1-D index offsets (scratch)."""
    W: np.ndarray
    """float64[Σ features·actions]: weights of all learners (lazy, see :mod:`.traces`)."""
    E: np.ndarray
    """float64[same]: scaled eligibility traces."""
    T: np.ndarray
    """float64[same]: lenient temperatures."""
    rows: np.ndarray
    """int64[Σ features]: trace rows alive per learner."""
    in_list: np.ndarray
    """uint8[Σ features]: whether a row is in ``rows``."""
    nrows: np.ndarray
    """int64[M]: number of alive trace rows per learner."""
    qbuf: np.ndarray
    """float64[M, Amax]: Q_m(s', ·) after action choice."""
    probs: np.ndarray
    """float64[Amax]: softmax probabilities (scratch)."""
    a_cur: np.ndarray
    """int64[M]: actions at s."""
    a_nxt: np.ndarray
    """int64[M]: actions at s'."""
    deltas: np.ndarray
    """float64[M]: TD errors of the transition."""
    glast: np.ndarray
    """float64[Σ features]: lazy-update stamp G_last per row."""
    sg: np.ndarray
    """float64[M, 2]: trace scale σ and accumulated step G per learner."""
    c_hist: np.ndarray
    """float64[2]: CA factors c(s_t), c(s_{t−1})."""


@njit(cache=True)
def new_workspace(n_state, n_adims, n_l, n_g, fmax, n_cent, n_w, n_f, amax):
    """Zeroed work arrays for M = ``n_l`` learners over ``n_g`` feature groups."""
    sg = np.zeros((n_l, 2))
    sg[:, 0] = 1.0
    return Workspace(
        np.zeros(n_state),
        np.zeros(n_state),
        np.zeros(n_adims),
        np.zeros(n_l),
        np.zeros((2 * n_g + 1, fmax), np.int64),
        np.zeros((2 * n_g + 1, fmax)),
        np.zeros(2 * n_g, np.int64),
        np.zeros(2 * n_g),
        np.zeros(n_cent),
        np.zeros(n_cent, np.int64),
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
