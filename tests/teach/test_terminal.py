"""`drlspec teach` driven as in a terminal: one Proposition 2 verdict, help, back, EOF and Ctrl-C."""

from __future__ import annotations

import io
from pathlib import Path

import pytest
import yaml

from drlspec.api import has_errors, validate
from drlspec.teach.walkthrough import INTERRUPTED, load_example, teach


def example_answers() -> list[str]:
    return load_example("mountain-car-3d")[0]


def run(answers: list[str], path: Path) -> tuple[int, str]:
    out = io.StringIO()
    code = teach(io.StringIO("".join(f"{a}\n" for a in answers)), out, output_path=str(path))
    return code, out.getvalue()


def replaced(answers: list[str], target: str, *new: str) -> list[str]:
    index = answers.index(target)
    return [*answers[:index], *new, *answers[index + 1 :]]


def flat(text: str) -> str:
    return " ".join(text.split())


def test_one_proposition_2_verdict_when_agents_declare_the_same_state(tmp_path: Path) -> None:
    answers = replaced(example_answers(), "joint", "x y")
    answers = replaced(answers, "joint", "x y")
    answers = replaced(answers, "x=9 x_dot=6 y=9 y_dot=6", "x=9 y=9")
    code, text = run(answers, tmp_path / "out.yaml")
    assert code == 0, text
    same = "not fully decentralized, every agent observes the same state [x, y]"
    assert f"→ Proposition 2: {same}." in flat(text)
    assert "Proposition 2: fully decentralized" not in flat(text)
    messages = [f.message for f in validate(str(tmp_path / "out.yaml"))]
    assert f"Proposition 2 (declared): {same}" in messages


class _Interrupting(io.StringIO):
    """Answers that end with the user pressing Ctrl-C."""

    def __init__(self, lines: list[str]):
        super().__init__("".join(f"{a}\n" for a in lines))

    def readline(self, size: int | None = -1) -> str:
        line = super().readline()
        if not line:
            raise KeyboardInterrupt
        return line


def test_ctrl_c_stops_cleanly_and_writes_nothing(tmp_path: Path) -> None:
    out = io.StringIO()
    target = tmp_path / "out.yaml"
    code = teach(_Interrupting(example_answers()[:12]), out, output_path=str(target))
    assert code == INTERRUPTED
    assert "Interrupted (in 'Problem" in out.getvalue() and "Nothing was written." in out.getvalue()
    assert "Traceback" not in out.getvalue()
    assert not target.exists()


def test_end_of_input_at_the_first_question_stops_with_1(tmp_path: Path) -> None:
    code, text = run([], tmp_path / "out.yaml")
    assert code == 1 and "The answers ended before the walk-through was finished" in text
    assert not (tmp_path / "out.yaml").exists()


def test_help_explains_the_current_question_and_does_not_count_as_an_answer(tmp_path: Path) -> None:
    answers = example_answers()
    index = answers.index("0.2")  # the learning rate
    code, text = run([*answers[:index], "help", "HELP", *answers[index:]], tmp_path / "out.yaml")
    assert code == 0, text
    assert text.count("The question: Learning rate α.") == 2
    assert "`back` to go back to the previous question" in text
    assert yaml.safe_load((tmp_path / "out.yaml").read_text(encoding="utf-8"))["model"]["learning"]["alpha"] == 0.2


def test_help_is_not_taken_as_the_problem_name(tmp_path: Path) -> None:
    code, text = run(["help", *example_answers()], tmp_path / "out.yaml")
    assert code == 0, text
    assert "The question: Name of the problem" in text
    assert yaml.safe_load((tmp_path / "out.yaml").read_text(encoding="utf-8"))["problem"]["name"] == "mountain_car_3d"


@pytest.mark.parametrize("name", ["help_me", "backward"])
def test_names_merely_starting_with_a_command_are_fine(tmp_path: Path, name: str) -> None:
    code, _ = run(replaced(example_answers(), "mountain_car_3d", name), tmp_path / "out.yaml")
    assert code == 0
    assert yaml.safe_load((tmp_path / "out.yaml").read_text(encoding="utf-8"))["problem"]["name"] == name


def test_command_words_are_reserved_names(tmp_path: Path) -> None:
    from drlspec.teach.checks import identifier
    from drlspec.teach.session import Invalid

    for word in ("help", "Back"):
        with pytest.raises(Invalid, match="is a command of the walk-through"):
            identifier(word)


def test_back_returns_to_the_previous_question_and_takes_a_new_answer(tmp_path: Path) -> None:
    answers = example_answers()
    index = answers.index("0.2")
    wrong_then_back = [*answers[:index], "0.3", "back", "0.2", *answers[index + 1 :]]
    code, text = run(wrong_then_back, tmp_path / "out.yaml")
    assert code == 0, text
    assert "(back to the previous question)" in text
    assert text.count("? Learning rate α") == 2
    expected = tmp_path / "expected.yaml"
    assert run(answers, expected)[0] == 0
    assert (tmp_path / "out.yaml").read_text(encoding="utf-8") == expected.read_text(encoding="utf-8")
    assert not has_errors(validate(str(tmp_path / "out.yaml")))


def test_back_through_a_list_and_at_the_first_question(tmp_path: Path) -> None:
    answers = example_answers()
    index = answers.index("x_dot -0.07 0.07 # velocity along x")
    code, text = run(["back", *answers[: index + 1], "back", *answers[index:]], tmp_path / "out.yaml")
    assert code == 0, text
    assert "this is the first question; there is nothing to go back to" in text
    spec = yaml.safe_load((tmp_path / "out.yaml").read_text(encoding="utf-8"))
    assert list(spec["state"]) == ["x", "x_dot", "y", "y_dot"]


def test_help_in_a_list_question_says_enter_ends_the_list(tmp_path: Path) -> None:
    answers = example_answers()
    index = answers.index("x_dot -0.07 0.07 # velocity along x")
    code, text = run([*answers[:index], "help", *answers[index:]], tmp_path / "out.yaml")
    assert code == 0, text
    assert "Enter alone ends the list." in text and "| Before any learning, describe the world" in text
