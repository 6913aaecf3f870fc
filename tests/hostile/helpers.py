"""Shared helpers of the hostile-input tests: edited copies of shipped specs and a CLI runner."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from drlspec_cli.app import app
from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parents[2]
SPECS = ROOT / "specs"


def spec_text(name: str) -> str:
    """The text of a shipped spec."""
    return (SPECS / name).read_text(encoding="utf-8")


def edited(name: str, *edits: tuple[str, str]) -> str:
    """A shipped spec with each ``(old, new)`` replaced once (each ``old`` must occur)."""
    text = spec_text(name)
    for old, new in edits:
        assert old in text, old
        text = text.replace(old, new, 1)
    return text


def write_spec(folder: Path, text: str, name: str = "spec.yaml") -> Path:
    """Write ``text`` as a spec file under ``folder``."""
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


def cli(*args: str) -> Any:
    """Invoke ``drlspec`` in-process."""
    return CliRunner().invoke(app, list(args))


def assert_clean_refusal(result: Any, *fragments: str) -> None:
    """Exit 1, no traceback, and every fragment in the output."""
    assert result.exit_code == 1, result.output
    assert result.exception is None or isinstance(result.exception, SystemExit), repr(result.exception)
    assert "Traceback" not in result.output
    for fragment in fragments:
        assert fragment in result.output, result.output
