"""From YAML to a checked spec: variants, derived CRL counterparts and per-agent models."""

from __future__ import annotations

import pytest

from drlspec.errors import SpecError, UsageError
from drlspec.spec.build import load_spec, load_spec_text
from drlspec.spec.variants import CENTRAL_AGENT

MC3D = "specs/mountain_car_3d.yaml"


def read(path: str) -> str:
    with open(path, encoding="utf-8") as handle:
        return handle.read()


def test_base_spec_has_two_agents_with_shared_model() -> None:
    loaded = load_spec(MC3D)
    assert list(loaded.spec.agents) == ["agent_x", "agent_y"]
    assert loaded.models["agent_x"].learning.alpha == 0.2
    assert loaded.models["agent_x"].learning.lambda_ == 0.95


def test_variant_overrides_state_and_parameters() -> None:
    loaded = load_spec(MC3D, "DRL-ObsL-Lenient")
    assert loaded.spec.agents["agent_x"].state == ["x", "x_dot"]
    model = loaded.models["agent_y"]
    assert (model.learning.alpha, model.exploration.epsilon) == (0.10, 0.04)
    assert model.coordination.kind == "lenient"


def test_centralized_variant_is_derived() -> None:
    crl5 = load_spec(MC3D, "CRL-5a").spec
    agent = crl5.agents[CENTRAL_AGENT]
    assert list(crl5.agents) == [CENTRAL_AGENT]
    assert (agent.controls, agent.actions, agent.reward) == (["fx", "fy"], "five_actions", "global")
    assert crl5.rewards.individual == {}


def test_unknown_variant_is_a_usage_error() -> None:
    with pytest.raises(UsageError, match="did you mean 'CRL-9a'"):
        load_spec(MC3D, "crl-9a")


def test_variant_error_points_into_the_variant() -> None:
    obsf_ind = "model: {learning: {alpha: 0.2, lambda: 0.95}, exploration: {epsilon: 0.06}}\n  DRL-ObsF-CAdec"
    text = read(MC3D).replace(obsf_ind, obsf_ind.replace("lambda", "lamda"))
    with pytest.raises(SpecError) as caught:
        load_spec_text(text, "mc.yaml", "DRL-ObsF-Ind")
    (finding,) = caught.value.findings
    assert finding.path == "model.learning.lamda"
    assert finding.message == "unknown key 'lamda' (did you mean 'lambda'?)"
    lines = text.splitlines()
    line = next(i for i, line in enumerate(lines) if "lamda" in line)
    assert (finding.line, finding.column) == (line + 1, lines[line].index("lamda") + 1)


def test_per_agent_override_error_blames_the_agent() -> None:
    text = read(MC3D).replace(
        "agent_y: {controls: [fy], state: joint, reward: individual, goal: individual}",
        "agent_y: {controls: [fy], model: {exploration: {epsilon: -0.1, decay: {kind: weekly}}}}",
    )
    with pytest.raises(SpecError) as caught:
        load_spec_text(text, "mc.yaml")
    paths = [f.path for f in caught.value.findings]
    assert paths == ["agents.agent_y.model.exploration.decay.kind"]
