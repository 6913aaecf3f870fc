"""``drlspec evaluate-source``: a variant's source of knowledge alone (no learning), scored by the spec's index."""

from __future__ import annotations

from typing import Annotated

import typer
from drlspec_cli.output import fail, report_error, report_os_error

from drlspec.errors import DrlspecError


def evaluate_source(
    spec: Annotated[str, typer.Argument(help="spec file")],
    source: Annotated[str | None, typer.Option(help="variant whose transfer source is run")] = None,
    variant: Annotated[str | None, typer.Option(help="the same as --source")] = None,
    episodes: Annotated[int | None, typer.Option(min=1, help="episodes per run (default 1000)")] = None,
    runs: Annotated[int, typer.Option(min=1, help="independent runs")] = 1,
    seed: Annotated[int | None, typer.Option(min=0, help="seed (default the spec's experiment seed)")] = None,
    out: Annotated[str | None, typer.Option(help="results folder (default results/<problem>)")] = None,
) -> None:
    """Run a variant's source alone (p = 1, no learning); print its index and store <out>/<variant>/source.json."""
    if source and variant and source != variant:
        fail("use either --source or --variant")
    chosen = source or variant or ""
    if not chosen:
        fail("name the variant whose source to run: --source VARIANT")
    from drlspec.experiments.source_eval import evaluate_spec_source

    try:
        evaluation = evaluate_spec_source(spec, chosen, episodes=episodes, runs=runs, seed=seed, out=out)
    except DrlspecError as err:
        report_error(err)
    except OSError as err:
        report_os_error(err)
    typer.echo(evaluation.text())
