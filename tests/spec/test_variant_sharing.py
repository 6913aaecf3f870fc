"""Variants share the base spec's data instead of copying it, so nothing may mutate it."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest

from drlspec.codegen.render import build_package
from drlspec.spec.build import build_spec, source_map
from drlspec.spec.loader import load_yaml_file

SPECS = sorted((Path(__file__).resolve().parents[2] / "specs").glob("*.yaml"))


@pytest.mark.parametrize("path", SPECS, ids=[p.name for p in SPECS])
def test_building_and_generating_every_variant_leaves_the_base_data_untouched(path: Path) -> None:
    document = load_yaml_file(str(path))
    before = copy.deepcopy(document.data)
    base = build_spec(document.data, source_map(document))
    for name in base.spec.variants:
        loaded = build_spec(document.data, source_map(document), name)
        assert loaded.data is not document.data
    build_package(base)
    assert document.data == before
