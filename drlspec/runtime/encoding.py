"""φ(s) for one learner, callable from Python: the observation of feature learners.

:class:`FeatureEncoder` wraps the compiled feature helpers of :mod:`.features` (the same
code the kernel runs, so both paths see bit-identical features) and returns an
:class:`ActiveSet` per state.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .codes import G_DOFF, G_KIND, G_NDIM, G_NFEAT, KIND_RBF
from .features import RBFGrid, TabularGrid, rbf_active, tabular_index
from .packing import FeatureGroups, pack_groups


@dataclass(frozen=True, eq=False)
class ActiveSet:
    """The features with non-negligible φ at a state: row 0 of ``idx`` / ``phi``, ``n`` long.

    (Two-row arrays because the compiled helpers index rows; row 1 is scratch space.)
    """

    idx: np.ndarray
    phi: np.ndarray
    n: int
    total: float
    """Σφ over the active set (Q = Σφw / Σφ)."""


class FeatureEncoder:
    """RBF or tabular features of the state variables ``state_idx``."""

    def __init__(self, features: RBFGrid | TabularGrid, state_idx: np.ndarray, cutoff: float) -> None:
        _, self.groups = pack_groups([(features, np.asarray(state_idx, np.int64))])
        self.cutoff = cutoff
        self.n_features = int(self.groups.groups[0, G_NFEAT])
        self._mu = np.zeros(self.groups.centres.size)
        self._k = np.zeros(self.groups.centres.size, np.int64)

    def encode(self, s: np.ndarray) -> ActiveSet:
        """The active set of φ(s)."""
        g: FeatureGroups = self.groups
        idx = np.zeros((2, self.n_features), np.int64)
        phi = np.zeros((2, self.n_features))
        doff, ndim = int(g.groups[0, G_DOFF]), int(g.groups[0, G_NDIM])
        if g.groups[0, G_KIND] == KIND_RBF:
            args = (g.dims, doff, ndim, g.centres, g.inv_widths, self.cutoff, self._mu, self._k, idx, phi, 0, 1)
            n, total = rbf_active(s, *args)
            return ActiveSet(idx, phi, int(n), float(total))
        idx[0, 0] = tabular_index(s, g.dims, doff, ndim, g.centres)
        phi[0, 0] = 1.0
        return ActiveSet(idx, phi, 1, 1.0)
