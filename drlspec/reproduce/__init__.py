"""``drlspec reproduce``: every thesis table the shipped specs can train, in one command and one report.

The tables are trained through ``drlspec run``'s pipeline (generated code, seeds, resumable results
store) into ``<out>/<problem>/``, then ``<out>/REPORT.md`` and the self-contained ``REPORT.html`` are
written: per table the thesis's value, ours, the original runs' figures and the band verdicts.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from drlspec.errors import UsageError
from drlspec.experiments.store import results_lock
from drlspec.reproduce.document import Block, Heading, Paragraph, Table, to_html, to_markdown, write_atomic
from drlspec.reproduce.plan import load_problems, plan, specs_folder
from drlspec.reproduce.report import TableVerdict, table_blocks
from drlspec.reproduce.tables import TABLES
from drlspec.reproduce.train import Settings, record_time, train_table

__all__ = ["TABLES", "Reproduction", "Settings", "reproduce"]


@dataclass(frozen=True)
class Reproduction:
    """What a reproduction did: per table its verdict and seconds here, and the report files."""

    verdicts: dict[str, TableVerdict]
    seconds: dict[str, float]
    markdown: Path
    html: Path

    @property
    def outside(self) -> int:
        """Figures (schemes or table checks) outside their band, over all tables."""
        return sum(len(verdict.outside) for verdict in self.verdicts.values())


def chosen_tables(tables: Sequence[str]) -> list[str]:
    """The requested tables in thesis order (all when none), refusing unknown numbers."""
    unknown = [table for table in tables if table not in TABLES]
    if unknown:
        raise UsageError(f"unknown table(s) {', '.join(unknown)}; the thesis tables reproduced: {', '.join(TABLES)}")
    return [table for table in TABLES if not tables or table in tables]


def _load() -> str:
    try:
        one, five, fifteen = os.getloadavg()
    except OSError:
        return "unknown"
    return f"{one:.2f}, {five:.2f}, {fifteen:.2f}"


def reproduce(tables: Sequence[str], settings: Settings) -> Reproduction:
    """Train (or read back) the chosen tables' schemes and write the report."""
    chosen = chosen_tables(tables)
    with results_lock(settings.out):
        return _reproduce(chosen, settings)


def _reproduce(chosen: list[str], settings: Settings) -> Reproduction:
    start, load_before = time.perf_counter(), _load()
    problems = load_problems()
    plans = plan(chosen, problems)
    blocks: list[Block] = []
    verdicts: dict[str, TableVerdict] = {}
    seconds: dict[str, float] = {}
    overview = []
    for table_plan in plans:
        table = table_plan.table.id
        result = train_table(table_plan, problems, settings)
        timing = record_time(settings.out, table, result)
        section, verdict = table_blocks(table_plan, result, settings.out, timing)
        blocks += section
        verdicts[table], seconds[table] = verdict, result.seconds
        rows = len(table_plan.table.rows)
        overview.append(_overview_row(table, verdict, rows, result.seconds, timing.get("seconds")))
        if not settings.quiet:
            sys.stderr.write(f"Table {table}: {verdict.trained} schemes, {result.seconds:.1f} s\n")
    total = time.perf_counter() - start
    head = _head(settings, overview, total, load_before)
    markdown, page = settings.out / "REPORT.md", settings.out / "REPORT.html"
    document = head + blocks
    write_atomic(markdown, to_markdown(document, settings.out))
    write_atomic(page, to_html(document, "drlspec reproduction of the thesis tables"))
    return Reproduction(verdicts, seconds, markdown, page)


def _overview_row(table: str, verdict: TableVerdict, rows: int, seconds: float, recorded: float | None) -> tuple:
    inside = "—" if not verdict.checks else ("all" if not verdict.outside else "outside: " + ", ".join(verdict.outside))
    wall = f"{recorded:.1f}" if recorded else "—"
    return (table, f"{verdict.trained} / {rows}", inside, f"{seconds:.1f}", wall)


def _head(settings: Settings, overview: list[tuple], total: float, load_before: str) -> list[Block]:
    runs = f"{settings.runs} runs per scheme (not the specs')" if settings.runs else "the specs' runs"
    episodes = f", {settings.episodes} episodes" if settings.episodes else ""
    return [
        Heading("Reproduction of the thesis tables", 1),
        Paragraph(
            f"Trained from the shipped specs ({specs_folder()}) with {runs}{episodes}, "
            f"{settings.jobs} parallel jobs; every run counts. This invocation took {total:.1f} s "
            f"(load average before: {load_before}; after: {_load()})."
        ),
        Table(
            ("table", "schemes trained / thesis rows", "inside bands", "seconds here", "training wall time"),
            tuple(overview),
        ),
    ]
