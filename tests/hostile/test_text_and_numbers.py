"""Issue 11 §8, §9, §11: numbers that overflow, text that would break generated code, bad CLI inputs."""

from __future__ import annotations

import ast
import os
import subprocess
import sys
from pathlib import Path

import pytest

from drlspec import api
from tests.hostile.helpers import ROOT, assert_clean_refusal, cli, edited, write_spec

REWARD = "    agent_x: 0 if x >= goal_position else -1"


def _mc(*edits: tuple[str, str]) -> str:
    return edited("mountain_car_3d.yaml", *edits)


@pytest.mark.parametrize(
    ("edit", "expected"),
    [
        ((REWARD, "    agent_x: 10 ** 10 ** 10"), "77:14: rewards.individual.agent_x: this constant expression"),
        ((REWARD, "    agent_x: 10 ** 10 ** 10"), "no finite real value in 64-bit floats"),
        ((REWARD, "    agent_x: 1 / (2 - 2)"), "division by zero in a constant expression"),
        ((REWARD, "    agent_x: 1e309"), "77:14: rewards.individual.agent_x: this number is not finite"),
        (("max_steps: 5000", "max_steps: 9223372036854775808"), "14:14: problem.max_steps: 9.22e+18 steps"),
        (("max_steps: 5000", "max_time: 1e300"), "14:13: problem.max_time: 1e+300 steps per episode"),
        (("run_step_budget: 600000", "run_step_budget: 100000000000000000000"), "experiment.run_step_budget"),
        (("seed: 2015", "seed: 100000000000000000000000"), "experiment.seed"),
        (("  episodes: 300", "  episodes: 017"), "017 is read as an octal number in YAML 1.1; write 17"),
        (("  episodes: 300", "  episodes: 1:30"), 'quote it ("1:30")'),
    ],
)
def test_numbers_are_refused_where_they_are(tmp_path: Path, edit: tuple[str, str], expected: str) -> None:
    spec = write_spec(tmp_path, _mc(edit))
    result = cli("validate", str(spec))
    assert_clean_refusal(result, expected)


def test_empty_rewards_are_refused_with_a_location(tmp_path: Path) -> None:
    text = _mc(("  global: 0 if x >= goal_position and y >= goal_position else -1\n", ""))
    text = text.replace("rewards:\n  individual:\n", "rewards: {}\nunused:\n", 1)
    spec = write_spec(tmp_path, text)
    assert_clean_refusal(cli("validate", str(spec)), f"{spec}:")
    assert_clean_refusal(cli("generate", str(spec), "-o", str(tmp_path / "out")), f"{spec}:")


def _compiles(folder: Path) -> None:
    files = list(folder.rglob("*.py"))
    assert files
    for file in files:
        compile(file.read_text(encoding="utf-8"), str(file), "exec")


@pytest.mark.parametrize("text", ["a\\u2028b", "a\\x85b", "a\\u2029b\\x0bc", "tab\\tand\\x1b[2J"])
def test_line_separators_in_strings_are_escaped(tmp_path: Path, text: str) -> None:
    spec = write_spec(
        tmp_path,
        _mc(
            ("performance: {kind: return,", f'performance: {{name: "{text}", kind: return,'),
            ("title: 3D mountain car", f'title: "{text}"'),
            ("description: original modeling, one", f'description: "{text} original modeling, one'),
            ("mutually exclusive actions\n", 'mutually exclusive actions"\n'),
        ),
    )
    result = cli("generate", str(spec), "-o", str(tmp_path / "out"))
    assert result.exit_code == 0, result.output
    _compiles(tmp_path / "out")
    experiment = ast.literal_eval(
        (tmp_path / "out" / "mountain_car_3d" / "schemes" / "crl_5a.py")
        .read_text()
        .split("EXPERIMENT = ", 1)[1]
        .split("\n\n", 1)[0]
    )
    assert experiment["performance"]["name"] == text.encode().decode("unicode_escape")


@pytest.mark.parametrize("name", ["a\u2028b.yaml", "a\x85b.yaml", "a\udcffb.yaml"])
def test_odd_spec_file_names(tmp_path: Path, name: str) -> None:
    path = os.fsencode(tmp_path) + b"/" + os.fsencode(name)
    Path(os.fsdecode(path)).write_text(_mc(), encoding="utf-8")
    result = subprocess.run(
        [sys.executable, "-m", "drlspec_cli.app", "generate", os.fsdecode(path), "-o", str(tmp_path / "out")],
        cwd=tmp_path,
        capture_output=True,
        env=dict(os.environ, PYTHONPATH=str(ROOT)),
    )
    assert result.returncode == 0, result.stderr
    _compiles(tmp_path / "out")


@pytest.mark.parametrize("where", ["title", "name", "description"])
def test_lone_surrogates_are_refused_and_leave_nothing(tmp_path: Path, where: str) -> None:
    edit = {
        "title": ("title: 3D mountain car", 'title: "3D \\ud800 car"'),
        "name": ("    agent_x: 0 if", '    "agent_\\udc80": 0 if'),
        "description": ("description: original modeling,", 'description: "\\udfff" #'),
    }[where]
    spec = write_spec(tmp_path, _mc(edit))
    out = tmp_path / "out"
    assert_clean_refusal(cli("generate", str(spec), "-o", str(out)), "lone surrogate", "[yaml-encoding]")
    assert not out.exists() or not any(out.iterdir())


def test_teach_answers_bad_bytes_and_endless_files(tmp_path: Path) -> None:
    bad = tmp_path / "answers.txt"
    bad.write_bytes(b"mountain\n\xff\xfe\n")
    assert_clean_refusal(cli("teach", "--answers", str(bad)), "answers.txt:2: answers are not valid UTF-8")
    assert_clean_refusal(cli("teach", "--answers", "/dev/zero"), "larger than 1,000,000 bytes")


def test_schema_to_a_full_disk() -> None:
    with open("/dev/full", "w") as full:
        result = subprocess.run(
            [sys.executable, "-m", "drlspec_cli.app", "schema"],
            stdout=full,
            stderr=subprocess.PIPE,
            text=True,
            env=dict(os.environ, PYTHONPATH=str(ROOT)),
        )
    assert result.returncode == 1
    assert result.stderr.strip() == "drlspec: cannot write the output: No space left on device"


def test_validate_stays_fast_on_a_large_spec(tmp_path: Path) -> None:
    """Half a megabyte of parameters (under the 1 MB file limit) validates, variants included, without hanging."""
    import time

    padding = "".join(f"  p{i}: {i}.5\n" for i in range(25_000))
    text = _mc(("parameters:\n", "parameters:\n" + padding))
    assert 400_000 < len(text.encode()) < 1_000_000
    spec = write_spec(tmp_path, text)
    start = time.perf_counter()
    findings = api.validate(str(spec))
    assert time.perf_counter() - start < 30, "a hang guard, not a speed goal (benchmarks measure speed)"
    assert not [f for f in findings if f.severity == "error"]


def test_escape_sequences_from_a_spec_are_not_printed(tmp_path: Path) -> None:
    spec = write_spec(tmp_path, _mc(("  title: 3D mountain car", '  title: 3D mountain car\n  "\\e]0;owned\\a": 1')))
    result = cli("validate", str(spec))
    assert_clean_refusal(result, "\\x1b]0;owned\\x07")
    assert "\x1b" not in result.output and "\x07" not in result.output
