"""Which shipped scheme reproduces which thesis row: nothing is left out silently."""

from __future__ import annotations

import types
from pathlib import Path

import pytest

from drlspec.reproduce import chosen_tables
from drlspec.reproduce.plan import Problem, _simulator_reason, load_problems, plan, plan_table
from drlspec.reproduce.tables import TABLES


@pytest.fixture(scope="module")
def problems() -> dict[str, Problem]:
    return load_problems(Path(__file__).resolve().parents[2] / "specs")


def test_every_thesis_row_is_either_a_scheme_or_listed_with_a_reason(problems: dict[str, Problem]) -> None:
    for table_plan in plan(list(TABLES), problems):
        shown = {s.thesis.label for s in table_plan.schemes if s.thesis} | {r.label for r, _ in table_plan.missing}
        assert shown == {row.label for row in table_plan.table.rows}, table_plan.table.id
        assert all(reason for _, reason in table_plan.missing)


def test_every_shipped_variant_naming_a_table_is_in_it(problems: dict[str, Problem]) -> None:
    plans = {p.table.id: p for p in plan(list(TABLES), problems)}
    for problem in problems.values():
        for label, (table, _) in problem.references.items():
            if table in plans:
                assert label in {s.label for s in plans[table].schemes}, (problem.name, label, table)


def test_status_follows_the_generated_modules(problems: dict[str, Problem]) -> None:
    for problem in problems.values():
        for label, module in problem.modules.items():
            unavailable = _simulator_reason(module)
            assert (label in problem.reasons) == bool(module.UNSUPPORTED or unavailable), (problem.name, label)


def test_an_unsupported_scheme_is_listed_as_not_trainable_with_the_reason(problems: dict[str, Problem]) -> None:
    scara = problems["scara_rtg"]
    broken = Problem(
        scara.name,
        scara.spec,
        references=dict(scara.references),
        reasons={"DRL-CAdec": "not implemented in the learning runtime yet: transfer 'x'"},
    )
    table_plan = plan_table(TABLES["5.8"], {"scara_rtg": broken})
    status = {s.label: s.reason for s in table_plan.schemes}
    assert status["DRL-CAdec"].endswith("transfer 'x'")
    assert status["DRL-Ind"] == ""


def test_a_missing_problem_lists_every_row() -> None:
    table_plan = plan_table(TABLES["6.3"], {})
    assert table_plan.schemes == []
    assert len(table_plan.missing) == len(TABLES["6.3"].rows)
    assert any("no shipped spec declares the problem" in reason for _, reason in table_plan.missing)


def test_an_unavailable_simulator_is_a_reason() -> None:
    def reset() -> None: ...

    env = types.ModuleType("fake_env")
    env.simulator = types.SimpleNamespace(UNAVAILABLE="physics pending")  # type: ignore[attr-defined]
    import sys

    sys.modules["fake_env"] = env
    reset.__module__ = "fake_env"
    try:
        assert _simulator_reason(types.SimpleNamespace(reset=reset)) == "physics pending"  # type: ignore[arg-type]
    finally:
        del sys.modules["fake_env"]


def test_tables_are_chosen_in_thesis_order_and_unknown_ones_refused() -> None:
    assert chosen_tables(["5.8", "5.3"]) == ["5.3", "5.8"]
    assert chosen_tables([]) == list(TABLES)
    with pytest.raises(Exception, match="unknown table"):
        chosen_tables(["9.9"])


def test_a_shipped_spec_that_does_not_load_keeps_its_rows_with_the_error(tmp_path: Path) -> None:
    shipped = Path(__file__).resolve().parents[2] / "specs" / "scara_rtg.yaml"
    (tmp_path / "scara_rtg.yaml").write_text(
        shipped.read_text(encoding="utf-8").replace("    alpha: 0.3", '    alpha: "0.3"'), encoding="utf-8"
    )
    table_plan = plan_table(TABLES["5.8"], load_problems(tmp_path))
    assert len(table_plan.schemes) == 4
    assert all(not s.trainable and "model.learning.alpha: expected a number" in s.reason for s in table_plan.schemes)
