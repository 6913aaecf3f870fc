"""Saved policies: stored beside every run, reloaded into the same greedy agent, tested and watched."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from drlspec_cli.app import app
from PIL import Image
from typer.testing import CliRunner

from drlspec import api
from drlspec.experiments.evaluate import choose_run, evaluation_world
from drlspec.experiments.policies import (
    GreedyAgent,
    PolicyError,
    import_trained_scheme,
    load_policy,
    policy_file,
    save_policy,
)
from drlspec.runtime import run_one, run_seed
from drlspec.runtime.encoding import FeatureEncoder

SPECS = Path(__file__).resolve().parents[2] / "specs"
PUSHING = str(SPECS / "ball_pushing.yaml")
EPISODES = 30


@pytest.fixture(scope="module")
def pushing(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Tiny ball-pushing results: DRL-Ind (compiled kernel, 2 runs) and DRL-Hybrid (fuzzy + SARSA, 1 run)."""
    out = tmp_path_factory.mktemp("results") / "ball_pushing"
    api.run(PUSHING, ["DRL-Ind"], runs=2, episodes=EPISODES, seed=7, jobs=1, out=str(out), quiet=True)
    api.run(PUSHING, ["DRL-Hybrid"], runs=1, episodes=3, seed=7, jobs=1, out=str(out), quiet=True)
    return out


def _greedy_by_hand(weights: tuple[np.ndarray, ...], scheme, s: np.ndarray) -> list[int]:
    """argmax_a Σφ w[·, a] / Σφ computed directly from the weights (first index on ties)."""
    chosen = []
    for values, config in zip(weights, scheme.RUN.learners, strict=True):
        active = FeatureEncoder(config.features, config.state_idx, scheme.RUN.rbf_cutoff).encode(s)
        rows = active.idx[0, : active.n]
        q = active.phi[0, : active.n] @ values[rows] / active.total
        chosen.append(int(np.argmax(q)))
    return chosen


def test_every_run_stores_its_policy(pushing: Path) -> None:
    for label, runs in (("DRL-Ind", 2), ("DRL-Hybrid", 1)):
        for k in range(1, runs + 1):
            policy = load_policy(pushing / label / "runs" / f"run_{k:03d}.policy.npz")
            assert policy.label == label
            assert all(np.any(values != 0.0) for values in policy.values), "the learned values were stored"
    hybrid = load_policy(pushing / "DRL-Hybrid" / "runs" / "run_001.policy.npz")
    assert hybrid.kinds == ("FuzzyQConfig", "LearnerConfig")


def test_reloaded_policy_reproduces_the_learned_greedy_actions(pushing: Path) -> None:
    policy = load_policy(pushing / "DRL-Ind" / "runs" / "run_002.policy.npz")
    scheme = import_trained_scheme(policy)
    retrained = run_one(scheme, scheme.RUN, EPISODES, run_seed(7, "DRL-Ind", 1))
    assert retrained.weights is not None
    for stored, learned in zip(policy.values, retrained.weights, strict=True):
        np.testing.assert_array_equal(stored, learned)
    agent = GreedyAgent(scheme, policy)
    world, _ = evaluation_world(scheme)
    rng = np.random.default_rng(np.random.SeedSequence(1))
    s = np.zeros(int(scheme.N_STATE))
    picked = []
    for _ in range(40):
        world.reset(s, rng)
        chosen, _ = agent.actions(s, rng)
        assert chosen == _greedy_by_hand(retrained.weights, scheme, s)
        picked.append(tuple(chosen))
    assert len(set(picked)) > 1, "the states tried should not all have the same greedy action"


def test_a_policy_of_other_code_is_refused(pushing: Path, tmp_path: Path) -> None:
    source = pushing / "DRL-Ind" / "runs" / "run_001.policy.npz"
    with np.load(source, allow_pickle=False) as data:
        arrays = {name: data[name] for name in data.files}
    arrays["code"] = np.str_("0" * 16)
    save_policy(tmp_path / "stale.policy.npz", arrays)
    with pytest.raises(PolicyError, match="stale"):
        import_trained_scheme(load_policy(tmp_path / "stale.policy.npz"))


def test_render_refuses_a_policy_the_changed_spec_did_not_learn(pushing: Path, tmp_path: Path) -> None:
    text = Path(PUSHING).read_text(encoding="utf-8")
    drl_ind = (
        '    reference: {table: "5.5", value: 75.28}\n    overrides:\n      model:\n        learning: {alpha: 0.3,'
    )
    assert text.count(drl_ind) == 1
    changed = tmp_path / "ball_pushing.yaml"
    changed.write_text(text.replace(drl_ind, drl_ind.replace("0.3,", "0.25,")), encoding="utf-8")
    gif = tmp_path / "episode.gif"
    result = CliRunner().invoke(app, ["render", str(changed), str(pushing), "--variant", "DRL-Ind", "-o", str(gif)])
    assert result.exit_code == 1
    assert "stale" in result.output and "Traceback" not in result.output
    assert not gif.exists()


def test_evaluate_is_deterministic_for_a_seed_and_stored(pushing: Path) -> None:
    first = api.evaluate(str(pushing), "DRL-Ind", episodes=20, seed=3)
    again = api.evaluate(str(pushing), "DRL-Ind", episodes=20, seed=3)
    assert first == again
    assert first.test_start and first.first_counted == 10 and first.episodes == 20
    stored = json.loads((pushing / "DRL-Ind" / "evaluation.json").read_text(encoding="utf-8"))
    assert stored["value"] == first.value and stored["run"] == first.run
    other = api.evaluate(str(pushing), "DRL-Ind", episodes=20, seed=4)
    assert other.mean_steps != first.mean_steps, "another seed draws other test starts"


def test_evaluate_picks_the_best_run_by_its_learning_phase_index(pushing: Path) -> None:
    folder = pushing / "DRL-Ind"
    scores = [choose_run(folder, k)[3] for k in (1, 2)]
    best, _, _, score = choose_run(folder, None)
    assert score == max(scores) and scores[best - 1] == score
    given = api.evaluate(str(pushing), "DRL-Ind", episodes=12, run=2, seed=0)
    assert given.run == 2 and given.chosen == "given"


def test_evaluate_runs_the_fuzzy_learner_greedily(pushing: Path) -> None:
    evaluation = api.evaluate(str(pushing), "DRL-Hybrid", episodes=12, seed=0)
    assert evaluation.label == "DRL-Hybrid" and 0.0 <= evaluation.value <= 100.0
    assert 0 < evaluation.mean_steps <= 500


def test_evaluate_on_3dmc_after_a_tiny_run(tmp_path: Path) -> None:
    out = tmp_path / "mc"
    api.run(str(SPECS / "mountain_car_3d.yaml"), ["DRL-ObsF-Ind"], runs=1, episodes=4, jobs=1, out=str(out), quiet=True)
    evaluation = api.evaluate(str(out), "DRL-ObsF-Ind", episodes=2, seed=0)
    assert not evaluation.test_start and evaluation.first_counted == 1 and evaluation.episodes == 2
    assert -5000.0 <= evaluation.value < 0.0 and evaluation.mean_steps >= 1


def test_render_writes_one_frame_per_state(pushing: Path, tmp_path: Path) -> None:
    gif, strip = tmp_path / "episode.gif", tmp_path / "strip.png"
    shown = api.render(PUSHING, str(pushing), "DRL-Ind", str(gif), frames=str(strip), seed=2)
    with Image.open(gif) as image:
        assert image.n_frames == shown.steps + 1 == shown.frames
        image.seek(0)
        first = np.asarray(image.convert("RGB"))
        image.seek(image.n_frames - 1)
        last = np.asarray(image.convert("RGB"))
    assert first.shape == last.shape and not np.array_equal(first, last)
    with Image.open(strip) as image:
        assert image.format == "PNG" and image.width > image.height


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        (["evaluate", "{missing}", "--variant", "DRL-Ind"], "no such results folder"),
        (["evaluate", "{results}", "--variant", "DRL-Nope"], "unknown variant 'DRL-Nope'"),
        (["evaluate", "{results}", "--variant", "DRL-Ind", "--run", "9"], "no finished run 9"),
        (["render", PUSHING, "{results}", "--variant", "DRL-Nope"], "unknown variant 'DRL-Nope'"),
    ],
)
def test_cli_errors_are_one_clean_line(pushing: Path, tmp_path: Path, arguments: list[str], message: str) -> None:
    filled = [a.format(missing=tmp_path / "none", results=pushing) for a in arguments]
    result = CliRunner().invoke(app, filled)
    assert result.exit_code == 1, result.output
    assert message in result.output and "Traceback" not in result.output


def test_a_run_without_its_policy_is_reported(pushing: Path, tmp_path: Path) -> None:
    with pytest.raises(PolicyError, match="no stored policy"):
        load_policy(policy_file(tmp_path / "run_001.npz"))
