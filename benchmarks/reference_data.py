"""The one index of reference data: the original experiments' per-run curves.

Every benchmark and test that compares against the original results reaches the data
through this module or the package's index it re-exports (``drlspec.reproduce.originals``, which
``drlspec reproduce`` reads), by scheme label, never by path.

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

from drlspec.reproduce.originals import (
    FILES_3DMC,
    FILES_DRIBBLING,
    FILES_PUSHING,
    available,
    original_3dmc,
    original_dribbling,
    original_dribbling_runs,
    original_pushing,
    reference_root,
)

# The file index and its readers live in the package (``drlspec reproduce`` needs them); these names
# stay here for the benchmark scripts and tests that reach the data through this module.
REFERENCE = reference_root()
THREE_DMC = REFERENCE / "3dmc"
PUSHING = REFERENCE / "pushing"
DRIBBLING = REFERENCE / "dribbling"

__all__ = [
    "DRIBBLING",
    "FILES_3DMC",
    "FILES_DRIBBLING",
    "FILES_PUSHING",
    "MEDIANS_3DMC",
    "PUSHING",
    "REFERENCE",
    "THREE_DMC",
    "available",
    "original_3dmc",
    "original_dribbling",
    "original_dribbling_runs",
    "original_pushing",
]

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
