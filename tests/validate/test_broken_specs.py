"""Deliberately broken specs and the exact messages users get for them."""

from __future__ import annotations

from pathlib import Path

import pytest

from drlspec.api import validate

EXPECTED = {
    "mountain_car_1d_drl.yaml": [
        "tests/broken/mountain_car_1d_drl.yaml:18:5: actions.dimensions: Proposition 1 fails: the "
        "action space has a single dimension ('force'), which cannot be split into parallel "
        "agents; a DRL model needs M ≥ 2 action dimensions that act in the same step. Use one "
        "centralized agent instead [prop1-parallel-actions]",
        "tests/broken/mountain_car_1d_drl.yaml:23:20: agents.east.controls: 'force' is controlled "
        "by west and east; each action dimension must be controlled by exactly one agent "
        "[prop1-one-agent-per-dimension]",
    ],
    "mountain_car_1d_exclusive.yaml": [
        "tests/broken/mountain_car_1d_exclusive.yaml:17:13: actions.parallel: Proposition 1 "
        "fails: the actions west, east are mutually exclusive (only one can act per step), so "
        "they cannot be learned by agents acting in parallel; declare dimensions that act "
        "together (as the 9-action 3DMC does) or use one centralized agent [prop1-parallel-actions]",
    ],
    "typos.yaml": [
        "tests/broken/typos.yaml:7:14: problem.terminal.sucess: unknown key 'sucess' (did you "
        "mean 'success'?) [schema]",
        "tests/broken/typos.yaml:10:14: state.y.range: range must be [low, high] with low < high "
        "(got [1.0, 0.0]) [schema]",
        "tests/broken/typos.yaml:19:16: actions.dimensions.uy.kind: unknown kind 'discreet' (did "
        "you mean 'discrete'?); expected one of: discrete, continuous [schema]",
        "tests/broken/typos.yaml:28:48: model.exploration.epsilon: must be a finite number (got nan) [schema]",
        "tests/broken/typos.yaml:29:13: model.learning.alpha: required key is missing [schema]",
        "tests/broken/typos.yaml:29:14: model.learning.alpah: unknown key 'alpah' (did you mean 'alpha'?) [schema]",
        "tests/broken/typos.yaml:31:13: experiment.episodes: input should be greater than 0 (got 0) [schema]",
    ],
    "meaning.yaml": [
        "tests/broken/meaning.yaml:25:5: goals.individual: warning: the individual goals can all "
        "hold while the common goal does not (e.g. x=1, y=0) [goals-imply-common]",
        "tests/broken/meaning.yaml:30:9: rewards.individual.vy: name 'gaol' is not a declared "
        "variable, action or parameter (did you mean 'goal'?) [names-undeclared]",
        "tests/broken/meaning.yaml:30:9: rewards.individual.vy: warning: vy's reward uses 'y', "
        "which vy controls but does not observe [observability-reward]",
        "tests/broken/meaning.yaml:32:63: agents.vx.model.learning.lambda: must be in [0, 1) (got "
        "1.5) [learning-ranges]",
        "tests/broken/meaning.yaml:33:31: agents.vy.state: warning: vy's reward and goal depend "
        "on y (through the dynamics), which its state [x] does not include; the agent sees an "
        "ambiguous, non-Markov state (as DRL-ObsL does in the thesis) "
        "[prop2-full-decentralization]",
        "tests/broken/meaning.yaml:38:21: model.learning.alpha: must be in (0, 1] (got 1.5) [learning-ranges]",
    ],
    "hostile_expressions.yaml": [
        "tests/broken/hostile_expressions.yaml:11:10: dynamics.update[0].x: invalid expression "
        "'x.__class__': attribute access is not allowed ('.__class__') [expression]",
        "tests/broken/hostile_expressions.yaml:16:17: goals.common: invalid expression "
        "\"__import__('os').system('touch /tmp/drlspec-pwned')\": '__import__' is not allowed: "
        "names starting with '__' are reserved [expression]",
        "tests/broken/hostile_expressions.yaml:18:11: rewards.global: invalid expression "
        "\"open('/etc/passwd')\": unknown function 'open' [expression]",
        "tests/broken/hostile_expressions.yaml:20:8: rewards.individual.a: invalid expression "
        "'[c for c in ().__class__.__bases__]': list comprehensions are not allowed [expression]",
        "tests/broken/hostile_expressions.yaml:21:8: rewards.individual.b: invalid expression "
        "'lambda: 1': 'lambda' is not allowed [expression]",
    ],
}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_exact_messages(name: str) -> None:
    findings = validate(f"tests/broken/{name}")
    shown = [f.format() for f in findings if f.severity != "info"]
    assert shown == EXPECTED[name]


def test_hostile_spec_runs_nothing(tmp_path: Path) -> None:
    marker = Path("/tmp/drlspec-pwned")
    marker.unlink(missing_ok=True)
    validate("tests/broken/hostile_expressions.yaml")
    assert not marker.exists()
