"""Printing helpers shared by the commands."""

from __future__ import annotations

import sys
from typing import NoReturn

import typer

from drlspec.errors import DrlspecError, SpecError, UsageError

USAGE_RULES = {"file-not-found", "file-unreadable"}


def fail(message: str, code: int = 2) -> NoReturn:
    """Print ``message`` to stderr and exit with ``code`` (2: usage error)."""
    typer.echo(f"drlspec: {message}", err=True)
    raise typer.Exit(code)


def report_error(err: DrlspecError) -> NoReturn:
    """Print a drlspec error compiler-style, without a traceback, and exit."""
    if isinstance(err, SpecError):
        for finding in err.findings:
            typer.echo(finding.format())
        usage = all(f.rule in USAGE_RULES for f in err.findings)
        raise typer.Exit(2 if usage else 1)
    fail(str(err), 2 if isinstance(err, UsageError) else 1)


def write(text: str) -> None:
    """Write text to stdout as is."""
    sys.stdout.write(text)
