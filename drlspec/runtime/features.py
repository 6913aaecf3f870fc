"""State features: Gaussian RBF grids (sparse active set) and tabular grids.

Facts §2.1: per state variable j a 1-D grid of centres c_{j,k} with widths σ_{j,k};
membership μ_{j,k}(x) = exp(−½ (x_j − c_{j,k})² / σ_{j,k}²); φ(s) is the tensor product of
the 1-D memberships with the *first variable slowest*; φ is not normalised; Q = Σφw / Σφ.

Sparse active set: only centres with |x_j − c_{j,k}| ≤ cutoff·σ_{j,k} enter the product
(the nearest centre of every dimension is always kept, so Σφ > 0).  The neglected mass per
dimension is bounded by the first dropped membership, exp(−cutoff²/2):
cutoff 3 → 1.1e−2, 4 → 3.4e−4, 5 → 3.7e−6, 5.3 → 8.0e−7 (relative to the largest term).
Because Q is a normalised average of weights, the relative error of Q is of the same order
times the spread of the weights.  ``DEFAULT_CUTOFF`` is the value the reproduction uses;
the facts (§15) report that dense vs truncated RBFs make no measurable learning difference.

Tabular grids: each variable is mapped to the nearest node (ties to the higher node, i.e.
round-half-up on a uniform grid), clipped to the grid; the flat index uses the same order.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

D_STATE, D_NCENT, D_COFF, D_STRIDE = range(4)
"""Columns of the packed dimension table ``di`` (see :mod:`drlspec.runtime.packing`)."""

DEFAULT_CUTOFF = 3.5
"""Per-dimension cutoff in units of σ used by default (first dropped term ≤ 2.2e−3)."""


def _as_tuple(arrs: tuple[np.ndarray, ...] | list[np.ndarray]) -> tuple[np.ndarray, ...]:
    return tuple(np.ascontiguousarray(a, dtype=np.float64).ravel() for a in arrs)


@dataclass(frozen=True, eq=False)
class RBFGrid:
    """Tensor-product Gaussian RBF grid: per-variable centres and widths (same lengths)."""

    centres: tuple[np.ndarray, ...]
    widths: tuple[np.ndarray, ...]

    def __post_init__(self) -> None:
        c, w = _as_tuple(self.centres), _as_tuple(self.widths)
        if len(c) != len(w) or any(a.size != b.size for a, b in zip(c, w, strict=True)):
            raise ValueError("centres and widths must have matching shapes per variable")
        if any(np.any(b <= 0) for b in w):
            raise ValueError("RBF widths must be positive")
        object.__setattr__(self, "centres", c)
        object.__setattr__(self, "widths", w)

    @classmethod
    def uniform(cls, lows: list[float], highs: list[float], n_cores: list[int],
                width_ratio: float = 0.5) -> RBFGrid:
        """Centres ``linspace(lo, hi, n)``, width ``width_ratio``·spacing (facts §3.4)."""
        cs = [np.linspace(lo, hi, n) for lo, hi, n in zip(lows, highs, n_cores, strict=True)]
        ws = [np.full(n, width_ratio * (hi - lo) / (n - 1))
              for lo, hi, n in zip(lows, highs, n_cores, strict=True)]
        return cls(tuple(cs), tuple(ws))

    @property
    def shape(self) -> tuple[int, ...]:
        """Number of centres per variable."""
        return tuple(a.size for a in self.centres)

    @property
    def n_features(self) -> int:
        """Number of tensor-product features."""
        return int(np.prod(self.shape))


@dataclass(frozen=True, eq=False)
class TabularGrid:
    """Tabular grid: per-variable node positions; a state maps to its nearest node."""

    nodes: tuple[np.ndarray, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "nodes", _as_tuple(self.nodes))

    @property
    def centres(self) -> tuple[np.ndarray, ...]:
        """Alias of ``nodes`` (shared packing code)."""
        return self.nodes

    @property
    def shape(self) -> tuple[int, ...]:
        """Number of nodes per variable."""
        return tuple(a.size for a in self.nodes)

    @property
    def n_features(self) -> int:
        """Number of cells (= table rows)."""
        return int(np.prod(self.shape))


def strides(shape: tuple[int, ...]) -> np.ndarray:
    """Flat-index strides with the first variable slowest (C order)."""
    st = np.ones(len(shape), dtype=np.int64)
    for j in range(len(shape) - 2, -1, -1):
        st[j] = st[j + 1] * shape[j + 1]
    return st


def dense_rbf(grid: RBFGrid, x: np.ndarray) -> np.ndarray:
    """Reference dense φ(x) (numpy, all features) for tests and the naive baseline."""
    phi = np.ones(1)
    for c, w, xj in zip(grid.centres, grid.widths, x, strict=True):
        mu = np.exp(-0.5 * ((xj - c) / w) ** 2)
        phi = np.outer(phi, mu).ravel()
    return phi


@njit(cache=True, inline="always")
def rbf_active(s, di, doff, nd, cent, width, cutoff, mu_buf, k_buf, out_idx, out_phi):
    """Sparse φ of the observation of s: writes active flat indices/values, returns (n, Σφ).

    Dimension j of the grid is row ``doff + j`` of ``di`` (columns D_*): it observes
    ``s[di[., D_STATE]]`` and owns ``cent/width[c_off : c_off + n_cent]``.  ``mu_buf`` and
    ``k_buf`` are scratch arrays of the total centre count; ``out_idx``/``out_phi`` must hold
    the largest possible active set.
    """
    n = 1
    out_idx[0] = 0
    out_phi[0] = 1.0
    for j in range(nd):
        x = s[di[doff + j, D_STATE]]
        o = di[doff + j, D_COFF]
        nj = 0
        best = 0
        bestd = np.inf
        for k in range(di[doff + j, D_NCENT]):
            d = (x - cent[o + k]) / width[o + k]
            ad = abs(d)
            if ad < bestd:
                bestd = ad
                best = k
            if ad <= cutoff:
                mu_buf[o + nj] = np.exp(-0.5 * d * d)
                k_buf[o + nj] = k
                nj += 1
        if nj == 0:
            d = (x - cent[o + best]) / width[o + best]
            mu_buf[o] = np.exp(-0.5 * d * d)
            k_buf[o] = best
            nj = 1
        st = di[doff + j, D_STRIDE]
        for e in range(n - 1, -1, -1):
            base_i = out_idx[e]
            base_p = out_phi[e]
            for t in range(nj - 1, -1, -1):
                out_idx[e * nj + t] = base_i + k_buf[o + t] * st
                out_phi[e * nj + t] = base_p * mu_buf[o + t]
        n *= nj
    total = 0.0
    for e in range(n):
        total += out_phi[e]
    return n, total


@njit(cache=True, inline="always")
def tabular_index(s, di, doff, nd, cent):
    """Flat cell index of s: nearest node per dimension (ties to the higher node)."""
    idx = 0
    for j in range(nd):
        x = s[di[doff + j, D_STATE]]
        o = di[doff + j, D_COFF]
        best = 0
        bestd = np.inf
        for k in range(di[doff + j, D_NCENT]):
            ad = abs(x - cent[o + k])
            if ad <= bestd:
                bestd = ad
                best = k
        idx += best * di[doff + j, D_STRIDE]
    return idx
