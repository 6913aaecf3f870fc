"""``drlspec tune-source``: fit a variant's linear source (to a saved policy, or by rollouts) and compare."""

from __future__ import annotations

from enum import StrEnum
from typing import Annotated

import typer
from drlspec_cli.output import report_error, report_os_error

from drlspec.errors import DrlspecError


class FitMethod(StrEnum):
    """How the gains are fitted."""

    policy = "policy"
    rollouts = "rollouts"


METHOD_HELP = (
    "policy: least squares to --policy's greedy actions; rollouts: NLP over short rollouts of the kinematic "
    "world (default: policy if --policy is given, else rollouts)"
)


def tune_source(
    spec: Annotated[str, typer.Argument(help="spec file")],
    source: Annotated[str, typer.Option(help="variant whose linear source is tuned")],
    method: Annotated[
        FitMethod | None,
        typer.Option(help=METHOD_HELP),
    ] = None,
    policy: Annotated[
        str | None, typer.Option(help="saved policy to fit (runs/run_NNN.policy.npz of a trained scheme)")
    ] = None,
    rollouts: Annotated[int, typer.Option(min=1, help="policy: greedy episodes of the policy the fit uses")] = 20,
    horizon: Annotated[int, typer.Option(min=1, help="rollouts: steps per rollout")] = 25,
    starts: Annotated[int, typer.Option(min=1, help="rollouts: start states")] = 48,
    start_episodes: Annotated[
        int, typer.Option(min=1, help="rollouts: episodes of the shipped source the starts are drawn from")
    ] = 4,
    max_iterations: Annotated[int, typer.Option(min=1, help="rollouts: IPOPT iteration limit")] = 400,
    episodes: Annotated[int, typer.Option(min=1, help="episodes of each source-alone evaluation")] = 1000,
    runs: Annotated[int, typer.Option(min=1, help="runs of each source-alone evaluation")] = 1,
    train_runs: Annotated[int, typer.Option(min=0, help="runs trained from each source (0: none)")] = 0,
    train_episodes: Annotated[int | None, typer.Option(min=1, help="episodes per training run")] = None,
    threshold: Annotated[
        float | None, typer.Option(help="time-to-threshold level of the training comparison (default the spec's)")
    ] = None,
    seed: Annotated[int | None, typer.Option(min=0, help="seed (default the spec's)")] = None,
    out: Annotated[str | None, typer.Option(help="results folder (default results/<problem>)")] = None,
) -> None:
    """Fit SPEC's linear source with casadi (least squares to a policy, or an NLP over rollouts); print before/after."""
    from drlspec.experiments.source_tune import TuneRequest, tune_spec_source

    request = TuneRequest(
        rollouts, episodes, runs, seed, train_runs, train_episodes, out, horizon, starts, start_episodes,
        max_iterations, threshold,
    )  # fmt: skip
    try:
        result = tune_spec_source(spec, source, policy, request, method.value if method else None)
    except DrlspecError as err:
        report_error(err)
    except OSError as err:
        report_os_error(err)
    typer.echo(result.text())
