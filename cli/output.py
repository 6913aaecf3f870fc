"""Printing helpers shared by the commands."""

from __future__ import annotations

import os
import re
import sys
import unicodedata
from typing import NoReturn

import typer

from drlspec.errors import DrlspecError, SpecError, UsageError

USAGE_RULES = {"file-not-found", "file-unreadable"}


def safe(text: str) -> str:
    """``text`` as it may reach a terminal: control characters (escape sequences) and line separators
    other than newline and tab are shown as backslash escapes, since a spec's strings can hold them."""
    return "".join(
        char
        if char in "\n\t" or (unicodedata.category(char)[0] != "C" and unicodedata.category(char) not in ("Zl", "Zp"))
        else char.encode("unicode_escape", "backslashreplace").decode()
        for char in text
    )


def fail(message: str, code: int = 2) -> NoReturn:
    """Print ``message`` to stderr and exit with ``code`` (2: usage error)."""
    typer.echo(safe(f"drlspec: {message}"), err=True)
    raise typer.Exit(code)


def report_error(err: DrlspecError) -> NoReturn:
    """Print a drlspec error compiler-style, without a traceback, and exit."""
    if isinstance(err, SpecError):
        for finding in err.findings:
            typer.echo(safe(finding.format()))
        usage = all(f.rule in USAGE_RULES for f in err.findings)
        raise typer.Exit(2 if usage else 1)
    fail(str(err), 2 if isinstance(err, UsageError) else 1)


_UNITS = {"": 1, "K": 2**10, "M": 2**20, "G": 2**30, "T": 2**40}


def parse_size(text: str) -> int:
    """``8G``, ``512M`` or a byte count; a usage error (exit 2) otherwise."""
    match = re.fullmatch(r"\s*(\d+(?:\.\d+)?)\s*([KMGT]?)i?B?\s*", text, re.IGNORECASE)
    if not match:
        fail(f"--max-memory {text!r}: expected a size such as 8G, 512M or a number of bytes")
    return int(float(match.group(1)) * _UNITS[match.group(2).upper()])


def report_os_error(err: OSError) -> NoReturn:
    """A file-system failure (read-only folder, disk full, a file where a folder belongs), exit 1."""
    where = f" ({err.filename})" if err.filename else ""
    fail(f"{err.strerror or err}{where}", 1)


def write(text: str) -> None:
    """Write text to stdout as is; a full disk or closed pipe is a one-line error (exit 1)."""
    try:
        sys.stdout.write(safe(text))
        sys.stdout.flush()
    except OSError as err:
        # Point stdout at /dev/null so the interpreter's last flush does not fail a second time.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
        fail(f"cannot write the output: {err.strerror or err}", 1)
