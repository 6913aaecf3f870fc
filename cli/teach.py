"""``drlspec teach``: an interactive, step-by-step walk through the five-stage methodology."""

from __future__ import annotations

import io
import sys
from typing import Annotated, BinaryIO

import typer

from drlspec import api

MAX_ANSWERS_BYTES = 1_000_000
"""An answers file is a few kilobytes; reading stops here (``/dev/zero`` never ends)."""


def _bounded_text(stream: BinaryIO, name: str) -> io.StringIO:
    """The UTF-8 text of ``stream``, read up to :data:`MAX_ANSWERS_BYTES`; exit 1 with a reason otherwise."""
    data = stream.read(MAX_ANSWERS_BYTES + 1)
    if len(data) > MAX_ANSWERS_BYTES:
        typer.echo(f"drlspec: {name}: answers are larger than {MAX_ANSWERS_BYTES:,} bytes", err=True)
        raise typer.Exit(1)
    try:
        return io.StringIO(data.decode("utf-8"))
    except UnicodeDecodeError as err:
        line = data[: err.start].count(b"\n") + 1
        typer.echo(f"drlspec: {name}:{line}: answers are not valid UTF-8 (byte 0x{data[err.start]:02x})", err=True)
        raise typer.Exit(1) from None


def teach(
    example: Annotated[str | None, typer.Option(help="replay a worked example, e.g. mountain-car-3d")] = None,
    answers: Annotated[str | None, typer.Option(help="read answers from this file ('-' or omitted: stdin)")] = None,
    output: Annotated[str | None, typer.Option("--output", "-o", help="where to write the resulting spec")] = None,
) -> None:
    """Learn the methodology by answering each stage's questions; ends with a valid spec."""
    if answers in (None, "-"):
        # A terminal stays interactive; piped answers are read (bounded) like a file.
        stream = sys.stdin if sys.stdin.isatty() else _bounded_text(sys.stdin.buffer, "<stdin>")
        code = api.teach(stream, sys.stdout, example=example, output_path=output)
    else:
        try:
            with open(answers, "rb") as handle:
                text = _bounded_text(handle, answers)
        except OSError as err:
            typer.echo(f"drlspec: cannot read answers: {err.strerror} ({answers})", err=True)
            raise typer.Exit(2) from None
        code = api.teach(text, sys.stdout, example=example, output_path=output)
    raise typer.Exit(code)
