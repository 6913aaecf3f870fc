"""The original experiments' stored runs, by scheme label: the one index the product reads them through.

The files sit in ``benchmarks/reference/`` of the repository (``$DRLSPEC_REFERENCE`` replaces the
folder); ``benchmarks/reference_data.py`` documents their columns. Every comparison with the
original runs — ``drlspec reproduce`` and the benchmark scripts — reaches them by label here.

- 3D mountain car (Table 5.3): one CSV per scheme, a ``runNN`` column per run (return per episode).
- Ball-pushing (Table 5.5's learning phase): across-run curves only; the per-episode % goals over
  runs is the ``per_episode_goal_pct_mean_over_runs`` column, the running mean ``cum_goal_pct_mean``.
- Ball-dribbling (Table 5.7): per-episode mean curves of F, %SFmax, %TFS and each run's last-10 %.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np


def reference_root() -> Path:
    """``$DRLSPEC_REFERENCE``, else ``benchmarks/reference`` of the repository this package sits in."""
    configured = os.environ.get("DRLSPEC_REFERENCE")
    return Path(configured) if configured else Path(__file__).resolve().parents[2] / "benchmarks" / "reference"


FILES_3DMC = {
    "CRL-5a": "3dmc_CRL_5actions.csv",
    "CRL-9a": "3dmc_CRL_9actions.csv",
    "DRL-ObsF-Ind": "3dmc_DRL-Ind_jointState.csv",
    "DRL-ObsF-CAdec": "3dmc_DRL-CAdec_jointState.csv",
    "DRL-ObsF-CAinc": "3dmc_DRL-CAinc_jointState.csv",
    "DRL-ObsF-Lenient": "3dmc_DRL-Lenient_jointState.csv",
    "DRL-ObsL-Ind": "3dmc_DRL-Ind_indivState.csv",
    "DRL-ObsL-CAdec": "3dmc_DRL-CAdec_indivState.csv",
    "DRL-ObsL-CAinc": "3dmc_DRL-CAinc_indivState.csv",
    "DRL-ObsL-Lenient": "3dmc_DRL-Lenient_indivState.csv",
}
"""3DMC scheme label → its file of original per-run curves (``3dmc/``)."""

FILES_PUSHING = {
    "CRL": "pushing_CRL.csv",
    "DRL-Ind": "pushing_DRL-Ind.csv",
    "DRL-CAdec": "pushing_DRL-CAdec.csv",
    "DRL-CAinc": "pushing_DRL-CAinc.csv",
    "DRL-Lenient-b0.7": "pushing_DRL-Lenient_b0.7.csv",
    "DRL-Lenient-b0.6": "pushing_DRL-Lenient_b0.6.csv",
    "DRL-Hybrid": "pushing_DRL-Hybrid_fuzzyQ.csv",
}
"""Ball-pushing scheme label → its file of original across-run curves (``pushing/``)."""

FILES_DRIBBLING = {
    "DRL-Ind": "dribbling_DRL-Ind",
    "DRL-CAdec": "dribbling_DRL-CAdec_a0.1_l0.9_T21_d8",
    "DRL-CAdec (May 2016)": "dribbling_DRL-CAdec",
    "DRL-Lenient": "dribbling_DRL-Lenient",
}
"""Ball-dribbling label → file stem (``dribbling/``; ``.csv`` curves, ``_perrun_final.csv`` per-run finals)."""


def _columns(path: Path) -> dict[str, np.ndarray]:
    header = path.read_text(encoding="utf-8").splitlines()[0].split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, k] for k, name in enumerate(header)}


def original_3dmc(label: str) -> np.ndarray:
    """The original per-run returns of a 3DMC scheme (runs × episodes)."""
    columns = _columns(reference_root() / "3dmc" / FILES_3DMC[label])
    return np.stack([values for name, values in columns.items() if name.startswith("run")])


def original_pushing(label: str) -> dict[str, np.ndarray]:
    """The original ball-pushing curves of a scheme by column name (1000 episodes each)."""
    return _columns(reference_root() / "pushing" / FILES_PUSHING[label])


def original_dribbling(label: str) -> dict[str, np.ndarray]:
    """The original ball-dribbling curves of a scheme by column name (2000 episodes each)."""
    return _columns(reference_root() / "dribbling" / f"{FILES_DRIBBLING[label]}.csv")


def original_dribbling_runs(label: str) -> dict[str, np.ndarray]:
    """Each original run's last-10 % F, %SFmax and %TFS (``fitness_last10``, ``SFmax_last10``, ``TFS_last10``)."""
    return _columns(reference_root() / "dribbling" / f"{FILES_DRIBBLING[label]}_perrun_final.csv")


def available() -> bool:
    """True if every reference file is present (they are in the repository)."""
    root = reference_root()
    files = [root / "3dmc" / name for name in FILES_3DMC.values()]
    files += [root / "pushing" / name for name in FILES_PUSHING.values()]
    tails = (".csv", "_perrun_final.csv")
    files += [root / "dribbling" / f"{stem}{tail}" for stem in FILES_DRIBBLING.values() for tail in tails]
    return all(path.exists() for path in files)


def episode_matrices(folder: Path) -> dict[str, np.ndarray] | None:
    """Every column after ``run, episode`` of ``folder/episodes.csv`` as a runs × episodes matrix.

    The keys keep the file's order, so the first is the spec's index. ``None`` if there is no file.
    """
    path = folder / "episodes.csv"
    if not path.exists():
        return None
    header = path.read_text(encoding="utf-8").split("\n", 1)[0].split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    runs, episodes = int(data[:, 0].max()), int(data[:, 1].max())
    rows, cols = data[:, 0].astype(int) - 1, data[:, 1].astype(int) - 1
    found = {}
    for column, name in enumerate(header[2:], start=2):
        matrix = np.empty((runs, episodes))
        matrix[rows, cols] = data[:, column]
        found[name] = matrix
    return found
