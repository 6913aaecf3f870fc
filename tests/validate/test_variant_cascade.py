"""A base spec with very many errors is not re-checked once per variant."""

from __future__ import annotations

from pathlib import Path

from drlspec import api

ROOT = Path(__file__).resolve().parents[2]


def _spec_with_unset_state(tmp_path: Path, count: int) -> str:
    text = (ROOT / "specs" / "mountain_car_3d.yaml").read_text(encoding="utf-8")
    extra = "".join(f"  s{i}: {{range: [0, 1], description: filler}}\n" for i in range(count))
    path = tmp_path / "many.yaml"
    path.write_text(text.replace("\nstate:\n", "\nstate:\n" + extra, 1), encoding="utf-8")
    return str(path)


def test_variants_are_skipped_with_a_located_reason_beyond_the_error_cascade(tmp_path: Path) -> None:
    findings = api.validate(_spec_with_unset_state(tmp_path, 400))
    skipped = [f for f in findings if f.rule == "variants-not-checked"]
    assert len(skipped) == 1
    assert skipped[0].severity == "info" and skipped[0].line is not None
    assert "the 10 variants were not checked one by one" in skipped[0].message
    assert not any(f.message.startswith("in variant") for f in findings)


def test_a_few_errors_still_get_their_variants_checked(tmp_path: Path) -> None:
    findings = api.validate(_spec_with_unset_state(tmp_path, 2))
    assert not [f for f in findings if f.rule == "variants-not-checked"]
    assert api.has_errors(findings)
