"""``drlspec evaluate``: the greedy test of a trained scheme's stored policy."""

from __future__ import annotations

from typing import Annotated

import typer
from drlspec_cli.output import fail, report_error, report_os_error

from drlspec import api
from drlspec.errors import DrlspecError, SpecError


def failed(err: DrlspecError) -> None:
    """Spec findings as `drlspec validate` prints them; anything else (no results, unknown variant, stale
    policy) one line, exit 1."""
    if isinstance(err, SpecError):
        report_error(err)
    fail(str(err), 1)


def evaluate(
    results: Annotated[str, typer.Argument(help="results folder of `drlspec run` (e.g. results/ball_pushing)")],
    variant: Annotated[str, typer.Option(help="scheme whose policy is tested")],
    episodes: Annotated[int | None, typer.Option(min=1, help="greedy episodes (default 1000)")] = None,
    run: Annotated[int | None, typer.Option(min=1, help="test run K (1-based) instead of the best run")] = None,
    best: Annotated[
        bool, typer.Option("--best", help="test the best run by its learning-phase index (default)")
    ] = False,
    seed: Annotated[int, typer.Option(min=0, help="seed of the test episodes")] = 0,
    world: Annotated[
        str | None,
        typer.Option(help="test in this world of the simulator: kinematic or pymunk (default: the trained one)"),
    ] = None,
    spec: Annotated[
        str | None,
        typer.Option(
            help="the spec that trained the results, generated again if the code cache lacks their code "
            "(default: the results' spec.yaml copy; for --world, the path the code records)"
        ),
    ] = None,
) -> None:
    """Run a stored policy greedily (no exploration, no learning); print and store evaluation.json."""
    if best and run is not None:
        fail("use either --run or --best")
    try:
        evaluation = api.evaluate(results, variant, episodes=episodes, run=run, seed=seed, world=world, spec=spec)
    except DrlspecError as err:
        failed(err)
    except OSError as err:
        report_os_error(err)
    typer.echo(evaluation.text())
