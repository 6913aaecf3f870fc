"""Tests for `drlspec teach`: the scripted walk-through, its checks and what it writes."""

from __future__ import annotations

import io
from pathlib import Path

import pytest
import yaml

from drlspec.api import has_errors, validate
from drlspec.teach.session import MAX_ATTEMPTS
from drlspec.teach.walkthrough import EXAMPLES, load_example, teach

ROOT = Path(__file__).resolve().parents[2]
REFERENCE = ROOT / "specs" / "mountain_car_3d.yaml"


def example_answers() -> list[str]:
    return load_example("mountain-car-3d")[0]


def run(answers: list[str], path: Path | None = None) -> tuple[int, str]:
    out = io.StringIO()
    code = teach(io.StringIO("".join(f"{a}\n" for a in answers)), out, output_path=None if path is None else str(path))
    return code, out.getvalue()


def before(answers: list[str], target: str, *inserted: str, occurrence: int = 1) -> list[str]:
    """``answers`` with ``inserted`` placed before the ``occurrence``-th ``target``."""
    seen = 0
    for index, answer in enumerate(answers):
        if answer == target:
            seen += 1
            if seen == occurrence:
                return [*answers[:index], *inserted, *answers[index:]]
    raise AssertionError(f"{target!r} is not among the scripted answers")


def replaced(answers: list[str], target: str, *new: str) -> list[str]:
    index = answers.index(target)
    return [*answers[:index], *new, *answers[index + 1 :]]


def written(path: Path) -> dict:
    return yaml.safe_load(path.read_text(encoding="utf-8"))


# --- the worked example ----------------------------------------------------------------


def test_example_replay_writes_a_valid_spec_matching_the_thesis(tmp_path: Path) -> None:
    target = tmp_path / "mc3d.yaml"
    out = io.StringIO()
    assert teach(io.StringIO(""), out, example="mountain-car-3d", output_path=str(target)) == 0
    findings = validate(str(target))
    assert not has_errors(findings)
    spec, reference = written(target), written(REFERENCE)
    assert spec["state"].keys() == reference["state"].keys()
    for name, var in reference["state"].items():
        assert spec["state"][name]["range"] == var["range"]
    assert spec["parameters"] == reference["parameters"]
    assert spec["dynamics"] == reference["dynamics"]
    assert spec["goals"] == reference["goals"]
    assert spec["rewards"] == reference["rewards"]
    assert spec["agents"] == reference["agents"]
    assert spec["model"]["features"]["cores"] == reference["model"]["features"]["cores"]
    assert spec["model"]["exploration"]["decay"] == {"kind": "multiplicative", "rate": 0.99}
    text = out.getvalue()
    assert "## Stage 4.1 — " in text and "## Stage 4.5 — " in text
    assert "Proposition 1 holds: M = 2" in text
    assert "agent_x: [x, x_dot]; agent_y: [y, y_dot]" in text  # inferred subsets, from findings
    assert "Proposition 2: not fully decentralized" in text
    assert "> Worked example:" in text
    assert "? Most steps per episode [1000]: 5000" in text  # echoed question and answer


def test_example_by_default_goes_to_the_problem_name_and_never_overwrites(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    first, second = tmp_path / "mountain_car_3d.yaml", tmp_path / "mountain_car_3d_2.yaml"
    assert teach(io.StringIO(""), io.StringIO(), example="mountain-car-3d") == 0
    assert first.exists()
    first.write_text("# mine\n", encoding="utf-8")
    out = io.StringIO()
    assert teach(io.StringIO(""), out, example="mountain-car-3d") == 0
    assert first.read_text(encoding="utf-8") == "# mine\n"
    assert second.exists() and "Wrote mountain_car_3d_2.yaml" in out.getvalue()


def test_explicit_output_path_is_replaced(tmp_path: Path) -> None:
    target = tmp_path / "spec.yaml"
    target.write_text("old\n", encoding="utf-8")
    assert teach(io.StringIO(""), io.StringIO(), example="mountain-car-3d", output_path=str(target)) == 0
    assert written(target)["problem"]["name"] == "mountain_car_3d"


def test_scripted_answers_from_a_stream_give_the_same_spec(tmp_path: Path) -> None:
    code, _ = run(example_answers(), tmp_path / "a.yaml")
    assert code == 0
    teach(io.StringIO(""), io.StringIO(), example="mountain-car-3d", output_path=str(tmp_path / "b.yaml"))
    assert written(tmp_path / "a.yaml") == written(tmp_path / "b.yaml")


def test_unknown_example_lists_the_known_ones() -> None:
    out = io.StringIO()
    assert teach(io.StringIO(""), out, example="cart-pole") == 2
    assert "unknown example 'cart-pole'" in out.getvalue()
    assert all(name in out.getvalue() for name in EXAMPLES)


# --- answers are checked at once and asked again ----------------------------------------


@pytest.mark.parametrize(
    ("target", "bad", "message"),
    [
        ("mountain_car_3d", "2fast", "'2fast' is not a valid name"),
        ("mountain_car_3d", "lambda", "Python keyword"),
        ("3D mountain car", "bell\x07", "printable characters only"),
        ("x_dot -0.07 0.07 # velocity along x", "x 0 1", "'x' is already declared"),
        ("x_dot -0.07 0.07 # velocity along x", "v 1 0", "low < high"),
        ("goal_position = 0.5", "g = fast", "'fast' is not a number"),
        ("x = x + x_dot", "x = x + speed", "name 'speed' is not a declared variable"),
        (
            "x >= goal_position and y >= goal_position",
            "x >= goal_positon",
            "name 'goal_positon' is not a declared variable, action or parameter (did you mean 'goal_position'?)",
        ),
        ("x >= goal_position and y >= goal_position", "__import__('os')", "'__import__' is not allowed"),
        ("x >= goal_position and y >= goal_position", "x + y", "must be a condition"),
        ("x >= goal_position and y >= goal_position", "x >=", "syntax error"),
        ("0.2", "1.5", "the α must be in (0, 1] (got 1.5)"),
        ("0.95", "1", "the λ must be in [0, 1)"),
        ("0.06", "0", "the ε must be in (0, 1]"),
        ("300", "many", "'many' is not a whole number"),
        ("x=9 x_dot=6 y=9 y_dot=6", "z=9", "'z' is not an observed variable"),
        ("x=9 x_dot=6 y=9 y_dot=6", "x=1", "between 2 and 1,000"),
        ("agent_y: fy", "agent_y: fx", "'fx' already has an agent (agent_x)"),
        ("agent_y: fy", "agent_z: fz", "'fz' is not an action dimension"),
    ],
)
def test_invalid_answer_is_rejected_and_asked_again(tmp_path: Path, target: str, bad: str, message: str) -> None:
    code, text = run(before(example_answers(), target, bad), tmp_path / "out.yaml")
    assert code == 0, text
    assert message in text
    assert "(try again; 4 attempt(s) left)" in text
    assert not has_errors(validate(str(tmp_path / "out.yaml")))


def test_every_dimension_needs_an_agent(tmp_path: Path) -> None:
    answers = before(example_answers(), "agent_y: fy", "", occurrence=1)
    code, text = run(answers, tmp_path / "out.yaml")
    assert code == 0 and "no agent controls fy yet" in text


def test_an_expression_error_points_at_the_offending_text(tmp_path: Path) -> None:
    answers = before(example_answers(), "x >= goal_position", "x >= 0.5 +* 2")
    code, text = run(answers, tmp_path / "out.yaml")
    assert code == 0
    assert "      x >= 0.5 +* 2\n" in text and "^" in text


def test_reward_that_the_agent_cannot_observe_is_rejected(tmp_path: Path) -> None:
    answers = example_answers()
    answers = before(answers, "", "wind 0 1 hidden # gusts no sensor measures")  # 5th state
    answers = before(answers, "5000", "")  # the initial value of wind (Enter: 0)
    index = answers.index("y >= goal_position") + 2  # global reward, then agent_x's reward
    answers = [*answers[:index], "-wind", *answers[index:]]
    code, text = run(answers, tmp_path / "out.yaml")
    assert code == 0, text
    assert (
        "agent_x's reward would use wind, which agent_x neither observes (hidden) nor influences with its actions"
    ) in text
    spec = written(tmp_path / "out.yaml")
    assert spec["state"]["wind"]["observable"] is False
    assert not has_errors(validate(str(tmp_path / "out.yaml")))


def test_individual_state_vectors_make_it_fully_decentralized(tmp_path: Path) -> None:
    answers = replaced(example_answers(), "joint", "x, x_dot")
    answers = replaced(answers, "joint", "y y_dot")
    answers = before(answers, "x, x_dot", "x speed", "x, x, x_dot")
    code, text = run(answers, tmp_path / "out.yaml")
    assert code == 0, text
    assert "'speed' is not a state variable" in text and "listed twice" in text
    assert "Proposition 2: fully decentralized" in text
    agents = written(tmp_path / "out.yaml")["agents"]
    assert agents["agent_x"]["state"] == ["x", "x_dot"]
    assert agents["agent_y"]["state"] == ["y", "y_dot"]
    assert not has_errors(validate(str(tmp_path / "out.yaml")))


def test_too_many_invalid_answers_stop_with_code_1(tmp_path: Path) -> None:
    answers = before(example_answers(), "0.2", *["1.5"] * MAX_ATTEMPTS)
    code, text = run(answers, tmp_path / "out.yaml")
    assert code == 1
    assert f"{MAX_ATTEMPTS} answers in a row to 'Learning rate α' were not accepted" in text
    assert not (tmp_path / "out.yaml").exists()


def test_end_of_answers_midway_returns_1(tmp_path: Path) -> None:
    code, text = run(example_answers()[:20], tmp_path / "out.yaml")
    assert code == 1
    assert "The answers ended before the walk-through was finished" in text
    assert not (tmp_path / "out.yaml").exists()


# --- stage 4.1 when Proposition 1 fails --------------------------------------------------


def _exclusive(tail: list[str]) -> list[str]:
    answers = example_answers()
    start = answers.index("yes")  # "can fx, fy act in the same step?"
    return [*answers[:start], "no", *tail]


def test_exclusive_actions_explain_proposition_1_and_go_centralized(tmp_path: Path) -> None:
    answers = example_answers()
    start = answers.index("heading = atan2(fy, fx)")
    dynamics = answers[start : start + 12]
    rest = [
        *dynamics,
        "x >= goal_position and y >= goal_position",
        "",  # 4.2: one agent, no individual goals
        "",  # 4.3: the global reward (default)
        "",
        "",
        "x=9 x_dot=6 y=9 y_dot=6",
        "",
        "0.06",
        "0.99",
        "0.2",
        "",
        "0.95",  # 4.5
        "",
        "300",
        "2015",  # experiment
    ]
    code, text = run(_exclusive(["", "car", *rest]), tmp_path / "out.yaml")
    assert "Proposition 1 does not hold: the actions fx, fy are mutually exclusive" in text
    assert "not decentralizable" in text and "one centralized agent" in text
    assert code == 0, text
    spec = written(tmp_path / "out.yaml")
    assert spec["actions"]["parallel"] is False
    assert list(spec["agents"]) == ["car"]
    assert spec["agents"]["car"]["actions"] == "one_at_a_time"
    assert list(spec["actions"]["exclusive"]["one_at_a_time"]) == ["idle", "West", "East", "South", "North"]
    assert not has_errors(validate(str(tmp_path / "out.yaml")))


def test_a_single_action_dimension_is_not_decentralizable(tmp_path: Path) -> None:
    answers = example_answers()
    start = answers.index("fy -1=South 0=Neutral 1=North")
    code, text = run([*answers[:start], "", "no"], tmp_path / "out.yaml")
    assert code == 1
    assert "Proposition 1 does not hold: the action space has a single dimension ('fx')" in text
    assert "Can fx" not in text  # nothing to ask about parallel action with M = 1


def test_declining_the_centralized_model_stops(tmp_path: Path) -> None:
    code, text = run(_exclusive(["no"]), tmp_path / "out.yaml")
    assert code == 1
    assert "Proposition 1 does not hold" in text and "no spec was written" in text
    assert not (tmp_path / "out.yaml").exists()
