"""``drlspec explain``: the five-stage report of a spec, as Markdown."""

from __future__ import annotations

from typing import Annotated

import typer
from drlspec_cli.output import report_error, write

from drlspec import api
from drlspec.errors import DrlspecError, SpecError


def explain(
    spec: Annotated[str, typer.Argument(help="spec file")],
    variant: Annotated[str | None, typer.Option(help="explain this variant")] = None,
) -> None:
    """Walk through the methodology's five stages for SPEC: decisions, propositions, resources.

    An invalid spec gets its errors (as ``validate`` prints them) and exit code 1, not a report.
    """
    try:
        errors = [finding for finding in api.validate(spec, variant) if finding.severity == "error"]
        if errors:
            raise SpecError(errors)
        write(api.explain(spec, variant))
    except DrlspecError as err:
        report_error(err)
