"""``drlspec reproduce``: train every thesis table the shipped specs can train and write one report."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from drlspec_cli.output import report_error, report_os_error

from drlspec.errors import DrlspecError
from drlspec.experiments.executors import Backend
from drlspec.reproduce import Settings
from drlspec.reproduce import reproduce as train_tables


def reproduce(
    table: Annotated[
        list[str] | None, typer.Option(help="thesis table to reproduce, e.g. 5.3 (repeatable; default all)")
    ] = None,
    out: Annotated[
        str, typer.Option(help="results folder; the report is OUT/REPORT.md and OUT/REPORT.html")
    ] = "results",
    jobs: Annotated[int, typer.Option(min=1, help="parallel runs")] = 2,
    backend: Annotated[str, typer.Option(help="who trains the runs: local or ray")] = "local",
    address: Annotated[str | None, typer.Option(help="Ray cluster to join (--backend ray)", metavar="ADDRESS")] = None,
    runs: Annotated[
        int | None, typer.Option(min=1, help="runs per scheme instead of the specs' (a quick look)")
    ] = None,
    episodes: Annotated[int | None, typer.Option(min=1, help="episodes per run instead of the specs'")] = None,
    greedy: Annotated[bool, typer.Option(help="run the greedy test where the thesis reports one (Table 5.5)")] = True,
    quiet: Annotated[bool, typer.Option(help="no progress display")] = False,
) -> None:
    """Train the schemes of the chosen thesis tables (resuming earlier work) and report them against the thesis."""
    try:
        settings = Settings(Path(out), jobs, runs, episodes, quiet, Backend(backend, address), greedy)
        result = train_tables(table or (), settings)
    except DrlspecError as err:
        report_error(err)
    except OSError as err:
        report_os_error(err)
    for name, seconds in result.seconds.items():
        verdict = result.verdicts[name]
        where = "all inside their bands" if not verdict.outside else f"outside: {', '.join(verdict.outside)}"
        typer.echo(f"Table {name}: {verdict.trained} schemes, {seconds:.1f} s, {where}")
    typer.echo(f"report: {result.markdown} and {result.html}")
    if result.outside:
        raise typer.Exit(1)
