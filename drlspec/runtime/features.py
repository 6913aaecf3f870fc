"""State features: Gaussian RBF grids (sparse active set) and tabular grids.

Facts §2.1: per state variable j a 1-D grid of centres c_{j,k} with widths σ_{j,k};
membership μ_{j,k}(x) = exp(−½ (x_j − c_{j,k})² / σ_{j,k}²); φ(s) is the tensor product of
the 1-D memberships with the *first variable slowest*; φ is not normalised; Q = Σφw / Σφ.

Sparse active set: exactly the features with φ_i ≥ exp(−cutoff²/2) are kept, i.e. the
grid points inside a ball of radius ``cutoff`` in σ units, Σ_j ((x_j − c_j)/σ_j)² ≤ cutoff²
(per dimension this implies |x_j − c_j| ≤ cutoff·σ_j; if no feature qualifies, the single
nearest one is kept so Σφ > 0).  Measured on the 3DMC 4-D grid (2,916 features, 2,000
uniform states, weights U(−1, 1)):

==========  ===========  ====================  ==========
cutoff (σ)  active mean  dropped Σφ share max  max |ΔQ|
==========  ===========  ====================  ==========
3.0         23           8.8e−2                4.0e−2
4.0         67           3.9e−3                1.6e−3
4.5         101          6.2e−4                2.4e−4
5.3         177          1.4e−5                5.1e−6
==========  ===========  ====================  ==========

(~1e−6 relative needs cutoff ≈ 5.6.)  The facts (§15) report that dense vs truncated RBFs
make no measurable learning difference, and 25-run batches at cutoff 4 match the original
curves (``benchmarks/compare_3dmc.py``); ``DEFAULT_CUTOFF`` is what the
reproduction uses.

Tabular grids: each variable is mapped to the nearest node (ties to the higher node, i.e.
round-half-up on a uniform grid), clipped to the grid; the flat index uses the same order.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._jit import hot
from .codes import D_COFF, D_NCENT, D_STATE, D_STRIDE

DEFAULT_CUTOFF = 4.0
"""Ball radius in σ units used by default (every dropped φ_i < 3.4e−4)."""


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
    def uniform(cls, lows: list[float], highs: list[float], n_cores: list[int], width_ratio: float = 0.5) -> RBFGrid:
        """Centres ``linspace(lo, hi, n)``, width ``width_ratio``·spacing (docs/code-facts.md §3.4)."""
        cs = [np.linspace(lo, hi, n) for lo, hi, n in zip(lows, highs, n_cores, strict=True)]
        ws = [np.full(n, width_ratio * (hi - lo) / (n - 1)) for lo, hi, n in zip(lows, highs, n_cores, strict=True)]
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


@hot
def _nearest_feature(s, di, doff, nd, cent, inv_width, act_idx, act_phi, row):
    """Fallback active set: the single feature of the nearest centres (max φ)."""
    idx = 0
    phi = 1.0
    for j in range(nd):
        x = s[di[doff + j, D_STATE]]
        o = di[doff + j, D_COFF]
        best, bestd = 0, np.inf
        for k in range(di[doff + j, D_NCENT]):
            d = abs(x - cent[o + k]) * inv_width[o + k]
            if d < bestd:
                best, bestd = k, d
        idx += best * di[doff + j, D_STRIDE]
        phi *= np.exp(-0.5 * bestd * bestd)
    act_idx[row, 0] = idx
    act_phi[row, 0] = phi
    return 1, phi


@hot
def rbf_active(s, di, doff, nd, cent, inv_width, cutoff, mu_buf, k_buf, act_idx, act_phi, row, scratch):
    """Sparse φ of the observation of s into row ``row`` of act_idx/act_phi; returns (n, Σφ).

    Keeps exactly the features with φ_i ≥ exp(−cutoff²/2), i.e. Σ_j (d_j/σ_j)² ≤ cutoff²
    (a ball in σ units); if none qualifies, the single nearest feature.  Dimension j of the
    grid is row ``doff + j`` of ``di`` (columns D_*): it observes ``s[di[., D_STATE]]`` and
    owns ``cent/inv_width[c_off : c_off + n_cent]`` (inverse widths 1/σ).  ``mu_buf`` and
    ``k_buf`` are scratch arrays of the total centre count; row ``scratch`` of
    act_idx/act_phi is work space.  (Rows are
    indexed, never sliced: array views cost atomic reference counting in the hot loop.)
    """
    thr = np.exp(-0.5 * cutoff * cutoff)
    n = 1
    src, dst = scratch, row
    if nd % 2 == 0:
        src, dst = row, scratch
    act_idx[src, 0] = 0
    act_phi[src, 0] = 1.0
    for j in range(nd):
        x = s[di[doff + j, D_STATE]]
        o = di[doff + j, D_COFF]
        st = di[doff + j, D_STRIDE]
        nj = 0
        for k in range(di[doff + j, D_NCENT]):
            d = (x - cent[o + k]) * inv_width[o + k]
            if abs(d) <= cutoff:
                mu = np.exp(-0.5 * d * d)
                t = nj  # insertion sort, largest membership first
                while t > 0 and mu_buf[o + t - 1] < mu:
                    mu_buf[o + t] = mu_buf[o + t - 1]
                    k_buf[o + t] = k_buf[o + t - 1]
                    t -= 1
                mu_buf[o + t] = mu
                k_buf[o + t] = k * st
                nj += 1
        c = 0
        for e in range(n):
            bi = act_idx[src, e]
            bp = act_phi[src, e]
            for t in range(nj):
                p = bp * mu_buf[o + t]
                if p < thr:
                    break
                act_idx[dst, c] = bi + k_buf[o + t]
                act_phi[dst, c] = p
                c += 1
        n = c
        if n == 0:
            return _nearest_feature(s, di, doff, nd, cent, inv_width, act_idx, act_phi, row)
        src, dst = dst, src
    total = 0.0
    for e in range(n):
        total += act_phi[row, e]
    return n, total


@hot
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
