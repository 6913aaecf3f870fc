"""``drlspec evaluate --world``: a policy trained on the kinematic world, tested on pymunk (issue 7)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from drlspec_cli.app import app
from typer.testing import CliRunner

from drlspec import api
from drlspec.experiments.evaluate import scheme_world, world_scheme
from drlspec.experiments.policies import import_trained_scheme, load_policy, policy_file

SPECS = Path(__file__).resolve().parents[2] / "specs"


@pytest.fixture(scope="module")
def trained(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Tiny kinematic results of one pushing and one dribbling scheme."""
    out = tmp_path_factory.mktemp("results")
    api.run(
        str(SPECS / "ball_pushing.yaml"),
        ["DRL-Ind"],
        runs=1,
        episodes=20,
        seed=1,
        jobs=1,
        out=str(out / "p"),
        quiet=True,
    )
    api.run(
        str(SPECS / "dribbling.yaml"), ["DRL-Ind"], runs=1, episodes=3, seed=1, jobs=1, out=str(out / "d"), quiet=True
    )
    return out


@pytest.mark.parametrize("folder", ["p", "d"])
def test_a_kinematic_policy_is_tested_on_pymunk_and_stored_beside_the_kinematic_test(
    trained: Path, folder: str
) -> None:
    results = trained / folder
    kinematic = api.evaluate(str(results), "DRL-Ind", episodes=12, seed=2)
    pymunk = api.evaluate(str(results), "DRL-Ind", episodes=12, seed=2, world="pymunk")
    again = api.evaluate(str(results), "DRL-Ind", episodes=12, seed=2, world="pymunk")
    assert (kinematic.world, pymunk.world) == ("kinematic", "pymunk") and pymunk == again
    assert (kinematic.run, kinematic.learning_index, kinematic.index) == (
        pymunk.run,
        pymunk.learning_index,
        pymunk.index,
    )
    stored = json.loads((results / "DRL-Ind" / "evaluation_pymunk.json").read_text(encoding="utf-8"))
    assert stored["world"] == "pymunk" and stored["value"] == pymunk.value
    assert json.loads((results / "DRL-Ind" / "evaluation.json").read_text(encoding="utf-8"))["world"] == "kinematic"
    assert api.evaluate(str(results), "DRL-Ind", episodes=12, seed=2, world="kinematic") == kinematic


def test_the_tested_world_is_the_spec_generated_for_pymunk_with_the_trained_variant(trained: Path) -> None:
    file = sorted((trained / "p" / "DRL-Ind" / "runs").glob("run_001.npz"))[0]
    policy = load_policy(policy_file(file))
    scheme = import_trained_scheme(policy)
    other = world_scheme(scheme, policy.label, policy.code, "pymunk")
    assert scheme_world(scheme) == "kinematic" and scheme_world(other) == "pymunk"
    assert other.LABEL == scheme.LABEL and other.N_STATE == scheme.N_STATE
    assert world_scheme(scheme, policy.label, policy.code, "kinematic") is scheme


def test_the_cli_takes_world_and_refuses_an_unknown_one_or_a_changed_spec(trained: Path, tmp_path: Path) -> None:
    runner = CliRunner()
    results = str(trained / "p")
    done = runner.invoke(app, ["evaluate", results, "--variant", "DRL-Ind", "--episodes", "11", "--world", "pymunk"])
    assert done.exit_code == 0 and "pymunk world" in done.output
    unknown = runner.invoke(app, ["evaluate", results, "--variant", "DRL-Ind", "--world", "bullet"])
    assert unknown.exit_code == 1 and "unknown world 'bullet'" in unknown.output
    changed = tmp_path / "ball_pushing.yaml"
    changed.write_text(
        (SPECS / "ball_pushing.yaml").read_text(encoding="utf-8").replace("gamma: 0.99", "gamma: 0.98", 1)
    )
    stale = runner.invoke(
        app, ["evaluate", results, "--variant", "DRL-Ind", "--world", "pymunk", "--spec", str(changed)]
    )
    assert stale.exit_code == 1 and "no longer generates the code" in stale.output
    assert "Traceback" not in unknown.output + stale.output
