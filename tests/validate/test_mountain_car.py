"""The validator's conclusions for the thesis's worked example (3D mountain car)."""

from __future__ import annotations

from drlspec.resolved import ResolvedSpec
from drlspec.spec.build import load_spec
from drlspec.validate import check
from drlspec.validate.propositions import inferred_state
from drlspec.validate.resources import resources

MC3D = "specs/mountain_car_3d.yaml"


def test_inferred_state_subsets_are_own_axis() -> None:
    ctx = ResolvedSpec(load_spec(MC3D))
    assert inferred_state(ctx, "agent_x") == ["x", "x_dot"]
    assert inferred_state(ctx, "agent_y") == ["y", "y_dot"]


def test_table_5_2_memory_cells() -> None:
    drl = resources(ResolvedSpec(load_spec(MC3D, "DRL-ObsF-Ind")))
    assert drl is not None
    assert (drl.total, drl.crl_cells) == (17_496, 26_244)
    assert drl.search_ratio == 9 / 6
    crl = resources(ResolvedSpec(load_spec(MC3D, "CRL-9a")))
    assert crl is not None and crl.total == 26_244


def test_every_variant_is_valid() -> None:
    base = load_spec(MC3D)
    for name in [None, *base.spec.variants]:
        findings = check(load_spec(MC3D, name))
        assert [f for f in findings if f.severity != "info"] == [], name


def test_coupling_through_diagonal_rescaling_is_reported() -> None:
    messages = [f.message for f in check(load_spec(MC3D))]
    assert (
        "fy (agent_y's action) also changes x, x_dot, which agent_x needs: the agents are coupled through the dynamics"
        in messages
    )
