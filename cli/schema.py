"""``drlspec schema``: the JSON Schema of a spec, for editor completion."""

from __future__ import annotations

import json

import typer

from drlspec import api


def schema() -> None:
    """Print the JSON Schema of the spec format (e.g. for the YAML language server)."""
    typer.echo(json.dumps(api.schema(), indent=2, ensure_ascii=False))
