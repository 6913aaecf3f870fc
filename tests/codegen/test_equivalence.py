"""The code generated from specs/mountain_car_3d.yaml trains exactly like the hand-written reference
configurations of the tests (all ten schemes of Table 5.3)."""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

import numpy as np
import pytest

from drlspec.runtime.api import run_one

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
from tests.runtime.reference_configs import schemes_3dmc as reference  # noqa: E402

sys.path.remove(str(ROOT))

MODULES = {
    "CRL-5a": "crl_5a",
    "CRL-9a": "crl_9a",
    "DRL-ObsF-Ind": "drl_obsf_ind",
    "DRL-ObsF-CAdec": "drl_obsf_cadec",
    "DRL-ObsF-CAinc": "drl_obsf_cainc",
    "DRL-ObsF-Lenient": "drl_obsf_lenient",
    "DRL-ObsL-Ind": "drl_obsl_ind",
    "DRL-ObsL-CAdec": "drl_obsl_cadec",
    "DRL-ObsL-CAinc": "drl_obsl_cainc",
    "DRL-ObsL-Lenient": "drl_obsl_lenient",
}


def test_every_scheme_has_a_reference():
    assert set(MODULES) == set(reference.SCHEMES)


@pytest.mark.parametrize("label", MODULES)
def test_bit_identical_to_the_reference(label: str) -> None:
    sys.path.insert(0, str(ROOT))
    try:
        scheme = importlib.import_module(f"generated.mountain_car_3d.schemes.{MODULES[label]}")
    finally:
        sys.path.remove(str(ROOT))
    episodes = 20 if "ObsL" in label else 6
    ours = run_one(scheme, scheme.RUN, episodes, np.random.SeedSequence(11))
    theirs = run_one(reference.env_for(label), reference.scheme(label), episodes, np.random.SeedSequence(11))
    assert np.array_equal(ours.returns, theirs.returns)
    assert np.array_equal(ours.steps, theirs.steps)
