"""The command line, end to end: exit codes, formats, and no tracebacks."""

from __future__ import annotations

import json
import time
from pathlib import Path

from drlspec_cli.app import app
from typer.testing import CliRunner

runner = CliRunner()


def invoke(*args: str):
    return runner.invoke(app, list(args))


def test_validate_shipped_spec_exits_zero() -> None:
    result = invoke("validate", "specs/mountain_car_3d.yaml")
    assert result.exit_code == 0, result.output
    assert "0 error(s)" in result.output


def test_validate_broken_spec_exits_one_with_all_findings() -> None:
    result = invoke("validate", "tests/broken/typos.yaml")
    assert result.exit_code == 1
    assert result.output.count("[schema]") == 7
    assert "Traceback" not in result.output


def test_strict_turns_warnings_into_failure(tmp_path: Path) -> None:
    assert invoke("validate", "tests/broken/meaning.yaml", "--strict").exit_code == 1


def test_usage_errors_exit_two() -> None:
    assert invoke("validate", "no/such/spec.yaml").exit_code == 2
    result = invoke("validate", "specs/mountain_car_3d.yaml", "--variant", "CRL-9b")
    assert result.exit_code == 2
    assert "did you mean 'CRL-9a'?" in result.output
    assert invoke("validate", "specs/mountain_car_3d.yaml", "--format", "xml").exit_code == 2


def test_json_format_is_machine_readable() -> None:
    result = invoke("validate", "tests/broken/meaning.yaml", "--format", "json")
    data = json.loads(result.stdout)
    findings = data["files"][0]["findings"]
    assert data["files"][0]["valid"] is False
    assert {"rule", "severity", "path", "message", "file", "line", "column"} <= set(findings[0])


def test_verbose_shows_conclusions() -> None:
    result = invoke("validate", "specs/mountain_car_3d.yaml", "--verbose")
    assert "Proposition 2 (inferred)" in result.output


def test_explain_prints_the_five_stages() -> None:
    result = invoke("explain", "specs/mountain_car_3d.yaml")
    assert result.exit_code == 0
    for stage in ("4.1", "4.2", "4.3", "4.4", "4.5"):
        assert f"## Stage {stage}" in result.output
    assert "agent_x: [x, x_dot]; agent_y: [y, y_dot]" in result.output


def test_explain_of_invalid_spec_prints_findings_not_traceback() -> None:
    result = invoke("explain", "tests/broken/typos.yaml")
    assert result.exit_code == 1
    assert "tests/broken/typos.yaml:7:14:" in result.output
    assert "Traceback" not in result.output


def test_schema_is_json_schema() -> None:
    schema = json.loads(invoke("schema").stdout)
    assert schema["title"] == "Spec"
    assert "variants" in schema["properties"]


def test_yaml_bomb_is_refused_quickly(tmp_path: Path) -> None:
    bomb = ["a: &a [x, x, x, x, x, x, x, x, x]"]
    for level in range(1, 10):
        bomb.append(f"{chr(97 + level)}: &{chr(97 + level)} [" + ", ".join([f"*{chr(96 + level)}"] * 9) + "]")
    path = tmp_path / "bomb.yaml"
    path.write_text("\n".join(bomb) + "\n")
    start = time.perf_counter()
    result = invoke("validate", str(path))
    assert time.perf_counter() - start < 30.0, "a hang guard against alias expansion, not a speed goal"
    assert result.exit_code == 1
    assert "[yaml-limits]" in result.output


def test_deep_nesting_and_bad_bytes_are_refused(tmp_path: Path) -> None:
    deep = tmp_path / "deep.yaml"
    deep.write_text("a: " + "[" * 5000 + "]" * 5000 + "\n")
    assert "[yaml-limits]" in invoke("validate", str(deep)).output
    binary = tmp_path / "binary.yaml"
    binary.write_bytes(b"drlspec: 1\nproblem: \xff\xfe\n")
    assert "[yaml-encoding]" in invoke("validate", str(binary)).output


def test_generate_run_report_end_to_end(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setenv("DRLSPEC_CACHE", str(tmp_path / "cache"))
    generated = invoke("generate", "specs/mountain_car_3d.yaml", "-o", str(tmp_path / "gen"))
    assert generated.exit_code == 0, generated.output
    assert (tmp_path / "gen" / "mountain_car_3d" / "schemes" / "crl_9a.py").exists()
    out = str(tmp_path / "results")
    ran = invoke(
        "run",
        "specs/mountain_car_3d.yaml",
        "--variant",
        "DRL-ObsL-CAdec",
        "--runs",
        "2",
        "--episodes",
        "2",
        "--jobs",
        "1",
        "--quiet",
        "--out",
        out,
    )
    assert ran.exit_code == 0, ran.output
    assert "| DRL-ObsL-CAdec |" in ran.output
    reported = invoke("report", out)
    assert reported.exit_code == 0 and "| DRL-ObsL-CAdec |" in reported.output
    assert (tmp_path / "results" / "comparison.png").exists()


def test_run_refuses_what_cannot_be_trained(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setenv("DRLSPEC_CACHE", str(tmp_path / "cache"))
    text = (
        Path("specs/mountain_car_3d.yaml")
        .read_text(encoding="utf-8")
        .replace(
            "coordination: {kind: lenient, kappa: 3.5, beta: 0.80}",
            "coordination: {kind: lenient, kappa: 3.5, beta: 0.80}\n        algorithm: q_learning",
        )
    )
    spec = tmp_path / "mc.yaml"
    spec.write_text(text, encoding="utf-8")
    result = invoke("run", str(spec), "--variant", "DRL-ObsL-Lenient", "--out", str(tmp_path / "r"))
    assert result.exit_code == 2, result.output  # refused before training: Q-learning is not implemented
    assert "DRL-ObsL-Lenient: algorithm 'q_learning'" in result.output
    assert "Traceback" not in result.output
