"""The one index of reference data: the original experiments' per-run curves.

Every benchmark and test that compares against the original results reaches the data
through this module (by scheme label), never by path.

``benchmarks/reference/3dmc/*.csv`` — the 3D mountain car, Table 5.3 of the thesis: one file
per scheme, extracted from the thesis repository's result files; columns ``episode``,
``mean``, ``sem``, ``std`` and one ``runNN`` column per independent run (24 or 25 runs ×
300 episodes of per-episode return, mean over agents).

``benchmarks/reference/pushing/pushing_*.csv`` — ball-pushing, thesis §5.3 (Table 5.5's learning
phase): across-run curves only (the original stored no per-run goals); columns ``episode``,
``cum_goal_pct_mean/std/sem`` (the running % of goals over episodes 1 … i, mean over runs) and
``per_episode_goal_pct_mean_over_runs`` (recovered exactly from the running mean). 1000 episodes.

``benchmarks/reference/dribbling/dribbling_*.csv`` — ball-dribbling, thesis §5.4 (Table 5.7): per
episode the mean and SE over runs of the fitness F, %SFmax, %TFS and the episode time (2000
episodes); ``*_perrun_final.csv``: each run's last-10 % F, %SFmax and %TFS.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

REFERENCE = Path(__file__).resolve().parent / "reference"
THREE_DMC = REFERENCE / "3dmc"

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
"""3DMC scheme label → its file of original per-run curves."""

MEDIANS_3DMC = {
    "CRL-5a": -210,
    "CRL-9a": -217,
    "DRL-ObsF-Ind": -189,
    "DRL-ObsF-CAdec": -183,
    "DRL-ObsF-CAinc": -216,
    "DRL-ObsF-Lenient": -206,
    "DRL-ObsL-Ind": -442,
    "DRL-ObsL-CAdec": -186,
    "DRL-ObsL-CAinc": -225,
    "DRL-ObsL-Lenient": -199,
}
"""Median over runs of the last-10 % mean return, as the thesis reports it (Table 5.3)."""


def original_3dmc(label: str) -> np.ndarray:
    """The original per-run returns of a 3DMC scheme (runs × episodes)."""
    path = THREE_DMC / FILES_3DMC[label]
    header = path.read_text(encoding="utf-8").splitlines()[0].split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    columns = [i for i, name in enumerate(header) if name.startswith("run")]
    return data[:, columns].T


PUSHING = REFERENCE / "pushing"
DRIBBLING = REFERENCE / "dribbling"

FILES_PUSHING = {
    "CRL": "pushing_CRL.csv",
    "DRL-Ind": "pushing_DRL-Ind.csv",
    "DRL-CAdec": "pushing_DRL-CAdec.csv",
    "DRL-CAinc": "pushing_DRL-CAinc.csv",
    "DRL-Lenient-b0.7": "pushing_DRL-Lenient_b0.7.csv",
    "DRL-Lenient-b0.6": "pushing_DRL-Lenient_b0.6.csv",
    "DRL-Hybrid": "pushing_DRL-Hybrid_fuzzyQ.csv",
}
"""Ball-pushing scheme label (specs/ball_pushing.yaml) → its file of original across-run curves."""

FILES_DRIBBLING = {
    "DRL-Ind": "dribbling_DRL-Ind",
    "DRL-CAdec": "dribbling_DRL-CAdec_a0.1_l0.9_T21_d8",
    "DRL-CAdec (May 2016)": "dribbling_DRL-CAdec",
    "DRL-Lenient": "dribbling_DRL-Lenient",
}
"""Ball-dribbling label → file stem (``.csv`` curves, ``_perrun_final.csv`` per-run finals).

``DRL-CAdec`` is the run with the spec's parameters (α 0.1, λ 0.9, T0 21, dec 8; 24 runs, the
thesis figure's curve); ``DRL-CAdec (May 2016)`` (α 0.2, λ 0.8, T0 11, dec 7) gives Table 5.7's 20.3."""


def original_pushing(label: str) -> dict[str, np.ndarray]:
    """The original ball-pushing curves of a scheme by column name (1000 episodes each)."""
    return _columns(PUSHING / FILES_PUSHING[label])


def original_dribbling(label: str) -> dict[str, np.ndarray]:
    """The original ball-dribbling curves of a scheme by column name (2000 episodes each)."""
    return _columns(DRIBBLING / f"{FILES_DRIBBLING[label]}.csv")


def original_dribbling_runs(label: str) -> dict[str, np.ndarray]:
    """Each original run's last-10 % F, %SFmax and %TFS (``fitness_last10``, ``SFmax_last10``, ``TFS_last10``)."""
    return _columns(DRIBBLING / f"{FILES_DRIBBLING[label]}_perrun_final.csv")


def _columns(path: Path) -> dict[str, np.ndarray]:
    header = path.read_text(encoding="utf-8").splitlines()[0].split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, k] for k, name in enumerate(header)}


def available() -> bool:
    """True if the reference files are present (they are in the repository)."""
    files = [THREE_DMC / name for name in FILES_3DMC.values()] + [PUSHING / name for name in FILES_PUSHING.values()]
    tails = (".csv", "_perrun_final.csv")
    files += [DRIBBLING / f"{stem}{tail}" for stem in FILES_DRIBBLING.values() for tail in tails]
    return all(path.exists() for path in files)
