"""The ``drlspec`` command: one typer app, one small module per command."""

from __future__ import annotations

import io
import sys

import typer
from drlspec_cli.evaluate import evaluate
from drlspec_cli.evaluate_source import evaluate_source
from drlspec_cli.explain import explain
from drlspec_cli.generate import generate
from drlspec_cli.render import render
from drlspec_cli.reproduce import reproduce
from drlspec_cli.run import report, run
from drlspec_cli.schema import schema
from drlspec_cli.teach import teach
from drlspec_cli.tune import tune
from drlspec_cli.tune_source import tune_source
from drlspec_cli.validate import validate

app = typer.Typer(
    name="drlspec",
    help="Declare, validate, explain and generate Decentralized Reinforcement Learning systems.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
app.command()(validate)
app.command()(explain)
app.command()(teach)
app.command()(schema)
app.command()(generate)
app.command()(run)
app.command()(report)
app.command()(evaluate)
app.command("evaluate-source")(evaluate_source)
app.command("tune-source")(tune_source)
app.command()(render)
app.command()(reproduce)
app.command()(tune)


def main() -> None:
    """Console-script entry point.

    Output never fails on text a terminal cannot encode (a file name with undecodable bytes): such
    characters are printed as backslash escapes.
    """
    for stream in (sys.stdout, sys.stderr):
        if isinstance(stream, io.TextIOWrapper):
            stream.reconfigure(errors="backslashreplace")
    app()


if __name__ == "__main__":
    main()
