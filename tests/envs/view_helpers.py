"""Helpers shared by the tests that reach drlspec's views through outside libraries."""

from __future__ import annotations

import warnings
from collections.abc import Callable, Iterator
from typing import Any

import pytest

from drlspec.envs import gym as shipped


@pytest.fixture(scope="module", autouse=True)
def private_code_cache(tmp_path_factory: pytest.TempPathFactory) -> Iterator[None]:
    """The registered ids generate into a code cache of the test session's own."""
    patch = pytest.MonkeyPatch()
    patch.setenv("DRLSPEC_CACHE", str(tmp_path_factory.mktemp("cache")))
    shipped._package.cache_clear()
    yield
    shipped._package.cache_clear()
    patch.undo()


def warned(action: Callable[[], Any]) -> list[str]:
    """The messages of every warning ``action`` gave."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        action()
    return [str(w.message) for w in caught]
