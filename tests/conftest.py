"""Shared paths for the tests."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SPECS = ROOT / "specs"
BROKEN = ROOT / "tests" / "broken"


@pytest.fixture(autouse=True)
def _run_from_root(monkeypatch: pytest.MonkeyPatch) -> None:
    """Relative spec paths in messages (``specs/x.yaml:3:1``) read the same as on the CLI."""
    monkeypatch.chdir(ROOT)
