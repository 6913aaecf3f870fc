"""``drlspec validate``: check specs and print every finding compiler-style."""

from __future__ import annotations

import json
from enum import StrEnum
from typing import Annotated

import typer
from drlspec_cli.output import USAGE_RULES, safe

from drlspec import api
from drlspec.errors import Finding


class Format(StrEnum):
    """Output formats."""

    text = "text"
    json = "json"


def _summary(file: str, findings: list[Finding]) -> str:
    counts = {s: sum(f.severity == s for f in findings) for s in ("error", "warning")}
    return f"{file}: {counts['error']} error(s), {counts['warning']} warning(s)"


def validate(
    specs: Annotated[list[str], typer.Argument(help="spec files to check")],
    variant: Annotated[str | None, typer.Option(help="check only this variant")] = None,
    output: Annotated[Format, typer.Option("--format", help="text or json")] = Format.text,
    strict: Annotated[bool, typer.Option(help="treat warnings as errors")] = False,
    verbose: Annotated[bool, typer.Option("--verbose", "-v", help="also print conclusions")] = False,
) -> None:
    """Check each spec: shape, names, Propositions 1 and 2, observability, goals, resources."""
    results: list[dict[str, object]] = []
    worst = 0
    for spec in specs:
        try:
            findings = api.validate(spec, variant)
        except api.UsageError as err:
            typer.echo(safe(f"drlspec: {spec}: {err}"), err=True)
            raise typer.Exit(2) from None
        if any(f.rule in USAGE_RULES for f in findings):
            worst = max(worst, 2)
        elif api.has_errors(findings, strict=strict):
            worst = max(worst, 1)
        shown = [f for f in findings if verbose or f.severity != "info"]
        results.append(
            {
                "file": spec,
                "valid": not api.has_errors(findings, strict=strict),
                "findings": [f.to_dict() for f in shown],
            }
        )
        if output is Format.text:
            for finding in shown:
                typer.echo(safe(finding.format()))
            typer.echo(safe(_summary(spec, findings)), err=True)
    if output is Format.json:
        typer.echo(json.dumps({"files": results}, indent=2, ensure_ascii=False))
    raise typer.Exit(worst)
