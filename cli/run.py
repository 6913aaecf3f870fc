"""``drlspec run`` and ``drlspec report``: train the schemes and compare them."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from drlspec_cli.output import fail, parse_size, report_error, report_os_error

from drlspec import api
from drlspec.errors import DrlspecError
from drlspec.experiments.report import format_table


def run(
    spec: Annotated[str, typer.Argument(help="spec file")],
    variant: Annotated[list[str] | None, typer.Option(help="scheme to train (repeatable)")] = None,
    all_variants: Annotated[bool, typer.Option("--all", help="train every variant")] = False,
    runs: Annotated[int | None, typer.Option(min=1, help="independent runs per scheme")] = None,
    episodes: Annotated[int | None, typer.Option(min=1, help="episodes per run")] = None,
    seed: Annotated[int | None, typer.Option(min=0, help="experiment seed")] = None,
    jobs: Annotated[int, typer.Option(min=1, help="parallel runs (local processes, or a new Ray instance's CPUs)")] = 2,
    backend: Annotated[str, typer.Option(help="who trains the runs", metavar="local|ray")] = "local",
    address: Annotated[
        str | None, typer.Option(help="Ray cluster to join: auto or HOST:PORT (--backend ray)", metavar="ADDRESS")
    ] = None,
    out: Annotated[str | None, typer.Option(help="results folder (default results/<problem>)")] = None,
    quiet: Annotated[bool, typer.Option(help="no progress display")] = False,
    max_memory: Annotated[
        str | None, typer.Option(help="memory one run may need, e.g. 8G (default 2G)", metavar="SIZE")
    ] = None,
) -> None:
    """Train SPEC's schemes with its generated code; resumes what an earlier run finished."""
    if variant and all_variants:
        fail("use either --variant or --all")
    limit = parse_size(max_memory) if max_memory else None
    try:
        summaries = api.run(
            spec,
            variant or (),
            runs=runs,
            episodes=episodes,
            seed=seed,
            jobs=jobs,
            out=out,
            quiet=quiet,
            max_memory=limit,
            backend=backend,
            address=address,
        )
    except DrlspecError as err:
        report_error(err)
    except OSError as err:
        report_os_error(err)
    typer.echo(format_table(summaries))


def report(
    results: Annotated[list[str], typer.Argument(help="results folders")],
    plot: Annotated[
        str | None, typer.Option(help="combined learning-curve plot (default RESULTS/comparison.png)")
    ] = None,
) -> None:
    """Print the comparison table of finished schemes and write their learning curves in one plot."""
    try:
        typer.echo(api.report(results, plot or str(Path(results[0]) / "comparison.png")))
    except DrlspecError as err:
        report_error(err)
    except OSError as err:
        report_os_error(err)
