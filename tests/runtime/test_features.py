"""RBF / tabular features: sparse active set vs dense reference, index order, tabular cells."""

from __future__ import annotations

import numpy as np
import pytest

from drlspec.runtime.codes import G_NDIM, G_NFEAT
from drlspec.runtime.features import (
    RBFGrid,
    TabularGrid,
    dense_rbf,
    rbf_active,
    tabular_index,
)
from drlspec.runtime.packing import pack

from .reference_configs import schemes_3dmc as schemes


def _sparse(grid_cfg, s, cutoff):
    fg = pack(grid_cfg).features
    n_feat = int(fg.groups[0, G_NFEAT])
    idx = np.zeros((2, n_feat), np.int64)
    phi = np.zeros((2, n_feat))
    mu = np.zeros(fg.centres.size)
    kb = np.zeros(fg.centres.size, np.int64)
    n, tot = rbf_active(
        s, fg.dims, 0, int(fg.groups[0, G_NDIM]), fg.centres, fg.inv_widths, cutoff, mu, kb, idx, phi, 0, 1
    )
    dense = np.zeros(n_feat)
    dense[idx[0, :n]] = phi[0, :n]
    return dense, tot


@pytest.fixture(scope="module")
def obsf():
    return schemes.scheme("DRL-ObsF-Ind")


def _states(k, seed=0):
    rng = np.random.default_rng(seed)
    lo, hi = np.array([-1.2, -0.07, -1.2, -0.07]), np.array([0.6, 0.07, 0.6, 0.07])
    return lo + (hi - lo) * rng.random((k, 4))


def test_grid_shape_matches_facts():
    g = schemes.grid(4)
    assert g.shape == (9, 6, 9, 6) and g.n_features == 2916
    assert np.allclose(g.centres[0][:2], [-1.2, -0.975]) and np.allclose(g.widths[0], 0.1125)
    assert np.allclose(g.widths[1], 0.014)


def test_sparse_equals_dense_without_cutoff(obsf):
    grid = obsf.learners[0].features
    for s in _states(20):
        dense, tot = _sparse(obsf, s, 100.0)
        ref = dense_rbf(grid, s)
        assert np.allclose(dense, ref, rtol=1e-13, atol=0)
        assert tot == pytest.approx(ref.sum(), rel=1e-13)


def test_cutoff_keeps_exactly_features_above_threshold(obsf):
    grid = obsf.learners[0].features
    for cutoff in (3.0, 4.0):
        for s in _states(20, seed=3):
            dense, _ = _sparse(obsf, s, cutoff)
            ref = dense_rbf(grid, s)
            keep = ref >= np.exp(-0.5 * cutoff**2)
            assert np.array_equal(dense > 0, keep)
            assert np.allclose(dense[keep], ref[keep], rtol=1e-13)


@pytest.mark.parametrize(("cutoff", "tol"), [(3.0, 3e-2), (4.0, 2e-3), (5.3, 1e-5)])
def test_truncated_q_error(obsf, cutoff, tol):
    grid = obsf.learners[0].features
    rng = np.random.default_rng(1)
    w = rng.uniform(-100, 0, grid.n_features)
    for s in _states(50, seed=2):
        ref = dense_rbf(grid, s)
        dense, tot = _sparse(obsf, s, cutoff)
        q_ref, q = ref @ w / ref.sum(), dense @ w / tot
        assert abs(q - q_ref) <= tol * np.abs(w).max()


def test_index_order_first_variable_slowest():
    g = RBFGrid((np.array([0.0, 1.0]), np.array([0.0, 1.0, 2.0])), (np.full(2, 0.1), np.full(3, 0.1)))
    phi = dense_rbf(g, np.array([1.0, 0.0]))
    assert int(np.argmax(phi)) == 1 * 3 + 0


def test_nearest_centre_always_active():
    cfg = schemes.scheme("DRL-ObsL-Ind")
    dense, tot = _sparse(cfg, np.array([1.0, 0.0, 0.0, 0.0]), 3.0)
    assert tot > 0 and np.count_nonzero(dense) >= 1


def test_tabular_nearest_node_clipped_ties_up():
    g = TabularGrid((np.array([0.0, 1.0, 2.0]), np.array([0.0, 10.0])))
    assert g.n_features == 6
    di = np.array([[0, 3, 0, 2], [1, 2, 3, 1]], np.int64)
    cent = np.concatenate(g.nodes)
    cases = {(0.4, 1.0): 0, (0.5, 1.0): 2, (1.6, 6.0): 5, (-9.0, 99.0): 1, (9.0, -9.0): 4}
    for (x, y), want in cases.items():
        assert tabular_index(np.array([x, y]), di, 0, 2, cent) == want
