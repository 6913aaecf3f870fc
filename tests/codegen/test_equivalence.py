"""The code generated from specs/mountain_car_3d.yaml trains exactly like the runtime's hand-written reference."""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

import numpy as np
import pytest

from drlspec.runtime import _testing_envs, _testing_envs_crl
from drlspec.runtime import _testing_schemes as reference
from drlspec.runtime.api import run_one

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize(
    ("label", "module", "hand_env"),
    [("CRL-5a", "crl_5a", _testing_envs_crl), ("DRL-ObsL-Lenient", "drl_obsl_lenient", _testing_envs)],
)
def test_bit_identical_to_the_reference(label: str, module: str, hand_env) -> None:
    sys.path.insert(0, str(ROOT))
    try:
        scheme = importlib.import_module(f"generated.mountain_car_3d.schemes.{module}")
    finally:
        sys.path.remove(str(ROOT))
    ours = run_one(scheme, scheme.RUN, 20, np.random.SeedSequence(11))
    theirs = run_one(hand_env, reference.scheme(label), 20, np.random.SeedSequence(11))
    assert np.array_equal(ours.returns, theirs.returns)
    assert np.array_equal(ours.steps, theirs.steps)
