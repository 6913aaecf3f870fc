"""The real case of ``tune-source --method rollouts`` (slow: about a minute): dribbling's DRL+CoSh source,
default NLP, judged by the true fitness of the source alone over 200 episodes."""

from __future__ import annotations

from pathlib import Path

import pytest

from drlspec.experiments.source_tune import TuneRequest, tune_spec_source

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_the_rollout_nlp_improves_the_dribbling_source_alone(tmp_path: Path):
    result = tune_spec_source(
        str(ROOT / "specs" / "dribbling.yaml"), "DRL+CoSh", request=TuneRequest(episodes=200, out=str(tmp_path))
    )
    assert result.method == "rollouts" and result.improved()
    assert float(result.nlp["surrogate_after"]) < float(result.nlp["surrogate_before"])
    assert result.after.value < result.before.value - 10.0, (result.before.value, result.after.value)
