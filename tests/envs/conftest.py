"""Compiled worlds for the tests of one world: the ``world`` module the test module imports."""

from __future__ import annotations

import pytest
from world_helpers import Step, compiled


@pytest.fixture(scope="module")
def noiseless(request: pytest.FixtureRequest) -> tuple[Step, Step]:
    """reset and step of the test module's ``world`` without noise."""
    return compiled(request.module.world, noise=0.0)


@pytest.fixture(scope="module")
def noisy(request: pytest.FixtureRequest) -> tuple[Step, Step]:
    """reset and step of the test module's ``world`` with its default noise."""
    return compiled(request.module.world)
