"""One runner, one seeding convention: ``run_many`` and ``drlspec run`` make the same runs, and
the generated ``__main__`` writes where ``drlspec run`` does."""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

import numpy as np

from drlspec.experiments import cli
from drlspec.experiments.package import DEFAULT_JOBS, default_results
from drlspec.experiments.runner import train_one
from drlspec.runtime import run_many, run_seed

ROOT = Path(__file__).resolve().parents[2]
MODULE = "generated.mountain_car_3d.schemes.drl_obsl_ind"


def test_run_many_makes_the_runs_drlspec_run_makes():
    sys.path.insert(0, str(ROOT))
    try:
        scheme = importlib.import_module(MODULE)
    finally:
        sys.path.remove(str(ROOT))
    ours = run_many(scheme, scheme.RUN, 3, 2, seed=2015, label="DRL-ObsL-Ind")
    for index, result in enumerate(ours):
        returns, steps, _, _ = train_one(str(ROOT), MODULE, 3, 2015, "DRL-ObsL-Ind", index)
        assert np.array_equal(result.returns, returns) and np.array_equal(result.steps, steps)
    assert not np.array_equal(ours[0].steps, ours[1].steps)


def test_run_seed_depends_on_seed_label_and_index_only():
    a = run_seed(7, "X", 3).generate_state(4)
    assert np.array_equal(a, run_seed(7, "X", 3).generate_state(4))
    for other in (run_seed(8, "X", 3), run_seed(7, "Y", 3), run_seed(7, "X", 2)):
        assert not np.array_equal(a, other.generate_state(4))


def test_generated_main_shares_drlspec_run_defaults():
    args = cli._arguments([])
    assert args.out is None and args.jobs == DEFAULT_JOBS and not args.quiet
    assert default_results("generated.mountain_car_3d") == Path("results") / "mountain_car_3d"
    assert default_results("mountain_car_3d") == Path("results") / "mountain_car_3d"
