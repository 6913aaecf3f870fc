"""``drlspec render``: watch one greedy episode of a trained scheme."""

from __future__ import annotations

from typing import Annotated

import typer
from drlspec_cli.evaluate import failed
from drlspec_cli.output import report_os_error

from drlspec import api
from drlspec.errors import DrlspecError


def render(
    spec: Annotated[str, typer.Argument(help="spec file the results were trained from")],
    results: Annotated[str, typer.Argument(help="results folder of `drlspec run`")],
    variant: Annotated[str, typer.Option(help="scheme whose policy is shown")],
    output: Annotated[str, typer.Option("--output", "-o", help="GIF to write")] = "episode.gif",
    run: Annotated[int | None, typer.Option(min=1, help="show run K (1-based) instead of the best run")] = None,
    frames: Annotated[str | None, typer.Option(help="also write a PNG strip of frames here")] = None,
    seed: Annotated[int, typer.Option(min=0, help="seed of the episode")] = 0,
) -> None:
    """Animate one greedy episode of a stored policy (GIF; --frames: a PNG strip)."""
    try:
        shown = api.render(spec, results, variant, output, run=run, frames=frames, seed=seed)
    except DrlspecError as err:
        failed(err)
    except OSError as err:
        report_os_error(err)
    written = f"{shown.gif}" + (f" and {shown.strip}" if shown.strip else "")
    typer.echo(f"{shown.label} run {shown.run}: {shown.steps} steps, {shown.frames} frames -> {written}")
