"""NeASh in action-index space (the 2015 dribbling code, docs/code-facts.md §10.3): the proposals on
hand-built cases, kernel against reference, the spec option and its refusals."""

from __future__ import annotations

import dataclasses
import importlib
import os
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from numba import njit

from drlspec.codegen.render import build_package
from drlspec.runtime import has_compiled_form, run_one, run_reference
from drlspec.runtime.config import Coordination, Exploration, LearnerConfig, RunConfig, Schedule
from drlspec.runtime.features import TabularGrid
from drlspec.runtime.kernel_transfer import pack_transfer
from drlspec.runtime.sources.neash_index import IndexNearbyActionSharing
from drlspec.runtime.transfer import TransferConfig, index_proposal
from drlspec.spec.build import SourceMap, build_spec
from drlspec.spec.transfer import Transfer
from drlspec.validate import check

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from tests.runtime.reference_configs import envs_3dmc as env

ROOT = Path(__file__).resolve().parents[2]

VX = np.linspace(0.0, 100.0, 17)  # dribbling's v_x grid, 6.25 mm/s apart
VY = np.arange(-40.0, 41.0, 5.0)  # v_y: 17 values, 5 mm/s apart


@njit
def fixed_source(s, v):
    """A source that asks for (s[0], s[1]): the tests choose the source's action through the state."""
    v[0] = s[0]
    v[1] = s[1]


@njit
def bang_bang(s, v):
    """The 3DMC source: push along each axis's velocity."""
    v[0] = 1.0 if s[1] >= 0.0 else -1.0
    v[1] = 1.0 if s[3] >= 0.0 else -1.0


def _scripted(source: IndexNearbyActionSharing, draws: list[tuple[float, float, float]]) -> np.random.Generator:
    """Make ``source`` take its (n, n′, u) draws from ``draws``, in order; the generator left is for ties."""
    queue = list(draws)
    source._draws = lambda rng: queue.pop(0)  # type: ignore[method-assign]
    return np.random.default_rng(0)


def _transfer(source: Any, low: list[float], high: list[float], **settings: Any) -> TransferConfig:
    values = {"schedule": Schedule(0.5), "epsilon": Schedule(0.25), "synchronized": False, **settings}
    return TransferConfig("neash", source, np.array(low), np.array(high), space="index", **values)


def _dribbling_run(**settings: Any) -> RunConfig:
    """Two agents with dribbling's v_x and v_y action sets and a source that asks for (s[0], s[1])."""
    nodes = (np.linspace(-1.2, 0.6, 10), np.linspace(-0.07, 0.07, 8))
    ex = Exploration("egreedy", Schedule(0.1))
    learners = tuple(
        LearnerConfig(TabularGrid(nodes), np.array([0, 1]), table[:, None], np.array([k]), 0.3, 0.99, 0.9, ex)
        for k, table in enumerate((VX, VY))
    )
    transfer = _transfer(fixed_source, [0.0, -40.0], [100.0, 40.0], **settings)
    return RunConfig(learners, Coordination(), action_source="neash_index", transfer=transfer)


def _dribbling_pair(**settings: Any) -> IndexNearbyActionSharing:
    source = IndexNearbyActionSharing(_dribbling_run(**settings))
    source.start_episode(0, 10)
    return source


def test_index_proposal_rounds_halves_up_and_clips_to_the_action_set():
    assert index_proposal(8, 2.0, 1.0, 0.5, 17) == 9
    assert index_proposal(8, 2.0, 0.3, 0.5, 17) == 8  # 8.3 → 8
    assert index_proposal(3, 1.0, 2.0, 0.25, 17) == 4  # 3.5 → 4, as the original's round
    assert index_proposal(3, 1.0, -2.0, 0.25, 17) == 3  # 2.5 → 3 (halves up; MATLAB too, above 0)
    assert index_proposal(16, 2.0, 3.0, 1.0, 17) == 16  # 22 → clipped to the last action
    assert index_proposal(0, 1.0, -5.0, 1.0, 17) == 0  # −5 → clipped to the first
    assert index_proposal(5, 2.0, 7.0, 0.0, 17) == 5  # weight 0: the action itself


def test_source_and_target_proposals_on_hand_built_cases():
    source = _dribbling_pair()
    assert source.p == 0.5 and source.epsilon == 0.25
    q_x = np.zeros(17)
    q_y = np.zeros(17)
    q_y[[3, 5]] = 1.0  # two best actions: the greedy index is the first, 3
    s = np.array([50.0, 12.0, 0.0, 0.0])  # the source asks v_x = 50 (index 8), v_y = 12 (index 10)
    # agent x: n = 1, n′ unused, u = 0.1 < p → source: round(8 + 2·1·(1 − 0.5)) = 9
    # agent y: n unused, n′ = 2, u = 0.9 ≥ p → target: round(3 + 1·2·0.25) = round(3.5) = 4
    rng = _scripted(source, [(1.0, -9.0, 0.1), (9.0, 2.0, 0.9)])
    assert source.select(s, [0, 0], [q_x, q_y], rng) == [9, 4]
    # the ends: the source at v_x = 100 pushed up stays at 16; the greedy 0 pushed down stays at 0
    rng = _scripted(source, [(3.0, 0.0, 0.0), (0.0, -9.0, 0.99)])
    assert source.select(np.array([100.0, 0.0, 0, 0]), [5, 5], [q_x, np.zeros(17)], rng) == [16, 0]


def test_the_target_noise_follows_epsilon_not_p():
    source = _dribbling_pair(schedule=Schedule(1.0, "pct5", 6.0), epsilon=Schedule(1.0, "pct5", 8.0))
    source.start_episode(250, 2000)
    assert source.p == pytest.approx(0.05 ** (6 * 250 / 2000))
    assert source.epsilon == pytest.approx(0.05 ** (8 * 250 / 2000))
    steps = 4.0 / source.epsilon  # n′ chosen so that n′·ε = 4 index steps exactly
    rng = _scripted(source, [(0.0, steps, 0.999), (0.0, 0.0, 0.999)])
    q = np.zeros(17)
    q[6] = 1.0
    assert source.select(np.zeros(4), [0, 0], [q, q], rng) == [10, 6]


def test_synchronized_draws_are_shared_by_the_agents():
    source = _dribbling_pair(synchronized=True)
    rng = _scripted(source, [(1.0, 0.0, 0.2)])  # one n, one n′, one u for both agents
    s = np.array([50.0, 12.0, 0.0, 0.0])  # source indices 8 and 10, both nudged by the same n
    assert source.select(s, [0, 0], [np.zeros(17), np.zeros(17)], rng) == [9, 11]


def test_velocity_neash_refuses_an_index_space_config():
    from drlspec.runtime.sources.neash import NearbyActionSharing

    run = _dribbling_run()
    with pytest.raises(ValueError, match="neash_index"):
        NearbyActionSharing(dataclasses.replace(run, action_source="neash"))
    with pytest.raises(ValueError, match="does not match transfer space"):
        pack_transfer(dataclasses.replace(run, action_source="neash"), 2)


def _3dmc_run(synchronized: bool, ties: str) -> RunConfig:
    nodes = (np.linspace(-1.2, 0.6, 10), np.linspace(-0.07, 0.07, 8))
    table = np.linspace(-1.0, 1.0, 5)[:, None]
    ex = Exploration("egreedy", Schedule(0.3, "exp", 3.0))
    learners = tuple(
        LearnerConfig(TabularGrid(nodes), np.array(sidx), table, np.array([k]), 0.3, 0.99, 0.9, ex, q_init=1.0)
        for k, sidx in enumerate(([0, 1], [2, 3]))
    )
    transfer = _transfer(
        bang_bang,
        [-1.0, -1.0],
        [1.0, 1.0],
        schedule=Schedule(1.0, "exp", 4.0),
        epsilon=Schedule(1.0, "pct5", 3.0),
        synchronized=synchronized,
        index_ties=ties,
    )
    return RunConfig(learners, Coordination(), max_steps=600, action_source="neash_index", transfer=transfer)


@pytest.mark.parametrize(("synchronized", "ties"), [(False, "first"), (True, "random")])
def test_kernel_equals_reference(synchronized: bool, ties: str):
    run = _3dmc_run(synchronized, ties)
    assert has_compiled_form(env, run)
    fast = run_one(env, run, 6, np.random.SeedSequence(11))
    slow = run_reference(env, run, 6, np.random.SeedSequence(11))
    np.testing.assert_array_equal(fast.steps, slow.steps)
    np.testing.assert_array_equal(fast.returns, slow.returns)
    assert fast.weights is not None and slow.weights is not None
    for mine, theirs in zip(fast.weights, slow.weights, strict=True):
        np.testing.assert_array_equal(mine, theirs)


def _dribbling() -> dict[str, Any]:
    return yaml.safe_load((ROOT / "specs" / "dribbling.yaml").read_text(encoding="utf-8"))


def _findings(data: dict[str, Any], variant: str) -> set[tuple[str, str, str]]:
    loaded = build_spec(data, SourceMap("spec.yaml", {}, {}), variant)
    return {(f.rule, f.severity, str(f.path)) for f in check(loaded)}


def test_the_dribbling_transfer_scheme_runs_alike_in_kernel_and_reference(tmp_path: Path, monkeypatch):
    """The generated DRL+Transfer scheme (index space): the same episodes, index terms included."""
    monkeypatch.setenv("DRLSPEC_CACHE", os.environ.get("DRLSPEC_CACHE", str(tmp_path / "cache")))
    base = build_spec(_dribbling(), SourceMap("spec.yaml", {}, {}))
    package = build_package(base, "DRL+Transfer")
    code = package.files["schemes/drl_transfer.py"]
    assert 'action_source="neash_index"' in code and 'space="index"' in code
    for name, text in package.files.items():
        (tmp_path / "pkg" / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / "pkg" / name).write_text(text, encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    scheme = importlib.import_module("pkg.schemes.drl_transfer")
    assert has_compiled_form(scheme, scheme.RUN)
    fast = run_one(scheme, scheme.RUN, 4, np.random.SeedSequence(3))
    slow = run_reference(scheme, scheme.RUN, 4, np.random.SeedSequence(3))
    np.testing.assert_array_equal(fast.steps, slow.steps)
    np.testing.assert_array_equal(fast.returns, slow.returns)
    np.testing.assert_array_equal(fast.terms, slow.terms)


def test_the_spec_option_round_trips():
    data = _dribbling()
    block = data["variants"]["DRL+Transfer"]["overrides"]["model"]["transfer"]
    source = {"kind": "linear", "inputs": ["rho"], "gains": {"v_x": [1]}}
    transfer = Transfer.model_validate({**block, "source": source})
    assert transfer.space == "index" and transfer.index_noise is not None
    again = Transfer.model_validate(transfer.model_dump(by_alias=True))
    assert again == transfer
    assert Transfer.model_validate({"kind": "neash", "source": transfer.source}).space == "velocity"


def _transfer_block(data: dict[str, Any], variant: str) -> dict[str, Any]:
    return data["variants"][variant]["overrides"]["model"]["transfer"]


def test_index_space_is_refused_where_it_means_nothing():
    data = _dribbling()
    _transfer_block(data, "DRL+CoSh")["space"] = "index"
    assert ("transfer-space", "error", "model.transfer.space") in _findings(data, "DRL+CoSh")
    data = _dribbling()
    del _transfer_block(data, "DRL+Transfer")["index_noise"]
    assert ("transfer-space", "error", "model.transfer.space") in _findings(data, "DRL+Transfer")
    data = _dribbling()
    _transfer_block(data, "DRL+Transfer").update(noise="triangular", noise_scale=8)
    found = _findings(data, "DRL+Transfer")
    assert {("transfer-space", "error", f"model.transfer.{k}") for k in ("noise", "noise_scale")} <= found
    data = _dribbling()
    _transfer_block(data, "DRL+NeASh")["index_noise"] = {"epsilon_decay": {"kind": "five_percent", "rate": 8}}
    assert ("transfer-space", "error", "model.transfer.index_noise") in _findings(data, "DRL+NeASh")
    assert not {r for r, _, _ in _findings(_dribbling(), "DRL+Transfer")} & {"transfer-space"}


def test_index_space_needs_one_dimension_per_agent():
    data = _dribbling()
    agents = data["agents"]
    agents["agent_x"]["controls"] = ["v_x", "v_y"]
    del agents["agent_y"]
    variant = data["variants"]["DRL+Transfer"]["overrides"]
    variant["agents"]["agent_x"]["model"]["transfer"]["source"] = {
        "kind": "linear",
        "inputs": ["rho", "phi"],
        "gains": {"v_x": [2, 0], "v_y": [0, -1]},
    }
    del variant["agents"]["agent_y"]
    found = _findings(data, "DRL+Transfer")
    assert ("transfer-space", "error", "model.transfer.space") in found


def test_located_message_of_the_cli(tmp_path: Path):
    from drlspec_cli.app import app
    from typer.testing import CliRunner

    text = (ROOT / "specs" / "dribbling.yaml").read_text(encoding="utf-8")
    cosh = "transfer: {kind: cosh, probability: 1,"
    broken = text.replace(cosh, "transfer: {kind: cosh, space: index, probability: 1,")
    assert broken != text
    (tmp_path / "d.yaml").write_text(broken, encoding="utf-8")
    result = CliRunner().invoke(app, ["validate", str(tmp_path / "d.yaml")])
    assert result.exit_code == 1
    assert "space: index is a NeASh rule" in result.output and "d.yaml:" in result.output
