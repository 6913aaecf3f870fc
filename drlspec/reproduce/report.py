"""The reproduction report: per thesis table, the thesis's value, ours, the original's and the bands."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from drlspec.experiments.report import comparison_plot
from drlspec.experiments.summary import Summary
from drlspec.reproduce.bands import Check, SchemeData, scheme_checks, time_to
from drlspec.reproduce.document import Block, Bullets, Heading, Image, Paragraph, Table
from drlspec.reproduce.orderings import TABLE_CHECKS
from drlspec.reproduce.originals import episode_matrices
from drlspec.reproduce.plan import Scheme, TablePlan
from drlspec.reproduce.train import TableResult


@dataclass(frozen=True)
class TableVerdict:
    """How a table came out: schemes trained, schemes with a figure outside its band, checks made."""

    trained: int
    outside: list[str]
    checks: int


def _number(value: float | None, digits: int = 2) -> str:
    return "—" if value is None else f"{value:,.{digits}f}"


def _verdict(checks: list[Check]) -> str:
    banded = [check for check in checks if check.inside is not None]
    if not banded:
        return "reported"
    outside = [check.figure for check in banded if not check.inside]
    return "yes" if not outside else "no: " + ", ".join(outside)


def _time_cell(data: SchemeData, threshold: float | None, scheme: Scheme) -> str:
    reached = time_to(data, threshold)
    text = "—" if threshold is None else f"{reached or 'never'}"
    summary = data.summary
    if summary.run_ma10_mean is not None and summary.threshold == threshold:
        text += f"; {summary.run_ma10_mean:.1f} ± {summary.run_ma10_sem or 0:.1f}"
    thesis = scheme.thesis.episodes_to_threshold if scheme.thesis else None
    return text + (f" (thesis {thesis:g})" if thesis is not None else "")


def _scheme_label(scheme: Scheme) -> str:
    return scheme.label + (f" ({scheme.note})" if scheme.note else "")


def scheme_data(out: Path, scheme: Scheme, summary: Summary) -> SchemeData | None:
    """What the band checks read of a trained scheme (``None`` if its ``episodes.csv`` is missing)."""
    matrices = episode_matrices(out / scheme.problem / scheme.label)
    if matrices is None:
        return None
    return SchemeData(scheme.label, summary, matrices, scheme.thesis.value if scheme.thesis else None)


@dataclass
class _Rows:
    """The rows of a table section as they are collected."""

    main: list[tuple[str, ...]] = field(default_factory=list)
    details: list[tuple[str, ...]] = field(default_factory=list)
    plotted: list[tuple[Path, Summary]] = field(default_factory=list)
    outside: list[str] = field(default_factory=list)
    schemes: dict[str, SchemeData] = field(default_factory=dict)
    """By thesis row label (the variant's label for a companion): what the table-wide checks read."""


def _collect(plan: TablePlan, result: TableResult, out: Path) -> tuple[_Rows, float | None]:
    rows = _Rows()
    threshold = plan.table.threshold
    for scheme in plan.schemes:
        summary = result.summaries.get(scheme.label)
        data = None if summary is None else scheme_data(out, scheme, summary)
        if summary is None or data is None:
            continue
        threshold = summary.threshold if plan.table.threshold is None else plan.table.threshold
        rows.schemes[scheme.thesis.label if scheme.thesis else scheme.label] = data
        checks = scheme_checks(scheme.problem, data)
        if scheme.label in result.greedy:
            checks.append(_greedy_check(result.greedy[scheme.label], scheme))
        verdict = _verdict(checks)
        if verdict.startswith("no"):
            rows.outside.append(scheme.label)
        rows.main.append(_main_row(scheme, summary, data, threshold, verdict, plan.table.unit))
        rows.details += [(scheme.label, c.figure, c.ours, c.original, c.band, _inside(c.inside)) for c in checks]
        rows.plotted.append((out / scheme.problem / scheme.label, summary))
    return rows, threshold


def table_blocks(plan: TablePlan, result: TableResult, out: Path, timing: dict[str, Any]) -> tuple[list[Block], Any]:
    """The report section of one table, and its verdict."""
    table = plan.table
    blocks: list[Block] = [Heading(f"Table {table.id} — {table.title}")]
    if table.bands:
        blocks.append(Paragraph(f"Bands: {table.bands}."))
    blocks += [Paragraph(note) for note in table.notes]
    rows, threshold = _collect(plan, result, out)
    table_checks = TABLE_CHECKS.get(table.id, lambda _s, _t: [])(rows.schemes, threshold)
    rows.details += [("(table)", c.figure, c.ours, c.original, c.band, _inside(c.inside)) for c in table_checks]
    rows.outside += [f"(table) {c.figure}" for c in table_checks if c.inside is False]
    rows.outside += [f"{label} (failed)" for label in result.errors]
    if rows.main:
        reach = "episodes to threshold" if threshold is None else f"episodes to {threshold:g}"
        header = (
            "scheme",
            "thesis",
            "ours: final ± SE",
            "median run",
            "stuck",
            f"{reach}: mean curve; runs' MA10",
            "in bands",
        )
        blocks.append(Table(header, tuple(rows.main)))
    if rows.details:
        blocks.append(Table(("scheme", "figure", "ours", "original", "band", "inside"), tuple(rows.details)))
    blocks += _not_trained(plan, result)
    blocks.append(Paragraph(_time_text(result, timing)))
    if rows.plotted:
        plot = comparison_plot(rows.plotted, out / "plots" / f"table_{table.id}.png")
        blocks.append(Image(plot, f"Table {table.id} learning curves"))
    return blocks, TableVerdict(len(rows.main), rows.outside, len(rows.details))


def _greedy_check(value: float, scheme: Scheme) -> Check:
    thesis = scheme.thesis.value if scheme.thesis else None
    original = "—" if thesis is None else f"thesis {thesis:.2f}"
    return Check("greedy test of the best run", f"{value:.2f}", original, "reported (varies ±10 points)", None)


def _inside(inside: bool | None) -> str:
    return "reported" if inside is None else ("yes" if inside else "NO")


def _main_row(
    scheme: Scheme, summary: Summary, data: SchemeData, threshold: float | None, verdict: str, unit: str
) -> tuple:
    thesis = scheme.thesis.value if scheme.thesis else None
    return (
        _scheme_label(scheme),
        f"{thesis:,.0f} {unit}" if unit and thesis is not None else _number(thesis),
        f"{summary.final_mean:,.2f} ± {summary.final_sem:,.2f}",
        _number(summary.median_run),
        f"{summary.stuck_runs}/{summary.runs}",
        _time_cell(data, threshold, scheme),
        verdict,
    )


def _not_trained(plan: TablePlan, result: TableResult) -> list[Block]:
    items = [f"{row.label} (thesis {_number(row.value)}): not trained — {reason}" for row, reason in plan.missing]
    for scheme in plan.schemes:
        if not scheme.trainable:
            items.append(
                f"{scheme.label} (thesis {_number(scheme.thesis.value if scheme.thesis else None)}): "
                f"not trainable — {scheme.reason}"
            )
        elif scheme.label in result.errors:
            items.append(f"{scheme.label}: {result.errors[scheme.label]}")
    return [Paragraph("Not reproduced, or failed:"), Bullets(tuple(items))] if items else []


def _time_text(result: TableResult, timing: dict[str, Any]) -> str:
    here = (
        f"trained {result.runs_trained} runs in {result.seconds:.1f} s in this invocation"
        if result.runs_trained
        else f"nothing to train in this invocation ({result.seconds:.1f} s to read back)"
    )
    recorded = timing.get("seconds")
    total = f"; wall time of all training for this table: {recorded:.1f} s ({timing.get('runs_trained', 0)} runs)"
    return "Time: " + here + (total if recorded else "") + "."
