"""``drlspec generate``: write a spec's readable Python package."""

from __future__ import annotations

from typing import Annotated

import typer
from drlspec_cli.output import report_error, report_os_error

from drlspec import api
from drlspec.errors import DrlspecError


def generate(
    specs: Annotated[list[str], typer.Argument(help="spec files")],
    variant: Annotated[str | None, typer.Option(help="generate only this variant")] = None,
    out: Annotated[str, typer.Option("--out", "-o", help="output folder")] = "generated",
) -> None:
    """Render each SPEC (environment, schemes, entry point) into OUT/<problem name>/."""
    for spec in specs:
        try:
            typer.echo(api.generate(spec, out, variant))
        except DrlspecError as err:
            report_error(err)
        except OSError as err:
            report_os_error(err)
