"""The robot-soccer problems train from their specs: derived quantities, time step, first-action ε,
per-episode outcomes and index terms, % goals and the dribbling fitness (docs/code-facts.md §4.6, §6.4, §6.5)."""

from __future__ import annotations

import csv
import dataclasses
import importlib
import sys
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
import pytest
import yaml

from drlspec import api
from drlspec.codegen.render import build_package
from drlspec.envs.simulators import biped_dribbling, differential_robot_pushing
from drlspec.errors import SpecError
from drlspec.experiments.metrics import episode_columns
from drlspec.runtime import has_compiled_form, run_one, run_reference
from drlspec.runtime.codes import OUTCOME_FAILURE, OUTCOME_SUCCESS
from drlspec.runtime.config import Schedule
from drlspec.spec.build import SourceMap, build_spec
from drlspec.validate import check

ROOT = Path(__file__).resolve().parents[2]


def scheme(package: str, module: str) -> ModuleType:
    """A checked-in generated scheme module (``generated/<package>/schemes/<module>.py``)."""
    sys.path.insert(0, str(ROOT))
    try:
        return importlib.import_module(f"generated.{package}.schemes.{module}")
    finally:
        sys.path.remove(str(ROOT))


def spec_data(name: str) -> dict[str, Any]:
    return yaml.safe_load((ROOT / "specs" / name).read_text(encoding="utf-8"))


def env_source(data: dict[str, Any]) -> str:
    return build_package(build_spec(data, SourceMap("spec.yaml", {}, {}))).files["env.py"]


def test_simulator_worlds_compute_their_derived_quantities() -> None:
    env = scheme("ball_dribbling", "drl_ind")
    names = importlib.import_module("generated.ball_dribbling.env").DESCRIPTION.vector_names
    slot = {name: k for k, name in enumerate(names)}
    s, s2 = np.zeros(env.N_STATE), np.zeros(env.N_STATE)
    rng = np.random.default_rng(3)
    env.reset(s, rng)
    env.step(s, np.array([50.0, 20.0, -30.0]), rng, s2)
    for vector in (s, s2):
        assert vector[slot["abs_gamma"]] == abs(vector[slot["gamma"]])
        assert vector[slot["abs_phi"]] == abs(vector[slot["phi"]])
    assert s2[slot["abs_gamma"]] > 0.0


def test_the_problem_time_step_reaches_the_simulator() -> None:
    data = spec_data("dribbling.yaml")
    assert '"time_step": 0.2' in env_source(data)
    data["problem"]["time_step"] = 0.1
    assert '"time_step": 0.1' in env_source(data)
    robot_x = biped_dribbling.SLOTS["robot_x"]
    moved = []
    for dt in (0.1, 0.2):
        reset = biped_dribbling.make_reset({"noise": 0.0, "time_step": dt})
        s = np.zeros(len(biped_dribbling.SLOTS))
        reset(s, np.random.default_rng(0))
        moved.append(s[robot_x])
    assert moved[1] == pytest.approx(2 * moved[0])  # the first step at v_x = 1 mm/s


def test_unused_dribbling_field_parameters_are_refused() -> None:
    data = spec_data("dribbling.yaml")
    data["dynamics"]["parameters"]["field_length"] = 6000
    found = [f for f in check(build_spec(data, SourceMap("spec.yaml", {}, {}))) if f.severity == "error"]
    assert any("field_length" in str(f.path) and "unknown key" in f.message for f in found)


def test_the_pushing_field_must_agree_with_the_simulator() -> None:
    data = spec_data("ball_pushing.yaml")
    data["dynamics"]["parameters"]["field_size"] = 900
    found = [f.rule for f in check(build_spec(data, SourceMap("spec.yaml", {}, {}))) if f.severity == "error"]
    assert found == ["simulator-parameters-agree"]
    data["dynamics"]["parameters"].pop("field_size")
    data["parameters"]["field"] = 700  # the simulator's default is 800
    with pytest.raises(SpecError, match=r"field_size is 800 \(its default\) but parameters.field is 700"):
        build_package(build_spec(data, SourceMap("spec.yaml", {}, {})))


def _same_run(world: Any, run: Any, episodes: int, seed: int = 11) -> None:
    assert has_compiled_form(world, run)
    fast = run_one(world, run, episodes, np.random.SeedSequence(seed))
    slow = run_reference(world, run, episodes, np.random.SeedSequence(seed))
    for name in ("steps", "returns", "outcomes", "terms"):
        np.testing.assert_array_equal(getattr(fast, name), getattr(slow, name), err_msg=name)


@pytest.mark.parametrize(
    ("package", "module", "episodes"),
    [
        ("ball_dribbling", "drl_ind", 4),
        ("ball_dribbling", "drl_cadec", 3),
        ("ball_dribbling", "drl_lenient", 3),
        ("ball_dribbling", "crl", 2),
        ("ball_pushing", "drl_ind", 3),
        ("ball_pushing", "drl_cadec", 2),
    ],
)
def test_kernel_equals_reference_on_the_soccer_worlds(package: str, module: str, episodes: int) -> None:
    world = scheme(package, module)
    _same_run(world, world.RUN, episodes)


def _with_first_action(run: Any, first: Schedule | None) -> Any:
    learners = tuple(
        dataclasses.replace(lc, exploration=dataclasses.replace(lc.exploration, first_action=first))
        for lc in run.learners
    )
    return dataclasses.replace(run, learners=learners)


def test_first_action_epsilon_is_trained_and_matches_the_reference() -> None:
    world = scheme("ball_dribbling", "drl_ind")
    assert all(lc.exploration.first_action == Schedule(1.0, "pct5", 6.0) for lc in world.RUN.learners)
    greedy_first = _with_first_action(world.RUN, Schedule(0.0))
    _same_run(world, greedy_first, 3)
    seed = np.random.SeedSequence(2)
    with_eps = run_one(world, world.RUN, 6, seed)
    without = run_one(world, _with_first_action(world.RUN, None), 6, seed)
    assert not np.array_equal(with_eps.returns, without.returns)


def test_dribbling_tally_counts_fault_steps_on_the_ground_truth() -> None:
    tally = biped_dribbling.make_tally({"fault_thresholds": (250.0, 15.0, 15.0)})
    slots = biped_dribbling.SLOTS
    terms = np.zeros(biped_dribbling.N_TERMS)
    for true_rho, true_gamma, perceived_rho in ((100.0, 0.0, 900.0), (260.0, 0.0, 0.0), (100.0, -16.0, 0.0)):
        s = np.zeros(len(slots))
        s[slots["true_rho"]], s[slots["true_gamma"]], s[slots["rho"]] = true_rho, true_gamma, perceived_rho
        s[slots["robot_x"]] = 1234.0
        tally(s, terms)
    assert terms.tolist() == [2.0, 1234.0]


def test_fitness_counts_only_clean_successes_as_speed() -> None:
    ends = np.array([OUTCOME_SUCCESS, OUTCOME_SUCCESS | OUTCOME_FAILURE, OUTCOME_FAILURE, 0])
    steps = np.array([300, 300, 100, 5000])
    terms = np.array([[30.0, 4800.0], [30.0, 4800.0], [50.0, 900.0], [500.0, 5900.0]])
    got = biped_dribbling.episode_indices(ends, steps, terms, 0.2)
    np.testing.assert_allclose(got["SFmax_pct"], [80.0, 0.0, 0.0, 0.0])  # 4800 mm in 60 s = 80 % of 100 mm/s
    np.testing.assert_allclose(got["TFS_pct"], [10.0, 10.0, 50.0, 10.0])
    np.testing.assert_allclose(got["fitness"], [15.0, 55.0, 75.0, 55.0])


def test_a_pushing_goal_counts_although_the_failure_test_fires_too() -> None:
    env = scheme("ball_pushing", "drl_ind")
    slots = differential_robot_pushing.SLOTS
    s = np.zeros(env.N_STATE)
    s[slots["robot_x"]], s[slots["robot_y"]], s[slots["ball_x"]], s[slots["ball_y"]] = 400.0, 100.0, 410.0, -3.0
    s[slots["goal"]] = 1.0
    assert env.success(s) and env.failure(s)
    ends = np.array([[OUTCOME_SUCCESS | OUTCOME_FAILURE, OUTCOME_FAILURE, 0]])
    steps = np.array([[120, 40, 500]])
    columns = episode_columns(env, np.zeros((1, 3, 2)), steps, ends)
    assert list(columns) == ["scored goals", "steps"]
    assert columns["scored goals"].tolist() == [[100.0, 0.0, 0.0]]


def _episodes_csv(folder: Path) -> tuple[list[str], list[list[float]]]:
    with (folder / "episodes.csv").open(encoding="utf-8") as handle:
        rows = list(csv.reader(handle))
    return rows[0], [[float(x) for x in row] for row in rows[1:]]


def test_drlspec_run_records_the_soccer_indices(tmp_path: Path) -> None:
    api.run("specs/dribbling.yaml", ["DRL-Ind"], runs=2, episodes=15, out=str(tmp_path / "d"), jobs=1, quiet=True)
    header, rows = _episodes_csv(tmp_path / "d" / "DRL-Ind")
    assert header == ["run", "episode", "fitness", "SFmax_pct", "TFS_pct", "steps"]
    for _, _, fitness, sf_max, tfs, steps in rows:
        assert fitness == pytest.approx((100 - sf_max + tfs) / 2) and steps >= 1 and 0 <= tfs <= 100
    api.run("specs/ball_pushing.yaml", ["CRL"], runs=2, episodes=15, out=str(tmp_path / "p"), jobs=1, quiet=True)
    header, rows = _episodes_csv(tmp_path / "p" / "CRL")
    assert header == ["run", "episode", "scored goals", "steps"]
    assert {row[2] for row in rows} <= {0.0, 100.0}


def _errors(data: dict[str, Any], variant: str | None = None) -> list[str]:
    findings = check(build_spec(data, SourceMap("spec.yaml", {}, {}), variant))
    return [f"{f.rule}: {f.message}" for f in findings if f.severity == "error"]


def test_a_ca_temperature_unused_by_softmax_learners_is_refused() -> None:
    data = spec_data("ball_pushing.yaml")
    data["variants"]["DRL-CAdec"]["overrides"]["model"]["coordination"]["temperature"] = 2.0
    assert any("this temperature would be ignored" in e for e in _errors(data, "DRL-CAdec"))
    data["variants"]["DRL-CAdec"]["overrides"]["model"]["coordination"]["probability_of"] = "sampled"
    assert not _errors(data, "DRL-CAdec")


def test_success_rate_needs_a_success_test() -> None:
    data = spec_data("ball_pushing.yaml")
    data["problem"]["terminal"].pop("success")
    assert any(e.startswith("experiment-performance: success_rate counts") for e in _errors(data))
