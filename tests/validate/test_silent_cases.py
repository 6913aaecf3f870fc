"""Issue 6 §1: cases that used to be silently ignored or wrong, each now honoured or refused.

The broken specs pin the exact located messages; the inline cases show the honoured meaning
in the generated code (q_init, SARSA vs SARSA(λ), the lenient softmax form, the index name).
"""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from drlspec.api import validate
from drlspec.codegen.render import build_package
from drlspec.errors import SpecError
from drlspec.spec.build import SourceMap, build_spec, load_spec
from drlspec.validate import check

ROOT = Path(__file__).resolve().parents[2]

EXPECTED = {
    "episode_limit.yaml": [
        "tests/broken/episode_limit.yaml:3:1: problem: no episode limit: set max_steps (or max_time, "
        "divided by time_step); without one every episode would run for 0 steps [problem-episode-limit]",
    ],
    "undeclared_rewards.yaml": [
        "tests/broken/undeclared_rewards.yaml:27:44: agents.vy.reward: vy learns from reward "
        "'individual', but rewards.individual.vy is not declared [agents-reward-declared]",
        "tests/broken/undeclared_rewards.yaml:27:62: agents.vy.goal: vy learns from goal 'individual', "
        "but goals.individual.vy is not declared [agents-reward-declared]",
        "tests/broken/undeclared_rewards.yaml:35:42: experiment.performance.aggregate: aggregate: global "
        "scores the return of rewards.global, which the runtime records as the return of the first agent "
        "(vx), but vx learns from rewards.individual.vx: use mean_over_agents [experiment-performance]",
    ],
    "one_agent_schemes.yaml": [
        "tests/broken/one_agent_schemes.yaml:30:12: variants.DRL-Ind.scheme: in variant 'DRL-Ind': "
        "Proposition 1: a decentralized scheme needs M ≥ 2 agents acting on parallel action dimensions, "
        "but this variant has one agent over 1 dimension(s) (u): declare scheme: centralized (the default"
        " scheme is decentralized) [prop1-decentralized-scheme]",
        "tests/broken/one_agent_schemes.yaml:32:13: variants.DRL-Lenient.scheme: in variant "
        "'DRL-Lenient': Proposition 1: a decentralized scheme needs M ≥ 2 agents acting on parallel "
        "action dimensions, but this variant has one agent over 1 dimension(s) (u): declare scheme: "
        "centralized (the default scheme is decentralized) [prop1-decentralized-scheme]",
        "tests/broken/one_agent_schemes.yaml:35:5: variants.DRL-CAdec.scheme: in variant 'DRL-CAdec': "
        "Proposition 1: a decentralized scheme needs M ≥ 2 agents acting on parallel action dimensions, "
        "but this variant has one agent over 1 dimension(s) (u): declare scheme: centralized (the default"
        " scheme is decentralized) [prop1-decentralized-scheme]",
    ],
    "world_meaning.yaml": [
        "tests/broken/world_meaning.yaml:7:12: problem.reset.angle: initial value 4 is outside the "
        "declared range [-3.14159, 3.14159] of 'angle' [reset-in-range]",
        "tests/broken/world_meaning.yaml:8:12: problem.reset.speed: uniform(-2, 2) can draw values "
        "outside the declared range [-1, 1] of 'speed' [reset-in-range]",
        "tests/broken/world_meaning.yaml:16:17: derived.noise.expr: uniform is a random draw, and a "
        "derived quantity is recomputed after every step, so it would be redrawn each step: draw it once "
        "per episode in problem.reset (into a state variable) instead [derived-deterministic]",
        "tests/broken/world_meaning.yaml:31:22: agents.braker.controls: warning: braker's actions (brake)"
        " cannot influence anything its reward or goal depends on (angle); it cannot learn to help "
        "[prop2-agent-influence]",
    ],
    "model_meaning.yaml": [
        "tests/broken/model_meaning.yaml:23:46: agents.vx.model.coordination: 'coordination' is run-level"
        " (the run has one coordination scheme, with one set of parameters, shared by every learner); "
        "vx's override differs from the other agents' value (kappa 5.0 here, 2.0 for the others): set it "
        "in the shared model, not per agent [model-run-level]",
        "tests/broken/model_meaning.yaml:23:77: agents.vx.model.learning.lambda: algorithm 'sarsa' is "
        "one-step SARSA without eligibility traces, so λ = 0.9 would be ignored: set lambda: 0 or use "
        "algorithm: sarsa_lambda [learning-algorithm]",
        "tests/broken/model_meaning.yaml:24:76: agents.vy.model.learning.traces: algorithm 'sarsa_lambda'"
        " learns with eligibility traces; traces: none is one-step SARSA: write algorithm: sarsa, or "
        "accumulating/replacing traces [learning-algorithm]",
        "tests/broken/model_meaning.yaml:29:34: model.learning.traces: algorithm 'sarsa' keeps no traces,"
        " so traces: replacing would be ignored: write traces: none or use algorithm: sarsa_lambda "
        "[learning-algorithm]",
    ],
    "quiet_messages.yaml": [
        "tests/broken/quiet_messages.yaml:13:3: dynamics.update: 'update' is not allowed with kind "
        "'simulator' (it belongs to kind 'equations'); allowed here: kind, name, parameters, world [schema]",
        "tests/broken/quiet_messages.yaml:18:9: actions.dimensions.uy: missing 'kind' (one of: discrete, "
        "continuous) [schema]",
        "tests/broken/quiet_messages.yaml:20:19: rewards.global: invalid expression 'max(x': syntax "
        "error: '(' was never closed (inside a YAML flow mapping {...} or list [...], a comma ends the "
        'value: quote the expression, e.g. "max(x, 1)") [expression]',
        "tests/broken/quiet_messages.yaml:20:26: rewards.y): unknown key 'y)'; allowed here: global, "
        "individual [schema]",
        "tests/broken/quiet_messages.yaml:26:13: model.features.cells: required key is missing [schema]",
        "tests/broken/quiet_messages.yaml:26:29: model.features.cores: 'cores' is not allowed with kind "
        "'tabular' (it belongs to kind 'rbf'); allowed here: kind, cells [schema]",
    ],
}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_exact_messages(name: str) -> None:
    shown = [f.format() for f in validate(f"tests/broken/{name}") if f.severity != "info"]
    assert shown == EXPECTED[name]


def spec_data(name: str) -> dict:
    return yaml.safe_load((ROOT / "specs" / name).read_text(encoding="utf-8"))


def generated(data: dict, variant: str | None = None) -> str:
    """Every generated file of one scheme (all schemes when ``variant`` is None), whitespace-collapsed."""
    base = build_spec(data, SourceMap("spec.yaml", {}, {}))
    package = build_package(base, variant) if variant else build_package(base)
    text = "\n".join(package.files[name] for name in sorted(package.files))
    return " ".join(text.replace("(", "( ").split()).replace("( ", "(")


def findings(data: dict, variant: str | None = None) -> list[str]:
    return [f"{f.rule}: {f.message}" for f in check(build_spec(data, SourceMap("spec.yaml", {}, {}), variant))]


def test_q_init_reaches_every_learner() -> None:
    data = spec_data("mountain_car_3d.yaml")
    data["model"]["learning"]["q_init"] = 5.0
    code = generated(data, "DRL-ObsF-Ind")
    assert code.count("q_init=5.0,") == 2
    assert "q_init=0.0" in generated(spec_data("mountain_car_3d.yaml"), "DRL-ObsF-Ind")


def test_sarsa_is_one_step_and_sarsa_lambda_keeps_traces() -> None:
    data = spec_data("scara_rtg.yaml")
    code = generated(data, "DRL-Ind")
    assert code.count('trace="none"') == 4 and code.count("lam=0.0,") == 4
    data["model"]["learning"]["lambda"] = 0.5
    assert any("algorithm 'sarsa' is one-step SARSA" in m for m in findings(data))
    data["model"]["learning"]["trace_update"] = "results_era_double"
    assert any("trace_update: results_era_double would be ignored" in m for m in findings(data))
    data["model"]["algorithm"] = "sarsa_lambda"
    data["model"]["learning"]["traces"] = "accumulating"
    code = generated(data, "DRL-Ind")
    assert code.count('trace="accumulating"') == 4 and code.count("lam=0.5,") == 4


def test_lenient_softmax_honours_the_spec_offset_and_form() -> None:
    data = spec_data("ball_pushing.yaml")
    code = generated(data, "DRL-Lenient-b0.7")
    assert 'form="lenient_rbf", offset=0.01' in code
    exploration = data["variants"]["DRL-Lenient-b0.7"]["overrides"]["model"]["exploration"]
    exploration["offset"] = 0.5
    assert 'form="lenient_rbf", offset=0.5' in generated(data, "DRL-Lenient-b0.7")
    exploration["form"] = "plain"
    code = generated(data, "DRL-Lenient-b0.7")
    assert 'form="lenient_rbf"' not in code
    assert 'form="plain", offset=0.5' in code


def test_lenient_form_needs_lenient_coordination() -> None:
    data = spec_data("ball_pushing.yaml")
    data["model"]["exploration"]["form"] = "lenient"
    assert any("form: lenient takes the softmax temperatures from leniency" in m for m in findings(data, "DRL-Ind"))


def test_run_level_coordination_may_be_repeated_per_agent_when_equal() -> None:
    data = spec_data("mountain_car_3d.yaml")
    del data["variants"]
    shared = {"kind": "lenient", "kappa": 3.0, "beta": 0.75}
    data["model"]["coordination"] = dict(shared)
    data["agents"]["agent_x"]["model"] = {"coordination": dict(shared), "learning": {"alpha": 0.3}}
    assert not any(m.startswith("model-run-level") for m in findings(data))
    assert "alpha=0.3," in generated(data)
    data["agents"]["agent_x"]["model"]["coordination"]["beta"] = 0.5
    (message,) = [m for m in findings(data) if m.startswith("model-run-level")]
    assert "beta 0.5 here, 0.75 for the others" in message


def test_single_agent_coordination_is_not_called_ineffective() -> None:
    data = spec_data("mountain_car_3d.yaml")
    data["model"]["coordination"] = {"kind": "cadec"}
    texts = findings(data, "CRL-9a")
    assert not any("has no effect" in m for m in texts)
    assert any("still scales its learning rate" in m for m in texts)


def test_time_limit_and_step_limit_must_agree() -> None:
    data = spec_data("scara_rtg.yaml")
    data["problem"]["max_time"] = 300
    assert any("but max_steps is 400" in m for m in findings(data))
    data["problem"]["max_time"] = 400
    assert not any(m.startswith("problem-episode-limit") for m in findings(data))


def test_ranges_accept_constant_expressions() -> None:
    data = spec_data("scara_rtg.yaml")
    data["state"]["t1"]["range"] = ["-pi", "pi"]
    loaded = build_spec(data, SourceMap("spec.yaml", {}, {}))
    assert loaded.spec.state["t1"].range == pytest.approx((-3.141592653589793, 3.141592653589793))
    assert generated(data, "DRL-Ind") == generated(spec_data("scara_rtg.yaml"), "DRL-Ind")


def test_ranges_are_documented_as_not_clipping() -> None:
    from drlspec.spec.problem import Variable
    from drlspec.teach import texts

    assert "not a clipping bound" in (Variable.__doc__ or "")
    assert "clips to it" not in texts.PROBLEM and "not a clipping bound" in texts.PROBLEM
    data = spec_data("mountain_car_3d.yaml")
    written = sum(str(step).count("clip(") for step in data["dynamics"]["update"])
    env = build_package(build_spec(data, SourceMap("spec.yaml", {}, {}))).files["env.py"]
    assert env.count("clip(") == written  # only where the dynamics clip, not to the declared ranges


def test_performance_name_follows_kind() -> None:
    data = spec_data("scara_rtg.yaml")
    code = generated(data, "DRL-Ind")
    assert '"name": "steps"' in code and '"name": "return"' not in code
    data["experiment"]["performance"]["name"] = "steps to goal"
    assert '"name": "steps to goal"' in generated(data, "DRL-Ind")


def test_unsupported_index_is_refused_before_training() -> None:
    assert "UNSUPPORTED: list[str] = []" in generated(spec_data("ball_pushing.yaml"), "DRL-Ind")
    data = spec_data("ball_pushing.yaml")
    data["experiment"]["performance"] = {"kind": "simulator", "name": "fitness"}  # pushing computes none
    with pytest.raises(SpecError, match="'fitness' is not one of them"):
        generated(data, "DRL-Ind")


def test_explain_exits_1_on_an_invalid_spec() -> None:
    from drlspec_cli.app import app

    result = CliRunner().invoke(app, ["explain", "tests/broken/episode_limit.yaml"])
    assert result.exit_code == 1
    assert "problem: no episode limit" in result.output and "## Stage" not in result.output
    assert CliRunner().invoke(app, ["explain", "specs/scara_rtg.yaml"]).exit_code == 0


def test_variant_findings_keep_their_locations() -> None:
    loaded = load_spec("tests/broken/one_agent_schemes.yaml", "DRL-Lenient")
    (finding,) = [f for f in check(loaded) if f.rule == "prop1-decentralized-scheme"]
    assert finding.line == 32


def test_copying_specs_does_not_mutate_them() -> None:
    data = spec_data("mountain_car_3d.yaml")
    before = copy.deepcopy(data)
    generated(data, "DRL-ObsF-Lenient")
    assert data == before


def test_q_init_changes_what_is_learned(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """End to end: the same seed with another q_init gives other episodes (3DMC, 1 run × 2)."""
    from drlspec import api

    monkeypatch.setenv("DRLSPEC_CACHE", str(tmp_path / "cache"))
    text = (ROOT / "specs" / "mountain_car_3d.yaml").read_text(encoding="utf-8")
    curves = []
    for q_init in ("0", "-50"):
        spec = tmp_path / f"mc_{q_init}.yaml"
        spec.write_text(text.replace("    lambda: 0.95\n", f"    lambda: 0.95\n    q_init: {q_init}\n", 1))
        api.run(str(spec), ["DRL-ObsF-Ind"], runs=1, episodes=2, jobs=1, out=str(tmp_path / q_init), quiet=True)
        curves.append((tmp_path / q_init / "DRL-ObsF-Ind" / "episodes.csv").read_text(encoding="utf-8"))
    assert curves[0] != curves[1]


def test_settings_that_would_apply_to_nothing_are_refused() -> None:
    data = spec_data("mountain_car_3d.yaml")
    data["variants"]["DRL-ObsF-Ind"]["joint_actions"] = "five_actions"
    assert any("joint_actions picks the action set" in m for m in findings(data, "DRL-ObsF-Ind"))
    data = spec_data("mountain_car_3d.yaml")
    axis = {"centres": [-1.2, 0.0, 0.6], "widths": 0.3}
    data["model"]["features"]["cores"] = {name: dict(axis) for name in ("x", "x_dot", "y", "y_dot")}
    assert any("this width applies to none of them" in m for m in findings(data))
    del data["model"]["features"]["width"]
    assert not any("this width applies" in m for m in findings(data))
