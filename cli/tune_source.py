"""``drlspec tune-source``: fit a variant's linear source to a saved policy and compare the sources."""

from __future__ import annotations

from typing import Annotated

import typer
from drlspec_cli.output import report_error, report_os_error

from drlspec.errors import DrlspecError


def tune_source(
    spec: Annotated[str, typer.Argument(help="spec file")],
    source: Annotated[str, typer.Option(help="variant whose linear source is tuned")],
    policy: Annotated[str, typer.Option(help="saved policy to fit (runs/run_NNN.policy.npz of a trained scheme)")],
    rollouts: Annotated[int, typer.Option(min=1, help="greedy episodes of the policy the fit uses")] = 20,
    episodes: Annotated[int, typer.Option(min=1, help="episodes of each source-alone evaluation")] = 1000,
    runs: Annotated[int, typer.Option(min=1, help="runs of each source-alone evaluation")] = 1,
    train_runs: Annotated[int, typer.Option(min=0, help="runs trained from each source (0: none)")] = 0,
    train_episodes: Annotated[int | None, typer.Option(min=1, help="episodes per training run")] = None,
    seed: Annotated[int | None, typer.Option(min=0, help="seed (default the spec's)")] = None,
    out: Annotated[str | None, typer.Option(help="results folder (default results/<problem>)")] = None,
) -> None:
    """Fit SPEC's linear source by least squares (casadi) to a saved policy; print before/after."""
    from drlspec.experiments.source_tune import TuneRequest, tune_spec_source

    request = TuneRequest(rollouts, episodes, runs, seed, train_runs, train_episodes, out)
    try:
        result = tune_spec_source(spec, source, policy, request)
    except DrlspecError as err:
        report_error(err)
    except OSError as err:
        report_os_error(err)
    typer.echo(result.text())
