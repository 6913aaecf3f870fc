"""``drlspec explain``: the five-stage report of a spec, as Markdown."""

from __future__ import annotations

from typing import Annotated

import typer
from drlspec_cli.output import report_error, write

from drlspec import api
from drlspec.errors import DrlspecError


def explain(
    spec: Annotated[str, typer.Argument(help="spec file")],
    variant: Annotated[str | None, typer.Option(help="explain this variant")] = None,
) -> None:
    """Walk through the methodology's five stages for SPEC: decisions, propositions, resources."""
    try:
        write(api.explain(spec, variant))
    except DrlspecError as err:
        report_error(err)
