"""``drlspec tune``: the thesis's hill climber over a variant's parameters, noise-aware."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from drlspec_cli.output import fail, report_error, report_os_error

from drlspec.errors import DrlspecError
from drlspec.experiments.executors import Backend
from drlspec.tune import Options, Request
from drlspec.tune import tune as climb


def _starts(values: list[str]) -> dict[str, float]:
    starts = {}
    for text in values:
        name, equals, value = text.partition("=")
        try:
            starts[name] = float(value)
        except ValueError:
            fail(f"--start {text!r}: expected NAME=VALUE, e.g. alpha=0.05")
        if not equals:
            fail(f"--start {text!r}: expected NAME=VALUE, e.g. alpha=0.05")
    return starts


def tune(
    spec: Annotated[str, typer.Argument(help="spec file")],
    variant: Annotated[str, typer.Option(help="the scheme whose parameters are tuned")],
    param: Annotated[list[str], typer.Option(help="NAME=LOW:HIGH:STEP, e.g. alpha=0.05:0.5:0.05 (repeatable)")],
    start: Annotated[list[str] | None, typer.Option(help="NAME=VALUE to start from (default: the variant's)")] = None,
    runs: Annotated[int, typer.Option(min=2, help="runs per evaluation")] = 8,
    budget: Annotated[int, typer.Option(min=1, help="evaluations allowed (re-evaluations included)")] = 60,
    peaks: Annotated[int, typer.Option(min=1, help="neighbours explored on each side per dimension")] = 4,
    one_dim_per_try: Annotated[bool, typer.Option(help="keep exploring a dimension while the centre moves")] = True,
    plain: Annotated[bool, typer.Option(help="the original's rule: accept any improvement of one batch")] = False,
    max_runs: Annotated[int | None, typer.Option(min=2, help="runs a point may reach by re-evaluation")] = None,
    episodes: Annotated[int | None, typer.Option(min=1, help="episodes per run (default: the spec's)")] = None,
    window: Annotated[
        float | None, typer.Option(min=0.001, max=1.0, help="final-window fraction of the objective")
    ] = None,
    confirm: Annotated[int, typer.Option(min=0, help="runs of a final batch of the best and the shipped point")] = 0,
    jobs: Annotated[int, typer.Option(min=1, help="parallel runs")] = 1,
    backend: Annotated[str, typer.Option(help="who trains the runs: local or ray")] = "local",
    address: Annotated[str | None, typer.Option(help="Ray cluster to join (--backend ray)", metavar="ADDRESS")] = None,
    out: Annotated[str | None, typer.Option(help="tuning folder (default results/tune/<variant>)")] = None,
    quiet: Annotated[bool, typer.Option(help="no progress lines")] = False,
) -> None:
    """Tune VARIANT's parameters of SPEC on a grid; resumes from the points already evaluated in OUT."""
    options = Options(runs, budget, peaks, one_dim_per_try, plain, max_runs or 0)
    folder = Path(out) if out else Path("results") / "tune" / variant
    try:
        request = Request(
            spec,
            variant,
            param,
            options,
            folder,
            _starts(start or []),
            episodes,
            window,
            confirm,
            jobs,
            Backend(backend, address),
            quiet,
        )
        outcome = climb(request)
    except DrlspecError as err:
        report_error(err)
    except OSError as err:
        report_os_error(err)
    best = outcome.climb.cache[outcome.best]
    typer.echo(f"best {outcome.point_name(outcome.best)}: {best.mean:,.2f} ± {best.sem:,.2f} ({best.runs} runs)")
    for label, estimate in outcome.confirmation.items():
        typer.echo(f"{label}: {estimate.mean:,.2f} ± {estimate.sem:,.2f} ({estimate.runs} runs)")
    typer.echo(f"report: {folder / 'TUNE.md'}")
