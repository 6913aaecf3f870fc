"""``drlspec teach``: an interactive, step-by-step walk through the five-stage methodology."""

from __future__ import annotations

import sys
from typing import Annotated

import typer

from drlspec import api


def teach(
    example: Annotated[str | None, typer.Option(help="replay a worked example, e.g. mountain-car-3d")] = None,
    answers: Annotated[str | None, typer.Option(help="read answers from this file ('-' or omitted: stdin)")] = None,
    output: Annotated[str | None, typer.Option("--output", "-o", help="where to write the resulting spec")] = None,
) -> None:
    """Learn the methodology by answering each stage's questions; ends with a valid spec."""
    if answers in (None, "-"):
        code = api.teach(sys.stdin, sys.stdout, example=example, output_path=output)
    else:
        try:
            with open(answers, encoding="utf-8") as stream:
                code = api.teach(stream, sys.stdout, example=example, output_path=output)
        except OSError as err:
            typer.echo(f"drlspec: cannot read answers: {err.strerror} ({answers})", err=True)
            raise typer.Exit(2) from None
    raise typer.Exit(code)
